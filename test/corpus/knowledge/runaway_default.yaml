# corpus case: a one-line rule that never terminates, with the default evaluation budget (no options): it must
# end in seconds with an error located at the rule, not run for minutes and grow to gigabytes (issue #13)
facts:
  - n(0)
rules:
  - n(?y) :- n(?x), ?y = ?x + 1.
