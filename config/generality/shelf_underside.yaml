# Generality suite (issue 12): a hole that opens downwards under a shelf (scenes/generality/shelf_underside):
# triangular peg inserted upwards, 4 %.
# Run: ompl-semantic bench config/generality/shelf_underside.yaml --out out/generality/shelf_underside
scene: ../../scenes/generality/shelf_underside/scene.yaml
actions:
  - {id: insert_tri, identity: insert, object: tri, reference: block, constraints: [shape_aligned]}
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
