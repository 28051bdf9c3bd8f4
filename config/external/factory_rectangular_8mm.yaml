# Campaign: NVIDIA Factory rectangular 8 mm peg (8 x 7 mm, chamfered edges) into its socket (8.1444 x 7.134 mm), tight, both
# from their meshes alone (hole detected, peg elements inferred). Run:
#   ompl-semantic bench config/external/factory_rectangular_8mm.yaml --out out/factory_rectangular_8mm
scene: ../../scenes/external/factory_rectangular_8mm_tight.yaml
actions:
  - {id: insert_rect_tight, identity: insert, object: peg, reference: socket, constraints: [shape_aligned]}
campaign:
  runs: 20
  time: 60
  memory: 4096
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {strategy: G, params: {inner_planner: RRT}}   # the paper's G: plain RRT (RRTConnect alone is below)
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BITstar}
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
