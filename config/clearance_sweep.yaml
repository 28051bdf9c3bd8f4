# Clearance sweep campaign (issue #5): the same square-peg insertion at 5 %, 2 %, 1 % and 0.5 % radial
# clearance (scenes/clearance_sweep: four identical pegs and blocks, rotated copies of one another, only
# the hole's side differs). It shows how each planner scales as the passage narrows; the claim of issue #5
# is that GTO's median time grows by at most 3x across the sweep (the key configuration and the straight
# insertion do not depend on how narrow the hole is) while the success rate of the stock planners (G and
# RRT = plain RRT, RRTConnect, KPIECE1, bridge-test PRM) falls as the clearance shrinks. Compare the
# tables of summary.md, one per action, from insert_5 to insert_05.
# Run: ompl-semantic bench config/clearance_sweep.yaml --out out/clearance_sweep
#      (smoke test: --runs 1 --time 2 --only GTO,RRTConnect)
scene: ../scenes/clearance_sweep/scene.yaml
actions:
  - {id: insert_5,  identity: insert, object: peg_5,  reference: block_5,  constraints: [shape_aligned]}
  - {id: insert_2,  identity: insert, object: peg_2,  reference: block_2,  constraints: [shape_aligned]}
  - {id: insert_1,  identity: insert, object: peg_1,  reference: block_1,  constraints: [shape_aligned]}
  - {id: insert_05, identity: insert, object: peg_05, reference: block_05, constraints: [shape_aligned]}
campaign:
  runs: 20
  time: 60
  memory: 4096
  seed: 1
  # The paper's strategies run RRT inside (the library's default inner planner is RRTConnect).
  planners:
    - {strategy: G, params: {inner_planner: RRT}}
    - {strategy: GO, params: {inner_planner: RRT}}
    - {strategy: GTO, params: {inner_planner: RRT}}
    - {planner: RRT}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BITstar}  # with a bounded informed sampler, see config/pen_penbox.yaml
    - {name: PRM_bridge, planner: PRM, valid_state_sampler: bridge_test}
