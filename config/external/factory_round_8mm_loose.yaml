# Campaign: NVIDIA Factory round 8 mm peg into its socket, tight (gap ~0.05 mm) and loose (~0.057 mm), both
# from their meshes alone (hole detected, peg elements inferred). Run:
#   ompl-semantic bench config/external/factory_round_8mm_loose.yaml --out out/factory_round_8mm_loose
# The tight and loose pairs are two scenes, so this file plans the loose one and
# factory_round_8mm.yaml the tight one.
scene: ../../scenes/external/factory_round_8mm_loose.yaml
actions:
  - {id: insert_round_loose, identity: insert, object: peg, reference: socket, constraints: [point_to]}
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
