facts:
  - q(a)
rules:
  - id: head_var
    rule: p(?x, ?y) :- q(?x).
  - r(?x) :- q(?x), not s(?z).
  - t(?x) :- q(?x), ?w < 3.
  - u(?x) :- q(?x), ?y = ?z + 1.
  - s(?x) :- q(?x).
