# Generality suite (issue 12): a start inside a closed room with one window (scenes/generality/enclosure_window):
# out through the 50 mm window, then into a hexagonal hole, 9 %.
# Run: ompl-semantic bench config/generality/enclosure_window.yaml --out out/generality/enclosure_window
scene: ../../scenes/generality/enclosure_window/scene.yaml
actions:
  - {id: insert_hex, identity: insert, object: hex, reference: target, constraints: [shape_aligned]}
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
