# Service of a gear stack (scenes/onto/gear_stack_service, docs/onto.md): gear2 goes onto the shaft above gear1,
# then both come off. The order given takes gear1 off first, which gear2 above it blocks: with re-ordering on, the
# task planner finds the order that works (gear2 off and aside first) and says why the given one did not.
# Run: ompl-semantic task config/tasks/gear_stack_service.yaml
scene: ../../scenes/onto/gear_stack_service/scene.yaml
actions:
  - {id: mount_top, identity: mount, object: gear2, reference: shaft}
  - {id: take_off_bottom, identity: extract, object: gear1, reference: shaft}
  - {id: take_off_top, identity: extract, object: gear2, reference: shaft}
  - {id: top_aside, identity: move, object: gear2, pose: {position: [0.08, 0.08, 0.1]}, depends_on: [take_off_top]}
planning: {strategy: GTO, planner: RRTConnect, time: 3, seed: 1}
task: {reorder: true}
