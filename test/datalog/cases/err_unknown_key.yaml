facts:
  - edge(a, b)
rule:
  - p(?x) :- edge(?x, ?y).
classes:
  A:
    subclas_of: B
constraints:
  - id: c1
    deny: edge(?x, ?x)
    severty: warning
