# Campaign: the AGH insertion board's four pegs into their holes, everything found in the meshes (holes
# detected, pegs inferred; the rules send each peg to the hole of its shape). Run:
#   ompl-semantic bench config/external/agh_insertion_box.yaml --out out/agh_insertion_box
scene: ../../scenes/external/agh_insertion_box.yaml
actions:
  - {id: insert_peg4, identity: insert, object: peg4, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg6, identity: insert, object: peg6, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg8, identity: insert, object: peg8, reference: board, constraints: [shape_aligned]}
  - {id: insert_peg12, identity: insert, object: peg12, reference: board, constraints: [shape_aligned]}
campaign:
  runs: 20
  time: 60
  memory: 4096
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {strategy: G, params: {inner_planner: RRT}}   # the paper's G: plain RRT (RRTConnect alone is below)
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BITstar}
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
