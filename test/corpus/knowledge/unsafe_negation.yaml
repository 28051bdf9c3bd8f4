# corpus case: a variable only in a negated atom
facts:
  - part(p1)
  - used(p1, a1)
rules:
  - unused(?p) :- part(?p), not used(?p, ?a), ?a != a2.
