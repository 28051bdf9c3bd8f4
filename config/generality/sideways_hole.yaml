# Generality suite (issue 12): a horizontal hole axis (scenes/generality/sideways_hole): square peg 1 %.
# Run: ompl-semantic bench config/generality/sideways_hole.yaml --out out/generality/sideways_hole
scene: ../../scenes/generality/sideways_hole/scene.yaml
actions:
  - {id: insert_peg, identity: insert, object: peg, reference: block, constraints: [shape_aligned]}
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
