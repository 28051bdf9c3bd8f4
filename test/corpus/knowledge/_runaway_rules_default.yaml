# helper of exp_knowledge_runaway_default: a rule that never terminates, with the default evaluation budget
rules:
  - id: count_forever
    rule: counter(?n) :- counter(?m), ?n = ?m + 1.
facts:
  - counter(0)
