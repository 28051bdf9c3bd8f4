# A whole task on meshes made by others (the AGH insertion board, used in place from ../shared/external through
# scenes/external/agh_insertion_box.yaml): the four pegs into their holes one after another, each an obstacle
# once in, then the first taken out again and put back (holes detected, pegs inferred, as in
# config/external/agh_insertion_box.yaml).
# Run: ompl-semantic task config/tasks/agh_board_fill.yaml    As a campaign: ompl-semantic bench config/tasks/agh_board_fill.yaml
scene: ../../scenes/external/agh_insertion_box.yaml
actions:
  - {id: insert_peg4, identity: insert, object: peg4, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg6, identity: insert, object: peg6, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg8, identity: insert, object: peg8, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg12, identity: insert, object: peg12, reference: board, constraints: [shape_aligned]}
  - {id: extract_peg4, identity: extract, object: peg4, reference: board, depends_on: [insert_peg4]}
  - {id: reinsert_peg4, identity: insert, object: peg4, reference: board, constraints: [shape_aligned], depends_on: [extract_peg4]}
planning: {strategy: GTO, planner: RRTConnect, time: 30, seed: 1}
campaign:
  unit: task
  runs: 5
  time: 5
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
