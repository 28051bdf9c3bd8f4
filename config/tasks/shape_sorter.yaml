# The whole shape sorter (paper 4.3) as one task: the four insertions in a row, each object an obstacle once it
# is in its hole, and its hole occupied for the rules of the next insertions.
# Run: ompl-semantic task config/tasks/shape_sorter.yaml [--out DIR] [--json]
scene: ../../scenes/shape_sorter/scene.yaml
actions:
  - {id: insert_o2, identity: insert, object: O2, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o3, identity: insert, object: O3, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o4, identity: insert, object: O4, reference: O1, constraints: [shape_aligned]}
  - {id: insert_o5, identity: insert, object: O5, reference: O1, constraints: [shape_aligned]}
planning: {strategy: GTO, planner: RRTConnect, time: 30, seed: 1}
# As a campaign, `bench` plans each insertion alone on the scene as the file gives it: the single-action GTO medians
# the whole task is compared with (docs/results/2026-12-17-tasks.md). `bench --unit task` runs the whole task
# instead, for each planner below.
campaign:
  runs: 20
  time: 30
  seed: 1
  planners:
    - {strategy: GTO}
