# corpus case: an unknown top-level section in a rule file
facts:
  - part(p1)
rulez:
  - whole(?p) :- part(?p).
