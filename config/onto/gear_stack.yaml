# Mount campaign (docs/onto.md): a stack of two gears: gear2 onto the shaft on which gear1 already sits (it stops on gear1).
# Run: ompl-semantic bench config/onto/gear_stack.yaml --out out/onto/gear_stack
scene: ../../scenes/onto/gear_stack/scene.yaml
actions:
  - {id: mount_gear2, identity: mount, object: gear2, reference: shaft}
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
