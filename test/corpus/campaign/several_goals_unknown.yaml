# corpus case: several_goals must be union or refuse
scene: ../../../scenes/shape_sorter/scene.yaml
actions:
  - {id: insert_o3, identity: insert, object: O3, reference: O1, constraints: [shape_aligned], several_goals: any}
campaign:
  runs: 1
  time: 0.5
  planners:
    - {strategy: GTO}
