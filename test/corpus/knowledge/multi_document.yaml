# corpus case: a second document in a rule file (it would be ignored)
facts:
  - part(p1)
---
rules:
  - whole(?p) :- part(?p).
