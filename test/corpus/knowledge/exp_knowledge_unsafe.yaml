# corpus case: an experiment whose extra knowledge has an unsafe rule
scene: ../../../scenes/pen_penbox/scene.yaml
knowledge: [_unsafe_rules.yaml]
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
