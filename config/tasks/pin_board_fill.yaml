# A board with duplicate holes filled one peg after another (scenes/boards/pin_board.yaml: four cuboid, two
# cylindrical and two triangular holes, four pegs: two cuboid, a cylinder and a
# triangular prism). Each peg goes to the nearest free hole of its shape; once
# inserted it occupies that hole, so the next peg of the same shape is sent to another one.
# Run: ompl-semantic task config/tasks/pin_board_fill.yaml
scene: ../../scenes/boards/pin_board.yaml
actions:
  - {id: insert_peg1, identity: insert, object: peg1, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg2, identity: insert, object: peg2, reference: board, constraints: [shape_aligned]}
  - {id: insert_rod, identity: insert, object: rod, reference: board, constraints: [shape_aligned]}
  - {id: insert_wedge, identity: insert, object: wedge, reference: board, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRTConnect, time: 30, seed: 1}
# As a campaign (`ompl-semantic bench` on this file): each run is the whole task, for each planner below, every
# action of it planned by that planner given the same goal region (docs/tasks.md, docs/results/).
campaign:
  unit: task
  runs: 10
  time: 5
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
