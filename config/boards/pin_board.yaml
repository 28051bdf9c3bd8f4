# Campaign on a pin board with duplicate holes (issue 15): each object has two or four fitting holes; the goal is
# their union, and GTO plans to the best-ranked one (nearest by topological cost), falling back to the next.
# Run: ompl-semantic bench config/boards/pin_board.yaml --runs 2 --time 5 --only GTO
scene: ../../scenes/boards/pin_board.yaml
actions:
  - {id: insert_peg1, identity: insert, object: peg1, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg2, identity: insert, object: peg2, reference: board, constraints: [shape_aligned]}
  - {id: insert_rod, identity: insert, object: rod, reference: board, constraints: [shape_aligned]}
  - {id: insert_wedge, identity: insert, object: wedge, reference: board, constraints: [shape_aligned]}
campaign:
  runs: 10
  time: 30
  memory: 4096
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {planner: RRTConnect}
