# A task whose given order is infeasible (docs/tasks.md, re-ordering): a tall post goes into a hole of the floor
# plate, right in front of a sideways hole in the face of a block; once the post stands there, the short peg
# can no longer come in along the sideways hole's axis. The other order works: the peg first (it sticks out of
# the face 24-40 mm, short of the post's hole), then the post.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fits: post = box 20 x 20 x 120 mm into floor/h_post, square 20.8 mm, 25 mm deep: 0.4 mm = 2 %;
#   peg = box 20 x 20 x 60 mm into side/h_side, square 20.8 mm, 40 mm deep: 0.4 mm = 2 %.
# Layout: the floor plate's top is z = 0.03, h_post's axis x = 0.055; the side block is turned +90 degrees about
# y, its holed face at x = 0, h_side's axis at z = 0.081 along world +x. The peg, aligned in front of that face
# (x 0.001 to 0.061), and the post standing in h_post (x 0.0446 to 0.0654, up to z 0.1375) overlap.
name: blocked_approach
units: metres
workspace: {min: [-0.15, -0.1, 0.0], max: [0.15, 0.1, 0.25]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: floor
    class: Plate
    mobility: fixed
    geometry:
      type: block
      size: [0.3, 0.2, 0.03]
      holes: [{name: h_post, section: {shape: rectangle, size: [0.0208, 0.0208]}, at: [0.055, 0.0], depth: 0.025}]
    pose: {position: [0.0, 0.0, 0.015]}
  - name: side
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.1, 0.1, 0.06]
      holes: [{name: h_side, section: {shape: rectangle, size: [0.0208, 0.0208]}, at: [0.0, 0.0], depth: 0.04}]
    pose: {position: [-0.03, 0.0, 0.081], orientation: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
  - name: post
    class: Part
    mobility: movable
    geometry: {type: box, size: [0.02, 0.02, 0.12]}
    pose: {position: [-0.1, 0.03, 0.19], orientation: [0.7071067811865476, 0.7071067811865476, 0.0, 0.0]}
  - name: peg
    class: Part
    mobility: movable
    geometry: {type: box, size: [0.02, 0.02, 0.06]}
    pose: {position: [0.1, -0.06, 0.17], orientation: [0.9238795325112867, 0.3826834323650898, 0.0, 0.0]}

places:
  - {name: H_POST, hole: {body: floor, hole: h_post}}
  - {name: H_SIDE, hole: {body: side, hole: h_side}}
