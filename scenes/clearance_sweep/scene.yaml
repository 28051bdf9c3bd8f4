# Clearance sweep (issue #5): the same square-peg insertion at 5 %, 2 %, 1 % and 0.5 % radial clearance.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Four identical square pegs (cuboids 20 x 20 x 40 mm) and four identical blocks (60 x 60 x 60 mm) with one
# blind square hole each, 50 mm deep; only the hole's side differs. Radial clearance = (hole side - peg
# side) / 2, width = the peg's smallest cross-section width = 20 mm:
#   peg_5  in block_5  (hole 22.0 mm): 1.0 mm = 5.0 %
#   peg_2  in block_2  (hole 20.8 mm): 0.4 mm = 2.0 %
#   peg_1  in block_1  (hole 20.4 mm): 0.2 mm = 1.0 %
#   peg_05 in block_05 (hole 20.2 mm): 0.1 mm = 0.5 %
#
# Why a square peg: it is the classic peg-in-hole benchmark; its section is exact (no polygonised circle,
# so the clearance is exactly (hole - peg) / 2 with no cos(pi/n) factor, and the width is the side); and
# unlike a cylinder it must also be turned about its axis (SameDirection of the symmetric vectors), so
# the goal is a narrow region in all six dimensions, which is where the stock planners fail.
#
# Layout: the four (block, peg) pairs are copies of pair 0 rotated by 0, 90, 180 and 270 degrees about the
# world z axis through the workspace centre (the workspace is symmetric about it too), so each insertion
# sees the same start offset, start tilt, approach and neighbours; only the clearance differs. Pair 0:
# block centre [0.09375, 0, 0.03] (hole opening at z = 0.06), peg at [0.14375, 0.06, 0.20] (offset
# [0.05, 0.06, 0.14] from the opening's centre), tilted 60 degrees about [1, 1, 0] / sqrt(2). Block k and
# peg k carry the same rotation R_z(k * 90 deg). 0.09375 m = 24 octree cells of 1/256 m, so every hole's
# axis lies on a cell boundary and the four holes get the same free octree cells (the octree is
# symmetric under the 90-degree rotations as well).
#
# The motion resolution is derived from the smallest clearance (0.1 mm -> 0.05 mm) and is therefore the
# same for all four insertions.
name: clearance_sweep
units: metres
workspace: {min: [-0.25, -0.25, 0.0], max: [0.25, 0.25, 0.3]}
default_place: {name: P0, complexity: free}
free_space: {octree_depth: 7}

bodies:
  # ---- blocks (fixed) ----
  - name: block_5
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.06, 0.06, 0.06]
      holes: [{name: hole_5, section: {shape: rectangle, size: [0.022, 0.022]}, at: [0, 0], depth: 0.05}]
    pose: {position: [0.09375, 0.0, 0.03]}
    semantics: {shape: cuboid, colour: grey, function: contain}
  - name: block_2
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.06, 0.06, 0.06]
      holes: [{name: hole_2, section: {shape: rectangle, size: [0.0208, 0.0208]}, at: [0, 0], depth: 0.05}]
    pose: {position: [0.0, 0.09375, 0.03], orientation: [0.7071067811865476, 0.0, 0.0, 0.7071067811865476]}
    semantics: {shape: cuboid, colour: grey, function: contain}
  - name: block_1
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.06, 0.06, 0.06]
      holes: [{name: hole_1, section: {shape: rectangle, size: [0.0204, 0.0204]}, at: [0, 0], depth: 0.05}]
    pose: {position: [-0.09375, 0.0, 0.03], orientation: [0.0, 0.0, 0.0, 1.0]}
    semantics: {shape: cuboid, colour: grey, function: contain}
  - name: block_05
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.06, 0.06, 0.06]
      holes: [{name: hole_05, section: {shape: rectangle, size: [0.0202, 0.0202]}, at: [0, 0], depth: 0.05}]
    pose: {position: [0.0, -0.09375, 0.03], orientation: [0.7071067811865476, 0.0, 0.0, -0.7071067811865476]}
    semantics: {shape: cuboid, colour: grey, function: contain}

  # ---- pegs (movable), all the same cuboid; pose = R_z(k * 90 deg) * pose of peg_5 ----
  - name: peg_5
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.02, 0.02, 0.04]}
    pose: {position: [0.14375, 0.06, 0.2], orientation: [0.8660254037844387, 0.3535533905932737, 0.3535533905932737, 0.0]}
    semantics: {colour: red}
  - name: peg_2
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.02, 0.02, 0.04]}
    pose: {position: [-0.06, 0.14375, 0.2], orientation: [0.6123724356957946, 0.0, 0.5, 0.6123724356957945]}
    semantics: {colour: green}
  - name: peg_1
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.02, 0.02, 0.04]}
    pose: {position: [-0.14375, -0.06, 0.2], orientation: [0.0, -0.3535533905932737, 0.3535533905932737, 0.8660254037844387]}
    semantics: {colour: blue}
  - name: peg_05
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.02, 0.02, 0.04]}
    pose: {position: [0.06, -0.14375, 0.2], orientation: [0.6123724356957945, 0.5, 0.0, -0.6123724356957946]}
    semantics: {colour: orange}

places:
  - {name: H5,  hole: {body: block_5,  hole: hole_5}}
  - {name: H2,  hole: {body: block_2,  hole: hole_2}}
  - {name: H1,  hole: {body: block_1,  hole: hole_1}}
  - {name: H05, hole: {body: block_05, hole: hole_05}}
