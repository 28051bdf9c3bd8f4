doc: Mutual recursion (even / odd over a successor chain) and left/right recursive forms.
facts:
  - zero(n0)
  - succ(n0, n1)
  - succ(n1, n2)
  - succ(n2, n3)
  - succ(n3, n4)
  - succ(n4, n5)
rules:
  - even(?x) :- zero(?x).
  - even(?y) :- odd(?x), succ(?x, ?y).
  - odd(?y) :- even(?x), succ(?x, ?y).
  - after(?x, ?z) :- succ(?x, ?y), after(?y, ?z).
  - after(?x, ?y) :- succ(?x, ?y).
queries:
  - even(?x)
  - odd(?x)
  - after(n3, ?z)
