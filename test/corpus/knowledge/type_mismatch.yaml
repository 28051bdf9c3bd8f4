# corpus case: a constant of the wrong type for a declared relation
relations:
  - "mass(body: id, kg: number)"
facts:
  - mass(p1, heavy)
