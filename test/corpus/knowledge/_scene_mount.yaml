# helper: mount cases - a plate with a free shaft and a capped one, a gear whose bore fits, one whose bore is
# too small, and a brick with no bore
name: mount_cases
workspace: {min: [-0.15, -0.15, 0.0], max: [0.15, 0.15, 0.25]}
bodies:
  - name: plate
    class: BasePlate
    geometry: {type: box, size: [0.26, 0.2, 0.01]}
    pose: {position: [0, 0, 0.005]}
  - name: shaft
    class: Shaft
    geometry: {type: cylinder, radius: 0.01, length: 0.06}
    pose: {position: [-0.06, 0, 0.04]}
  - name: capped_shaft
    class: Shaft
    geometry: {type: cylinder, radius: 0.01, length: 0.06}
    pose: {position: [0.06, 0, 0.04]}
  - name: cap
    class: Cap
    geometry: {type: box, size: [0.04, 0.04, 0.005]}
    pose: {position: [0.06, 0, 0.0725]}
  - name: gear
    class: Gear
    mobility: movable
    geometry:
      type: block
      size: [0.05, 0.05, 0.02]
      holes: [{name: bore, section: {shape: circle, radius: 0.0102}, at: [0, 0], through: true}]
    pose: {position: [0.0, 0.08, 0.15]}
  - name: tight_gear
    class: Gear
    mobility: movable
    geometry:
      type: block
      size: [0.05, 0.05, 0.02]
      holes: [{name: bore, section: {shape: circle, radius: 0.0098}, at: [0, 0], through: true}]
    pose: {position: [0.0, -0.08, 0.15]}
  - name: brick
    class: Brick
    mobility: movable
    geometry: {type: box, size: [0.03, 0.03, 0.02]}
    pose: {position: [-0.08, 0.08, 0.2]}
places:
  - {name: S1, shaft: {body: shaft}}
  - {name: S2, shaft: {body: capped_shaft}}
