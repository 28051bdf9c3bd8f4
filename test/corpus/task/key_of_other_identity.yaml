# corpus case: a key of put actions on an insert
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: in1, identity: insert, object: O2, reference: O1, upright: true}
