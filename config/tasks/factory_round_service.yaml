# A maintenance task on NVIDIA Factory's round 8 mm peg and socket (meshes made by others, used in place from
# ../shared/external through scenes/external/factory_round_8mm_loose.yaml): insert the peg, take it out along the
# socket's axis, insert it again.
# Run: ompl-semantic task config/tasks/factory_round_service.yaml    As a campaign: ompl-semantic bench config/tasks/factory_round_service.yaml
scene: ../../scenes/external/factory_round_8mm_loose.yaml
actions:
  - {id: insert_peg, identity: insert, object: peg, reference: socket, constraints: [point_to]}
  - {id: extract_peg, identity: extract, object: peg, reference: socket, depends_on: [insert_peg]}
  - {id: reinsert_peg, identity: insert, object: peg, reference: socket, constraints: [point_to], depends_on: [extract_peg]}
planning: {strategy: GTO, planner: RRTConnect, time: 30, seed: 1}
campaign:
  unit: task
  runs: 5
  time: 5
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
