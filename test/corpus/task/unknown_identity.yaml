# corpus case: an identity the action ontology does not know
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: grab, identity: pick, object: O2, reference: O1}
