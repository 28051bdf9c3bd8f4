# A disassembly of the shape sorter (scenes/tasks/sorter_assembled): the four objects start in their holes; take
# each out along its hole's axis and put it, as it stands, in a tray beside the block.
# Run: ompl-semantic task config/tasks/shape_sorter_disassembly.yaml
scene: ../../scenes/tasks/sorter_assembled/scene.yaml
actions:
  - {id: extract_o2, identity: extract, object: O2, reference: O1}
  - {id: tray_o2, identity: put, object: O2, reference: TRAY_E}
  - {id: extract_o3, identity: extract, object: O3, reference: O1}
  - {id: tray_o3, identity: put, object: O3, reference: TRAY_N}
  - {id: extract_o4, identity: extract, object: O4, reference: O1}
  - {id: tray_o4, identity: put, object: O4, reference: TRAY_W}
  - {id: extract_o5, identity: extract, object: O5, reference: O1}
  - {id: tray_o5, identity: put, object: O5, reference: TRAY_S}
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
