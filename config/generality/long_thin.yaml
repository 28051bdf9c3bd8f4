# Generality suite (issue 12): a long thin rod, 25.5 times its width (scenes/generality/long_thin), 5 %.
# Run: ompl-semantic bench config/generality/long_thin.yaml --out out/generality/long_thin
scene: ../../scenes/generality/long_thin/scene.yaml
actions:
  - {id: insert_rod, identity: insert, object: rod, reference: holder, constraints: [shape_aligned]}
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
