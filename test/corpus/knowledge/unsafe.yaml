# corpus case: a head variable that no positive body atom binds
facts:
  - part(p1)
rules:
  - id: weight_of
    rule: weight(?p, ?w) :- part(?p).
