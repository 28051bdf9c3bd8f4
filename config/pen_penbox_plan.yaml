# Plan "insert pen1 into penbox1" (paper 4.2). Run: ompl-semantic plan config/pen_penbox_plan.yaml
scene: ../scenes/pen_penbox/scene.yaml
actions:
  - id: insert_pen
    identity: insert
    object: pen1
    reference: penbox1
    constraints: [point_to]
planning: {strategy: GTO, planner: RRT, time: 60, seed: 1}
