# corpus case: a YAML syntax error in a rule file
facts:
  - part(p1)
  - [unclosed
rules: []
