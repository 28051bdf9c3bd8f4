# Plan the four insertions of the shape sorter (paper 4.3). Run with --action 1..4.
scene: ../scenes/shape_sorter/scene.yaml
actions:
  - {id: insert_o2, identity: insert, object: O2, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o3, identity: insert, object: O3, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o4, identity: insert, object: O4, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o5, identity: insert, object: O5, reference: O1, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRT, time: 60, seed: 1}
