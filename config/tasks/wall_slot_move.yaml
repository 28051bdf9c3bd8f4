# Move a flat bar through the slot of a wall into the other room (scenes/tasks/wall_slot): the slot is a through
# hole of the wall, so the rules make it a passage the bar crosses aligned, and GTO turns it at the slot's
# opening, crosses straight, and turns it back on the far side.
# Run: ompl-semantic task config/tasks/wall_slot_move.yaml   (or: ompl-semantic plan config/tasks/wall_slot_move.yaml)
scene: ../../scenes/tasks/wall_slot/scene.yaml
actions:
  - id: move_bar
    identity: move
    object: bar
    pose: {position: [0.15, 0.0, 0.1], orientation: [0.7071067811865476, 0.0, 0.0, 0.7071067811865476]}
planning: {strategy: GTO, planner: RRTConnect, time: 30, seed: 1}
# As a campaign: GTO against stock planners on the same query (docs/results/2026-12-17-tasks.md).
campaign:
  runs: 10
  time: 5
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BKPIECE1}
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
