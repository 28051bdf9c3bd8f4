doc: Domain and range are checks, reported as diagnostics after evaluation.
classes:
  Person:
  City:
properties:
  lives_in:
    domain: Person
    range: City
  height:
    range: number
    domain: Person
    severity: warning
facts:
  - instance_of(ann, Person)
  - instance_of(paris, City)
  - lives_in(ann, paris)
  - lives_in(rex, paris)
  - lives_in(ann, rome)
  - height(ann, 1.7)
  - height(tower, 300)
queries:
  - lives_in(?x, ?y)
