# Plan the four insertions of the AGH insertion board. Run with --action 1..4:
#   ompl-semantic plan config/external/agh_insertion_box_plan.yaml --action 2
scene: ../../scenes/external/agh_insertion_box.yaml
actions:
  - {id: insert_peg4, identity: insert, object: peg4, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg6, identity: insert, object: peg6, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg8, identity: insert, object: peg8, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg12, identity: insert, object: peg12, reference: board, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRT, time: 60, seed: 1}
