# helper of import_cycle.yaml
imports:
  - import_cycle.yaml
facts:
  - b(x)
