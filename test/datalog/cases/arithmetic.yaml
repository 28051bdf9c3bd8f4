doc: Comparisons, arithmetic and the vec3 host predicates.
relations:
  - "val(name: id, x: number)"
  - "dir(name: id, v: vec3)"
facts:
  - val(a, 1)
  - val(b, 2.5)
  - val(c, -4)
  - val(d, 0.004)
  - dir(up, [0, 0, 1])
  - dir(down, [0, 0, -1])
  - dir(east, [1, 0, 0])
  - dir(ne, [1, 1, 0])
rules:
  - scaled(?n, ?y) :- val(?n, ?x), ?y = ?x * 2 + 1.
  - bigger(?m, ?n) :- val(?m, ?x), val(?n, ?y), ?x > ?y.
  - small(?n) :- val(?n, ?x), ?x < 0.01, ?x >= -1.
  - ratio(?n, ?r) :- val(?n, ?x), ?r = (?x - 1) / 2.
  - opposite(?a, ?b) :- dir(?a, ?u), dir(?b, ?v), neg(?u, ?v).
  - perpendicular(?a, ?b) :- dir(?a, ?u), dir(?b, ?v), dot(?u, ?v, ?d), ?d = 0, ?a < ?b.
  - angle_deg(?a, ?b, ?deg) :- dir(?a, ?u), dir(?b, ?v), ?a < ?b, angle(?u, ?v, ?r), ?deg = ?r * 180 / 3.141592653589793.
  - far(?a, ?b, ?d) :- dir(?a, ?u), dir(?b, ?v), ?a < ?b, distance(?u, ?v, ?d), ?d > 1.5.
  - flipped(?a, ?w) :- dir(?a, ?u), neg(?u, ?w).
queries:
  - scaled(?n, ?y)
  - bigger(?m, c)
  - small(?n)
  - ratio(?n, ?r)
  - opposite(?a, ?b)
  - perpendicular(?a, ?b)
  - angle_deg(?a, ?b, ?deg), ?deg > 50
  - far(?a, ?b, ?d)
  - flipped(east, ?w)
