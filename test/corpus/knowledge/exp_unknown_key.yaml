# corpus case: a typo in an experiment key
scene: ../../../scenes/pen_penbox/scene.yaml
actons:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1}
