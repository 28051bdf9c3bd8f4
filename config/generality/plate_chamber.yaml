# Generality suite (issue 12): two narrow borders in a row (scenes/generality/plate_chamber): the peg
# passes the plate's through hole (10 %) into the chamber, then goes into the offset blind socket (2 %).
# Run: ompl-semantic bench config/generality/plate_chamber.yaml --out out/generality/plate_chamber
scene: ../../scenes/generality/plate_chamber/scene.yaml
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
