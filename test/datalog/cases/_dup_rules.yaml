rules:
  - id: reach_base
    rule: reach(?x, ?y) :- edge(?x, ?y).
