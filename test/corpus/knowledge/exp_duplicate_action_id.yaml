# corpus case: two actions with the same id
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1}
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1}
