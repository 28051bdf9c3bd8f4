# corpus case: 'knowledge' given as a single name instead of a list
scene: ../../../scenes/pen_penbox/scene.yaml
knowledge: _unsafe_rules.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1}
