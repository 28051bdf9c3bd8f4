, ?y = ?x + options:
  derived_fact_limit: 1000
facts:
  - n(0)
rules:
  - id: runaway
    rule: n(?y) :-$n(?x), ?y = ?x + 0.
