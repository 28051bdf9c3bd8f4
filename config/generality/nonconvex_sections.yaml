# Generality suite (issue 11): non-convex sections (scenes/generality/nonconvex_sections): a cross, a key and a U
# peg, each 0.2 mm smaller on each side than its hole in one mesh socket; holes detected, pegs inferred.
# Run: ompl-semantic bench config/generality/nonconvex_sections.yaml --out out/generality/nonconvex_sections
scene: ../../scenes/generality/nonconvex_sections/scene.yaml
actions:
  - {id: insert_cross, identity: insert, object: cross_peg, reference: socket, constraints: [shape_aligned]}
  - {id: insert_key, identity: insert, object: key_peg, reference: socket, constraints: [shape_aligned]}
  - {id: insert_u, identity: insert, object: u_peg, reference: socket, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRTConnect, time: 60, seed: 1}
campaign:
  runs: 20
  time: 60
  memory: 4096
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {strategy: G, params: {inner_planner: RRT}}   # the paper's G: plain RRT (RRTConnect alone is below)
    - {strategy: GT}
    - {strategy: GTS}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BITstar}  # with a bounded informed sampler (README, BIT*)
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
