# corpus case: a campaign unit that is neither action nor task
scene: ../../../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
campaign:
  unit: tasks
  runs: 1
  time: 0.5
  planners:
    - {strategy: G}
