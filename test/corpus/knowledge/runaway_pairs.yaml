# corpus case: a rule set that grows without bound through a pair of mutually recursive rules
options:
  derived_fact_limit: 5000
facts:
  - even(0)
rules:
  - odd(?n) :- even(?m), ?n = ?m + 1.
  - even(?n) :- odd(?m), ?n = ?m + 1.
