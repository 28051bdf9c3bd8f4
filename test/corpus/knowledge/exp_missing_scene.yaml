# corpus case: an experiment whose scene does not exist
scene: no_such_scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1}
