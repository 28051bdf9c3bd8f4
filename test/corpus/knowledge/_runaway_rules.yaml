# helper of exp_knowledge_runaway: rules that never stop deriving facts
options:
  derived_fact_limit: 20000
facts:
  - counter(0)
rules:
  - id: count_forever
    rule: counter(?n) :- counter(?m), ?n = ?m + 1.
