# corpus case: negation inside a recursive cycle (not stratifiable)
facts:
  - node(a)
rules:
  - win(?x) :- node(?x), not lose(?x).
  - lose(?x) :- node(?x), not win(?x).
