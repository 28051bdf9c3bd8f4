# corpus case: a shaft capped at its tip leaves the part no length to go on
scene: _scene_mount.yaml
actions:
  - {id: mount_capped, identity: mount, object: gear, reference: capped_shaft}
