# corpus case: an experiment whose extra knowledge file has a second YAML document
scene: ../../../scenes/pen_penbox/scene.yaml
knowledge: [_multi_doc_rules.yaml]
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
