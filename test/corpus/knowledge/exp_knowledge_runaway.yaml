# corpus case: an experiment whose extra knowledge never stops deriving facts; the derived-fact limit ends it
scene: ../../../scenes/pen_penbox/scene.yaml
knowledge: [_runaway_rules.yaml]
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
