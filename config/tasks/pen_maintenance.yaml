# A maintenance task on the pen box (scenes/tasks/pen_maintenance): the pen starts in its box; take it out along
# the box's axis, lay it aside on the table (its side down), then insert it again.
# Run: ompl-semantic task config/tasks/pen_maintenance.yaml
scene: ../../scenes/tasks/pen_maintenance/scene.yaml
actions:
  - {id: extract_pen, identity: extract, object: pen1, reference: penbox1}
  - {id: lay_pen_aside, identity: put, object: pen1, reference: ASIDE, face_down: [1, 0, 0]}
  - {id: insert_pen, identity: insert, object: pen1, reference: penbox1, constraints: [point_to]}
planning: {strategy: GTO, planner: RRTConnect, time: 30, seed: 1}
# As a campaign (`ompl-semantic bench` on this file): each run is the whole task, for each planner below, every
# action of it planned by that planner given the same goal region (docs/tasks.md, docs/results/).
campaign:
  unit: task
  runs: 10
  time: 5
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
