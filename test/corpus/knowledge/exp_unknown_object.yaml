# corpus case: an action on an object the scene does not have
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen9, reference: penbox1, constraints: [point_to]}
