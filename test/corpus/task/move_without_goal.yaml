# corpus case: a move needs a pose or a reference place
scene: ../../../scenes/tasks/wall_slot/scene.yaml
actions:
  - {id: m, identity: move, object: bar}
