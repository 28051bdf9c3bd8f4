# Campaign of use-case 2 (paper 4.3, Figs. 17-18): the four insertions of the shape sorter.
# Run: ompl-semantic bench config/shape_sorter.yaml --out out/sorter
scene: ../scenes/shape_sorter/scene.yaml
actions:
  - {id: insert_o2, identity: insert, object: O2, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o3, identity: insert, object: O3, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o4, identity: insert, object: O4, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o5, identity: insert, object: O5, reference: O1, constraints: [shape_aligned]}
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
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    # BIT* runs with ompl_semantic::BoundedInformedPathLength as its objective (planners/OmplQuirks.h): OMPL
    # 1.5.2's informed sampler on SE(3) can otherwise loop for good in BIT*'s first batch.
    - {planner: BITstar}
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
