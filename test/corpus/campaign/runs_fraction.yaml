# corpus case: a fractional number of runs
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
campaign:
  runs: 2.5
  time: 0.5
  planners:
    - {strategy: G}
