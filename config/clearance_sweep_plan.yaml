# Plan the four insertions of the clearance sweep (issue #5): the same square peg into the same block at
# 5 %, 2 %, 1 % and 0.5 % radial clearance. Run with --action 1..4, e.g.
#   ompl-semantic plan config/clearance_sweep_plan.yaml --action 4 --strategy GO
scene: ../scenes/clearance_sweep/scene.yaml
actions:
  - {id: insert_5,  identity: insert, object: peg_5,  reference: block_5,  constraints: [shape_aligned]}
  - {id: insert_2,  identity: insert, object: peg_2,  reference: block_2,  constraints: [shape_aligned]}
  - {id: insert_1,  identity: insert, object: peg_1,  reference: block_1,  constraints: [shape_aligned]}
  - {id: insert_05, identity: insert, object: peg_05, reference: block_05, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRT, time: 60, seed: 1}
