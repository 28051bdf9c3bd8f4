doc: Stratified negation over two strata, and negation with an anonymous variable.
relations:
  - "node(n: id)"
  - "edge(a: id, b: id)"
facts:
  - node(a)
  - node(b)
  - node(c)
  - node(d)
  - edge(a, b)
  - edge(b, c)
rules:
  - reach(?y) :- edge(a, ?y).
  - reach(?z) :- reach(?y), edge(?y, ?z).
  - unreachable(?x) :- node(?x), not reach(?x), ?x != a.
  - sink(?x) :- node(?x), not edge(?x, _).
  - lonely_sink(?x) :- sink(?x), unreachable(?x).
queries:
  - unreachable(?x)
  - sink(?x)
  - lonely_sink(?x)
