# corpus case: a fact that is not ground
facts:
  - part(?p)
