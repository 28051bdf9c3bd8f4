doc: Everything the library ships - ENVOn, the action ontology and the spatial-to-geometric mapping.
imports:
  - envon.yaml
  - actions.yaml
  - mapping.yaml
