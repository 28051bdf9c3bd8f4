# corpus case: a Datalog syntax error, located at the token inside the rule
facts:
  - part(p1)
rules:
  - ok(?p) :- part(?p).
  - broken(?p) :- part(?p) part(?p).
