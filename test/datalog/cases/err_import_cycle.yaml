imports:
  - _cycle_b.yaml
facts:
  - a(x)
