# corpus case: an unknown action identity
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: push_pen, identity: push, object: pen1, reference: penbox1}
