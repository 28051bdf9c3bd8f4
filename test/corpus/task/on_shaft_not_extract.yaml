# corpus case: a move of a gear that an earlier mount left on its shaft (only an extract may take it off)
scene: ../../../scenes/onto/gear_shaft/scene.yaml
actions:
  - {id: put_on, identity: mount, object: gear, reference: shaft}
  - {id: move_away, identity: move, object: gear, pose: {position: [0.08, -0.07, 0.15]}}
