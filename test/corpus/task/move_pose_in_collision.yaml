# corpus case: a move whose goal pose is inside the wall
scene: ../../../scenes/tasks/wall_slot/scene.yaml
actions:
  - id: m
    identity: move
    object: bar
    pose: {position: [0.005, 0.05, 0.2]}
