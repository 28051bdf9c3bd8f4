doc: Cardinality restrictions are closed-world checks after evaluation.
relations:
  - "has_axis(hole: id, axis: vec3)"
classes:
  Place:
  Hole:
    subclass_of: Place
    restrictions:
      - has_axis exactly 1
  Box:
    restrictions:
      - {property: has_hole, min: 1, class: Hole, severity: warning}
      - has_hole max 2
facts:
  - instance_of(h1, Hole)
  - instance_of(h2, Hole)
  - instance_of(h3, Hole)
  - instance_of(h4, Hole)
  - has_axis(h1, [0, 0, 1])
  - has_axis(h2, [0, 0, 1])
  - has_axis(h2, [1, 0, 0])
  - instance_of(b1, Box)
  - instance_of(b2, Box)
  - has_hole(b1, h1)
  - has_hole(b1, h2)
  - has_hole(b1, h4)
  - has_hole(b2, p9)
