# Generality suite (issue 12): three narrow borders in a row. A cylindrical peg must pass a through hole in
# the top plate (8 %), cross chamber C1, pass an offset through hole in the middle plate (5 %), cross
# chamber C2 and go into an offset blind hole in the base (3 %). No two holes are on one vertical line.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fits: peg = cylinder r 8.0 mm (32 segments), 50 mm long; every hole is a 32-segment circle with
# the same vertex angles, so radial clearance = (R - r) cos(pi/32) and width = 2 r cos(pi/32), i.e.
# relative clearance = (R - r) / (2 r):
#   top/h_top    R 9.28 mm, through, 15 mm long: 1.28 mm (x cos) = 8 %
#   middle/h_mid R 8.80 mm, through, 15 mm long: 0.80 mm (x cos) = 5 %
#   base/h_goal  R 8.48 mm, blind, 40 mm deep:   0.48 mm (x cos) = 3 %
# Topological path: P1 -> H_TOP -> C1 -> H_MID -> C2 -> H_GOAL: 5 borders, 3 narrow places.
#
# Layout: base z 0..0.05, chamber C2 z 0.05..0.12, middle plate z 0.12..0.135, chamber C1 z 0.135..0.205,
# top plate z 0.205..0.22. Four walls (z 0.05..0.205) close both chambers; the middle plate fits between
# them. Each chamber is 70 mm high for the 50 mm peg. Holes (plate frames = world xy): top [-0.04, -0.04],
# middle [0.04, -0.02], base [-0.03, 0.04].
name: three_plates
units: metres
workspace: {min: [-0.15, -0.15, 0.0], max: [0.15, 0.15, 0.34]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: base
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.18, 0.18, 0.05]
      holes: [{name: h_goal, section: {shape: circle, radius: 0.00848, segments: 32}, at: [-0.03, 0.04], depth: 0.04}]
    pose: {position: [0.0, 0.0, 0.025]}
  - name: wall_east
    class: Wall
    geometry: {type: box, size: [0.01, 0.18, 0.155]}
    pose: {position: [0.085, 0.0, 0.1275]}
  - name: wall_west
    class: Wall
    geometry: {type: box, size: [0.01, 0.18, 0.155]}
    pose: {position: [-0.085, 0.0, 0.1275]}
  - name: wall_north
    class: Wall
    geometry: {type: box, size: [0.16, 0.01, 0.155]}
    pose: {position: [0.0, 0.085, 0.1275]}
  - name: wall_south
    class: Wall
    geometry: {type: box, size: [0.16, 0.01, 0.155]}
    pose: {position: [0.0, -0.085, 0.1275]}
  - name: middle
    class: Plate
    geometry:
      type: block
      size: [0.16, 0.16, 0.015]
      holes: [{name: h_mid, section: {shape: circle, radius: 0.0088, segments: 32}, at: [0.04, -0.02], through: true}]
    pose: {position: [0.0, 0.0, 0.1275]}
  - name: top
    class: Plate
    geometry:
      type: block
      size: [0.18, 0.18, 0.015]
      holes: [{name: h_top, section: {shape: circle, radius: 0.00928, segments: 32}, at: [-0.04, -0.04], through: true}]
    pose: {position: [0.0, 0.0, 0.2125]}

  - name: peg
    class: Peg
    mobility: movable
    geometry: {type: cylinder, radius: 0.008, length: 0.05, segments: 32}
    pose: {position: [0.08, 0.1, 0.29], orientation: [0.6427876097, 0.232146523, 0.3869108717, 0.6190573948]}
    semantics: {colour: blue}

places:
  - {name: H_TOP, hole: {body: top, hole: h_top}}
  - {name: C1, region: {type: box, size: [0.16, 0.16, 0.07], pose: {position: [0.0, 0.0, 0.17]}}}
  - {name: H_MID, hole: {body: middle, hole: h_mid}}
  - {name: C2, region: {type: box, size: [0.16, 0.16, 0.07], pose: {position: [0.0, 0.0, 0.085]}}}
  - {name: H_GOAL, hole: {body: base, hole: h_goal}}
