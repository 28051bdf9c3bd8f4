# Generality suite (issue 12): several movable objects, the others obstacles (scenes/generality/several_movables):
# cylinder 1.5 %, square 4 % (beside the lying hexagon), hexagon 6 % (beside the blocker).
# Run: ompl-semantic bench config/generality/several_movables.yaml --out out/generality/several_movables
scene: ../../scenes/generality/several_movables/scene.yaml
actions:
  - {id: insert_cyl, identity: insert, object: cyl, reference: rack, constraints: [shape_aligned]}
  - {id: insert_sq, identity: insert, object: sq, reference: rack, constraints: [shape_aligned]}
  - {id: insert_hex, identity: insert, object: hex, reference: rack, constraints: [shape_aligned]}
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
