# corpus case: an import that does not exist
imports:
  - no_such_rules.yaml
facts:
  - a(x)
