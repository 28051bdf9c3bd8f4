# Campaign of use-case 1 (paper 4.2, Fig. 11): insert the pen into the penbox with the five strategies and
# the stock OMPL planners. Run: ompl-semantic bench config/pen_penbox.yaml --out out/pen
scene: ../scenes/pen_penbox/scene.yaml
actions:
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
campaign:
  runs: 20
  time: 60
  memory: 4096
  seed: 1
  # The paper's strategies run RRT inside (the library's default inner planner is RRTConnect).
  planners:
    - {strategy: G, params: {inner_planner: RRT}}
    - {strategy: GT, params: {inner_planner: RRT}}
    - {strategy: GTS, params: {inner_planner: RRT}}
    - {strategy: GO, params: {inner_planner: RRT}}
    - {strategy: GTO, params: {inner_planner: RRT}}
    - {planner: RRT}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    # BIT* runs with ompl_semantic::BoundedInformedPathLength as its objective (planners/OmplQuirks.h): OMPL
    # 1.5.2's informed sampler on SE(3) can otherwise loop for good in BIT*'s first batch.
    - {planner: BITstar}
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
