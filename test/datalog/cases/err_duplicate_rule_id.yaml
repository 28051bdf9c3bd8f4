# A rule id must be unique across the loaded files: both rules would apply under one name.
imports:
  - _dup_rules.yaml
facts:
  - edge(a, b)
rules:
  - id: reach_base
    rule: reach(?x, ?y) :- edge(?y, ?x).
