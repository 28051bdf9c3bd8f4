# Extract each object of the assembled shape sorter (scenes/tasks/sorter_assembled) alone, as a campaign: GTO
# against stock planners given the same goal region (docs/results/2026-12-17-tasks.md). Also a plan file:
# ompl-semantic plan config/tasks/extract_sorter.yaml --action N
scene: ../../scenes/tasks/sorter_assembled/scene.yaml
actions:
  - {id: extract_o2, identity: extract, object: O2, reference: O1}
  - {id: extract_o3, identity: extract, object: O3, reference: O1}
  - {id: extract_o4, identity: extract, object: O4, reference: O1}
  - {id: extract_o5, identity: extract, object: O5, reference: O1}
planning: {strategy: GTO, planner: RRTConnect, time: 10, seed: 1}
campaign:
  runs: 10
  time: 5
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BKPIECE1}
