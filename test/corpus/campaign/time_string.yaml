# corpus case: a word for the time limit
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
campaign:
  runs: 1
  time: fast
  planners:
    - {strategy: G}
