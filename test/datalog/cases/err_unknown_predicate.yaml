relations:
  - "edge(a: id, b: id)"
facts:
  - edge(a, b)
rules:
  - id: uses_typo
    rule: path(?x, ?y) :- egde(?x, ?y).
  - q(?x) :- edge(?x, ?y), not blocked(?x).
