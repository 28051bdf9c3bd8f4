# helper of exp_knowledge_unsafe.yaml: a rule file with an unsafe variable
rules:
  - id: extra_goal
    rule: extra_goal(?a, ?p) :- action_identity(?a, insert).
