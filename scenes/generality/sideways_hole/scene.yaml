# Generality suite (issue 12): a horizontal hole axis. A block mounted on a vertical back plate, rotated
# -90 degrees about the world y axis, so that its blind hole opens sideways (towards -x) 100 mm above the
# floor. The square peg starts standing upright on the floor behind a screen (160 mm high, 200 mm wide,
# 100 mm in front of the opening) and must go over or round it and be laid on its side to enter.
# The tightest fit of the suite.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fit: peg = cuboid 16 x 16 x 50 mm (width 16 mm) in block/slot = square 16.32 mm, 60 mm deep:
# radial clearance 0.16 mm = 1 %.
name: sideways_hole
units: metres
workspace: {min: [-0.15, -0.15, 0.0], max: [0.16, 0.15, 0.22]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: back_plate
    class: Wall
    geometry: {type: box, size: [0.01, 0.24, 0.2]}
    pose: {position: [0.145, 0.0, 0.1]}
  - name: screen
    class: Wall
    geometry: {type: box, size: [0.01, 0.2, 0.16]}
    pose: {position: [-0.04, 0.0, 0.08]}
  - name: block
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.06, 0.06, 0.08]
      holes: [{name: slot, section: {shape: rectangle, size: [0.01632, 0.01632]}, at: [0.0, 0.0], depth: 0.06}]
    pose: {position: [0.1, 0.0, 0.1], orientation: [0.7071067812, 0.0, -0.7071067812, 0.0]}
  - name: peg
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.016, 0.016, 0.05]}
    pose: {position: [-0.1, 0.06, 0.05], orientation: [0.9396926208, 0.0, 0.0, 0.3420201433]}

places:
  - {name: SLOT, hole: {body: block, hole: slot}}
