# Generality suite (issue 12): the 12-gon prism into the 12-gon hole whose section is rotated by 0.1745 rad
# (scenes/generality/rotated_12gon), the issue's rotated-section case (1.2 % clearance: tight enough that the roll matters).
# Run: ompl-semantic bench config/generality/rotated_12gon.yaml --out out/generality/rotated_12gon
scene: ../../scenes/generality/rotated_12gon/scene.yaml
actions:
  - {id: insert_p12, identity: insert, object: p12, reference: block, constraints: [shape_aligned]}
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
