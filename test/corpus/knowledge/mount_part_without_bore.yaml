# corpus case: mount a part that has no bore
scene: _scene_mount.yaml
actions:
  - {id: mount_brick, identity: mount, object: brick, reference: shaft}
