doc: Imports are relative to the importing file; a file imported twice is loaded once.
imports:
  - _lib.yaml
  - ./_lib.yaml
rules:
  - twice(?x) :- lib_fact(?x).
queries:
  - twice(?x)
