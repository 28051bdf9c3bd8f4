# corpus case: an action whose object fits no hole of its reference: reported at the action, not in the rules
scene: _scene_no_fit.yaml
actions:
  - {id: ok_but_unused, identity: put, object: peg, reference: block}
  - {id: insert_peg, identity: insert, object: peg, reference: block, constraints: [shape_aligned]}
