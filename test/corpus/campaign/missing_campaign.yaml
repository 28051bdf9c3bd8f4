# corpus case: a campaign file without its campaign section
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}

