# Generality suite (issue 12): the sorter-like block behind a wall and under a low roof
# (scenes/generality/cluttered_sorter): cylinder 3 %, triangle 6 %, cuboid 1.5 %, pentagon 8 %.
# Run: ompl-semantic bench config/generality/cluttered_sorter.yaml --out out/generality/cluttered_sorter
scene: ../../scenes/generality/cluttered_sorter/scene.yaml
actions:
  - {id: insert_o2, identity: insert, object: O2, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o3, identity: insert, object: O3, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o4, identity: insert, object: O4, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o5, identity: insert, object: O5, reference: O1, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRTConnect, time: 60, seed: 1}
campaign:
  runs: 20
  time: 60
  memory: 4096
  seed: 1
  planners:
    - {strategy: GTO}
    - {name: GTO_no_corridor, strategy: GTO, params: {corridor: false}}   # the inner planner takes the steps out of sight
    - {strategy: GO}
    - {strategy: G, params: {inner_planner: RRT}}   # the paper's G: plain RRT (RRTConnect alone is below)
    - {strategy: GT}
    - {strategy: GTS}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BITstar}  # with a bounded informed sampler (README, BIT*)
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
