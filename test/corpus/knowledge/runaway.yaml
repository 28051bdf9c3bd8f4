# corpus case: rules that would never stop deriving facts; the derived-fact limit stops them with an error
options:
  derived_fact_limit: 20000
facts:
  - counter(0)
rules:
  - id: count_forever
    rule: counter(?n) :- counter(?m), ?n = ?m + 1.
