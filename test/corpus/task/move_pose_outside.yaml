# corpus case: a move whose goal pose puts the object outside the workspace
scene: ../../../scenes/tasks/wall_slot/scene.yaml
actions:
  - id: m
    identity: move
    object: bar
    pose: {position: [0.24, 0.0, 0.1]}
