# Generality suite (issue 12): rotated sections of every other kind (scenes/generality/rotated_sections):
# triangle (rotation 0.5, 6 %), rectangle (0.3, 1.5 %), hexagon (hole 0.2, peg 0.3, 4 %), given pentagon
# (0.4, 3 %).
# Run: ompl-semantic bench config/generality/rotated_sections.yaml --out out/generality/rotated_sections
scene: ../../scenes/generality/rotated_sections/scene.yaml
actions:
  - {id: insert_tri, identity: insert, object: tri, reference: block, constraints: [shape_aligned]}
  - {id: insert_rect, identity: insert, object: rect, reference: block, constraints: [shape_aligned]}
  - {id: insert_hex, identity: insert, object: hex, reference: block, constraints: [shape_aligned]}
  - {id: insert_poly, identity: insert, object: poly, reference: block, constraints: [shape_aligned]}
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
