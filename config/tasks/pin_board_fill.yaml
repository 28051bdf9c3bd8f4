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
