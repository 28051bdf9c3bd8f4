# corpus case: a word for the number of runs
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
campaign:
  runs: ten
  time: 0.5
  planners:
    - {strategy: G}
