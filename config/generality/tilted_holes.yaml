# Generality suite (issue 12): hole axes tilted 35 and 55 degrees from vertical
# (scenes/generality/tilted_holes): cuboid 5.5 %, cylinder 7 %.
# Run: ompl-semantic bench config/generality/tilted_holes.yaml --out out/generality/tilted_holes
scene: ../../scenes/generality/tilted_holes/scene.yaml
actions:
  - {id: insert_box_peg, identity: insert, object: box_peg, reference: block_a, constraints: [shape_aligned]}
  - {id: insert_cyl_peg, identity: insert, object: cyl_peg, reference: block_b, constraints: [shape_aligned]}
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
