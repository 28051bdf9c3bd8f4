doc: Everything the library ships - ENVOn, the action ontology, the spatial-to-geometric mapping and the
  primitive actions of whole tasks (extract, put, move) and mount (a part with a bore onto a shaft).
imports:
  - envon.yaml
  - actions.yaml
  - mapping.yaml
  - manipulation.yaml
  - mount.yaml
