# corpus case: dependencies that form a cycle
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: a, identity: insert, object: O2, reference: O1, depends_on: b}
  - {id: b, identity: insert, object: O3, reference: O1, depends_on: [a]}
