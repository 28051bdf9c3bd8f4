# corpus case: a task whose order fails while another order works, with re-ordering off
scene: ../../../scenes/tasks/blocked_approach/scene.yaml
actions:
  - {id: insert_post, identity: insert, object: post, reference: floor, constraints: [shape_aligned]}
  - {id: insert_peg, identity: insert, object: peg, reference: side, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRTConnect, time: 2, seed: 1}
task: {reorder: false}
