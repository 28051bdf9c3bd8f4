# corpus case: a parameter value outside its declared range
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
campaign:
  runs: 1
  time: 0.5
  planners:
    - {planner: RRT, params: {goal_bias: 1.5}}
