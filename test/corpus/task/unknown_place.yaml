# corpus case: a put into a place the scene does not have
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: aside, identity: put, object: O2, reference: TRAY}
