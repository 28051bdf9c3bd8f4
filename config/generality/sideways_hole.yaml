# Generality suite (issue 12): a horizontal hole axis (scenes/generality/sideways_hole): square peg 1 %.
# Run: ompl-semantic bench config/generality/sideways_hole.yaml --out out/generality/sideways_hole
scene: ../../scenes/generality/sideways_hole/scene.yaml
actions:
  - {id: insert_peg, identity: insert, object: peg, reference: block, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRT, time: 60, seed: 1}
campaign:
  runs: 20
  time: 60
  memory: 4096
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {strategy: G}
    - {strategy: GT}
    - {strategy: GTS}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BITstar}  # with a bounded informed sampler (README, BIT*)
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
