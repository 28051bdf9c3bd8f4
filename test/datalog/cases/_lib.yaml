facts:
  - lib_fact(one)
