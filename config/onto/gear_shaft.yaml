# Mount campaign (docs/onto.md): a gear (a 60 x 60 x 20 mm block with a through bore r 10.2 mm) onto a round shaft r 10.0 mm, 60 mm long, on a base plate.
# Run: ompl-semantic bench config/onto/gear_shaft.yaml --out out/onto/gear_shaft
scene: ../../scenes/onto/gear_shaft/scene.yaml
actions:
  - {id: mount_gear, identity: mount, object: gear, reference: shaft}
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
