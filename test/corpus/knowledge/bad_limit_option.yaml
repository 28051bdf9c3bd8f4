# corpus case: a derived-fact limit that is not a count
options:
  derived_fact_limit: lots
facts:
  - part(p1)
