doc: why() shows the rule and the facts each derived fact used, down to the base facts.
relations:
  - "edge(a: id, b: id)"
  - "blocked(n: id)"
facts:
  - edge(a, b)
  - edge(b, c)
  - blocked(z)
rules:
  - id: base
    rule: path(?x, ?y) :- edge(?x, ?y), not blocked(?y).
  - id: step
    rule: path(?x, ?z) :- path(?x, ?y), edge(?y, ?z), ?x != ?z.
queries:
  - path(?x, ?y)
