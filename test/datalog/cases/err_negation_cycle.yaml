facts:
  - base(a)
rules:
  - p(?x) :- base(?x), not q(?x).
  - id: q_from_r
    rule: q(?x) :- r(?x).
  - r(?x) :- p(?x).
  - count_self(?n) :- ?n = count { count_self(?m) }.
