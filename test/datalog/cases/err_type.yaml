relations:
  - "has_origin(body: id, point: vec3)"
  - "mass(body: id, kg: number)"
  - "label(body: id, text: string)"
  - "bad(x: integer)"
facts:
  - has_origin(pen1, [0, 0, 1])
  - has_origin(pen2, 3)
  - label(pen1, pen)
rules:
  - id: mixed
    rule: heavy(?b) :- has_origin(?b, ?p), mass(?b, ?p).
  - odd(?b) :- mass(?b, "ten").
