# corpus case: two user files with a rule of the same id (not a shipped rule's)
imports:
  - _duplicate_rule_id_lib.yaml
rules:
  - id: reachable_place
    rule: reachable(?q) :- default_place(?p), adjacent(?p, ?q).
