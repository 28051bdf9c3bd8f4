imports:
  - _lib.yaml
  - does_not_exist.yaml
queries:
  - lib_fact(?x)
