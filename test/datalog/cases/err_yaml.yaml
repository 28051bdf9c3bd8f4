facts:
  - edge(a, b)
  - [unclosed
rules: x
