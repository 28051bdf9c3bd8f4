# helper of duplicate_rule_id.yaml
rules:
  - id: reachable_place
    rule: reachable(?p) :- default_place(?p).
