imports:
  - err_import_cycle.yaml
facts:
  - b(x)
