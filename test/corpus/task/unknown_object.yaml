# corpus case: an object the scene does not have
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: in1, identity: insert, object: O9, reference: O1}
