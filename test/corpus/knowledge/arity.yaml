# corpus case: a relation used with the wrong number of arguments
relations:
  - "part_of(part: id, whole: id)"
facts:
  - part_of(p1, w1)
rules:
  - component(?p) :- part_of(?p).
