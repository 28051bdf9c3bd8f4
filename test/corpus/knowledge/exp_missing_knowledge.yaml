# corpus case: an experiment naming a knowledge file that does not exist
scene: _scene_no_fit.yaml
knowledge:
  - _unsafe_rules.yaml
  - no_such_knowledge.yaml
actions:
  - {id: insert_peg, identity: insert, object: peg, reference: block}
