# Plan "insert peg into socket" with the NVIDIA Factory rectangular 8 mm tight pair.
# Run: ompl-semantic plan config/external/factory_rectangular_8mm_tight_plan.yaml
scene: ../../scenes/external/factory_rectangular_8mm_tight.yaml
actions:
  - {id: insert_peg, identity: insert, object: peg, reference: socket, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRT, time: 60, seed: 1}
