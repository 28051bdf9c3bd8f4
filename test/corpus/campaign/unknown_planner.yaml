# corpus case: a stock planner that OMPL does not have
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
campaign:
  runs: 1
  time: 0.5
  planners:
    - {strategy: G}
    - {planner: RRTStarr}
