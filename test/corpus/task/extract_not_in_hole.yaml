# corpus case: an extract of an object that is in no hole at that point of the task
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: out, identity: extract, object: O2, reference: O1}
