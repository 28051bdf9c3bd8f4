# A task whose given order is infeasible (scenes/tasks/blocked_approach): the post, inserted first, stands in the
# way of the peg's approach to the sideways hole. With re-ordering (the default) the task planner finds that the
# peg must go first and says why the given order failed; with 'task: {reorder: false}' the task is refused (exit
# 2) with the order that works.
# Run: ompl-semantic task config/tasks/blocked_approach.yaml
scene: ../../scenes/tasks/blocked_approach/scene.yaml
actions:
  - {id: insert_post, identity: insert, object: post, reference: floor, constraints: [shape_aligned]}
  - {id: insert_peg, identity: insert, object: peg, reference: side, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRTConnect, time: 5, seed: 1}
task: {reorder: true}
