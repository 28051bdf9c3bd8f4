rules:
  - p(?x) :- q(?x) r(?x).
  - "s(?x) :- q(?x), ?x < ."
  - id: bad_head
    rule: "(?x) :- q(?x)."
facts:
  - q(a)
  - r(a)
  - q(?y)
