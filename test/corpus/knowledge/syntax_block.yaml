# corpus case: a syntax error inside a literal block: the location is the line of the block
facts:
  - part(p1)
rules:
  - id: long_rule
    rule: |
      long(?p) :-
        part(?p),
        ?p != .
