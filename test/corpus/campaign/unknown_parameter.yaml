# corpus case: a parameter the planner does not declare
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
campaign:
  runs: 1
  time: 0.5
  planners:
    - {planner: RRT, params: {range: 0.1, goal_bais: 0.05}}
