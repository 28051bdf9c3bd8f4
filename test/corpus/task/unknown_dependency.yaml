# corpus case: a dependency on an action the file does not have
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: a, identity: insert, object: O2, reference: O1, depends_on: [z]}
