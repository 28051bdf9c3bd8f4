# Mount campaign (docs/onto.md): a square plate washer (24 x 24 x 3 mm, bore r 6.3 mm) onto the shank r 6 mm of a bolt standing in a plate.
# Run: ompl-semantic bench config/onto/washer_bolt.yaml --out out/onto/washer_bolt
scene: ../../scenes/onto/washer_bolt/scene.yaml
actions:
  - {id: mount_washer, identity: mount, object: washer, reference: shank}
planning: {strategy: GTO, planner: RRTConnect, time: 60, seed: 1}
campaign:
  runs: 20
  time: 60
  memory: 4096
  seed: 1
  planners:
    - {strategy: GTO}
    - {strategy: GO}
    - {planner: RRTConnect}
    - {planner: KPIECE1}
    - {planner: BKPIECE1}
