# Generality suite (issue 12): a deep hole, 10.4 times as deep as it is wide. A square bar 130 mm long must
# be inserted 55-99 mm deep (the goal region: 50-90 % of the hole's depth) into a blind square hole 110 mm
# deep, so the insertion itself is long and every state along it is in the narrow passage. A screen
# (280 mm high) stands between the bar's start and the well, so the bar must go round or over it first.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fit: bar = cuboid 10 x 10 x 130 mm (width 10 mm) in well/shaft = square 10.6 mm, 110 mm deep:
# radial clearance 0.3 mm = 3 %; depth / hole width = 110 / 10.6 = 10.4.
name: deep_hole
units: metres
workspace: {min: [-0.15, -0.15, 0.0], max: [0.15, 0.15, 0.35]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: well
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.05, 0.05, 0.13]
      holes: [{name: shaft, section: {shape: rectangle, size: [0.0106, 0.0106]}, at: [0.0, 0.0], depth: 0.11}]
    pose: {position: [0.0, 0.0, 0.065]}
  - name: screen
    class: Wall
    geometry: {type: box, size: [0.01, 0.12, 0.28]}
    pose: {position: [0.045, -0.03, 0.14]}
  - name: bar
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.01, 0.01, 0.13]}
    pose: {position: [0.1, -0.06, 0.2], orientation: [0.9238795325, 0.3610451155, 0.04011612394, -0.1203483718]}

places:
  - {name: SHAFT, hole: {body: well, hole: shaft}}
