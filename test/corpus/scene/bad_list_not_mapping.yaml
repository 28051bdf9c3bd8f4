# corpus case: a list, not a mapping
- name: corpus
- units: metres
