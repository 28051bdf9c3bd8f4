# corpus case: a file that imports a file that imports it back
imports:
  - _import_cycle_b.yaml
facts:
  - a(x)
