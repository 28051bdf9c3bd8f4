doc: Subclass, inverse, transitive and symmetric properties compiled to rules (OWL 2 RL).
classes:
  Animal:
  Mammal:
    subclass_of: Animal
  Dog:
    subclass_of: [Mammal, Pet]
  Pet:
properties:
  part_of:
    transitive: true
  has_part:
    inverse: part_of
  sibling_of:
    symmetric: true
facts:
  - instance_of(rex, Dog)
  - instance_of(tom, Mammal)
  - part_of(finger, hand)
  - part_of(hand, arm)
  - part_of(arm, body)
  - sibling_of(ann, bob)
queries:
  - instance_of(?x, ?c)
  - part_of(finger, ?w)
  - has_part(body, ?p)
  - sibling_of(bob, ?s)
