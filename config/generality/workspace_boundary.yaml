# Generality suite (issue 12): a hole 15 mm from two workspace faces, under a low ceiling
# (scenes/generality/workspace_boundary): pentagonal peg, 2 %.
# Run: ompl-semantic bench config/generality/workspace_boundary.yaml --out out/generality/workspace_boundary
scene: ../../scenes/generality/workspace_boundary/scene.yaml
actions:
  - {id: insert_pent, identity: insert, object: pent, reference: corner, constraints: [shape_aligned]}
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
