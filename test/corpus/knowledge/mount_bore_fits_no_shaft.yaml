# corpus case: a bore smaller than the shaft: the denial names each shaft tried and why
scene: _scene_mount.yaml
actions:
  - {id: mount_tight, identity: mount, object: tight_gear, reference: shaft}
