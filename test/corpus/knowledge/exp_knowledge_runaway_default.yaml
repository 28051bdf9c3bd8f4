# corpus case: an experiment whose extra knowledge never terminates, with no limit set: `query` and `plan` end within
# the default evaluation budget (3 s, 1 GiB of facts) with an error at the rule (issue #13)
scene: ../../../scenes/pen_penbox/scene.yaml
knowledge: [_runaway_rules_default.yaml]
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
