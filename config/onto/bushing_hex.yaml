# Mount campaign (docs/onto.md): a bushing (30 x 30 x 25 mm, hexagonal through bore) onto a hexagonal shaft (circumradius 8.0 mm, 50 mm long) on a base plate.
# Run: ompl-semantic bench config/onto/bushing_hex.yaml --out out/onto/bushing_hex
scene: ../../scenes/onto/bushing_hex/scene.yaml
actions:
  - {id: mount_bushing, identity: mount, object: bushing, reference: hex_shaft}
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
