# corpus case: an insert of an object that an earlier action left in a hole (only an extract may move it)
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: in1, identity: insert, object: O2, reference: O1, constraints: [shape_aligned]}
  - {id: in2, identity: insert, object: O2, reference: O1, constraints: [shape_aligned]}
