# corpus case: a move whose goal pose is inside the wall's solid, no surface touching
scene: ../../../scenes/tasks/wall_slot/scene.yaml
actions:
  - id: m
    identity: move
    object: bar
    pose: {position: [0.0, 0.05, 0.2]}
