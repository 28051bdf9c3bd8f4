# A service task on a shaft (scenes/onto/gear_shaft, docs/onto.md): mount the gear onto the shaft, take it off
# again over the shaft's tip (extract: the reverse of the mount), then mount it once more.
# Run: ompl-semantic task config/tasks/gear_service.yaml
scene: ../../scenes/onto/gear_shaft/scene.yaml
actions:
  - {id: mount_gear, identity: mount, object: gear, reference: shaft}
  - {id: take_gear_off, identity: extract, object: gear, reference: shaft}
  - {id: mount_gear_again, identity: mount, object: gear, reference: shaft}
planning: {strategy: GTO, planner: RRTConnect, time: 30, seed: 1}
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
