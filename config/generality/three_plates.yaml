# Generality suite (issue 12): three narrow borders in a row (scenes/generality/three_plates): top plate
# through hole (8 %), chamber C1, middle plate through hole (5 %), chamber C2, blind hole in the base (3 %).
# Run: ompl-semantic bench config/generality/three_plates.yaml --out out/generality/three_plates
scene: ../../scenes/generality/three_plates/scene.yaml
actions:
  - {id: insert_peg, identity: insert, object: peg, reference: base, constraints: [shape_aligned]}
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
