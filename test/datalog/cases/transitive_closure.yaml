doc: Transitive closure of a small graph with a cycle.
relations:
  - "edge(from: id, to: id)"
facts:
  - edge(a, b)
  - edge(b, c)
  - edge(c, d)
  - edge(d, b)
rules:
  - reach(?x, ?y) :- edge(?x, ?y).
  - id: reach_step
    rule: reach(?x, ?z) :- reach(?x, ?y), edge(?y, ?z).
queries:
  - reach(a, ?y)
  - reach(?x, ?x)
  - reach(d, a)
  - reach(b, c)
