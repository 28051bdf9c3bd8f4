# A move through a slot in a wall (docs/tasks.md): a flat bar must go from one room to the other, and the wall
# that divides the workspace has one slot it passes only turned, its 100 mm side along the slot's long side and
# its length along the slot's axis. The bar starts standing, its 100 mm side across the slot, and must end
# standing so in the other room: it turns twice.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fit: bar = box 100 x 20 x 40 mm (section 100 x 20, length 40 along its z);
#   wall/slot = rectangle 103 x 23 mm through the 20 mm wall: radial clearance 1.5 mm = 7.5 % of 20 mm.
# Topological path: ROOM_A -> slot opening -> SLOT -> slot opening -> ROOM_B (two borders, one narrow place).
#
# Layout: the wall is a block turned +90 degrees about y, so that its slot's axis is world +x and the slot's
# 103 mm side vertical; it fills the workspace's y and z (0.1 mm short of its faces), so the slot is the only way through.
name: wall_slot
units: metres
workspace: {min: [-0.25, -0.1, 0.0], max: [0.25, 0.1, 0.3]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: wall
    class: Wall
    mobility: fixed
    geometry:
      type: block
      size: [0.2998, 0.1998, 0.02]
      holes: [{name: slot, section: {shape: rectangle, size: [0.103, 0.023]}, at: [0.0, 0.0], through: true}]
    pose: {position: [0.0, 0.0, 0.15], orientation: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
  - name: bar
    class: Part
    mobility: movable
    geometry: {type: box, size: [0.1, 0.02, 0.04]}
    pose: {position: [-0.15, 0.0, 0.1], orientation: [0.7071067811865476, 0.0, 0.0, 0.7071067811865476]}

places:
  - {name: ROOM_A, region: {type: box, size: [0.24, 0.2, 0.3], pose: {position: [-0.13, 0.0, 0.15]}}}
  - {name: ROOM_B, region: {type: box, size: [0.24, 0.2, 0.3], pose: {position: [0.13, 0.0, 0.15]}}}
  - {name: SLOT, hole: {body: wall, hole: slot}}
