# corpus case: a typo in a predicate name
relations:
  - "part_of(part: id, whole: id)"
facts:
  - part_of(p1, w1)
rules:
  - component(?p) :- prat_of(?p, ?w).
