relations:
  - "edge(a: id, b: id)"
facts:
  - edge(a, b)
  - edge(a, b, c)
rules:
  - p(?x) :- edge(?x).
  - p(?x, ?y) :- edge(?x, ?y).
  - q(?x) :- dot(?x, ?x).
