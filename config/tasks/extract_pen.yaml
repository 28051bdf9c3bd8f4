# Extract the pen from its box (scenes/tasks/pen_maintenance), as a campaign: GTO against stock planners given the
# same goal region (docs/results/2026-12-17-tasks.md). Also a plan file: ompl-semantic plan config/tasks/extract_pen.yaml
scene: ../../scenes/tasks/pen_maintenance/scene.yaml
actions:
  - {id: extract_pen, identity: extract, object: pen1, reference: penbox1}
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
