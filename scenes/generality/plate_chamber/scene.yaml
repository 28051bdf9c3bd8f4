# Generality suite (issue 12): two narrow borders in a row. A square peg must pass a through hole in a
# plate (10 % clearance) into a closed chamber, cross the chamber and go into a blind hole (2 %) in the
# chamber's floor, offset 85 mm sideways from the first hole, so the two holes are never on one line.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fits (radial clearance = (hole side - peg side) / 2; width = the peg's side, 20 mm):
#   peg (cuboid 20 x 20 x 40 mm) in plate/window (square 24.0 mm, through, 20 mm long): 2.0 mm = 10 %
#   peg in base/socket (square 20.8 mm, blind, 35 mm deep): 0.4 mm = 2 %
# Topological path: P1 -> B_P1_H_PLATE -> H_PLATE -> B_CHAMBER_H_PLATE -> CHAMBER -> B_CHAMBER_H_GOAL -> H_GOAL
# (3 borders, 2 narrow places: the plate's hole and the goal hole).
#
# Layout: base block z 0..0.05 (socket at [0.04, 0.03]); four walls z 0.05..0.12 close the chamber on its
# sides; the plate z 0.12..0.14 is its lid (window at [-0.04, 0]). The chamber is 70 mm high, so the 40 mm
# peg can leave the plate's hole completely before it moves sideways. The peg starts above the plate,
# tilted 70 degrees, and its start sees neither hole along a straight line into the socket.
name: plate_chamber
units: metres
workspace: {min: [-0.15, -0.15, 0.0], max: [0.15, 0.15, 0.3]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: base
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.2, 0.2, 0.05]
      holes: [{name: socket, section: {shape: rectangle, size: [0.0208, 0.0208]}, at: [0.04, 0.03], depth: 0.035}]
    pose: {position: [0.0, 0.0, 0.025]}
  - name: wall_east
    class: Wall
    geometry: {type: box, size: [0.01, 0.2, 0.07]}
    pose: {position: [0.095, 0.0, 0.085]}
  - name: wall_west
    class: Wall
    geometry: {type: box, size: [0.01, 0.2, 0.07]}
    pose: {position: [-0.095, 0.0, 0.085]}
  - name: wall_north
    class: Wall
    geometry: {type: box, size: [0.18, 0.01, 0.07]}
    pose: {position: [0.0, 0.095, 0.085]}
  - name: wall_south
    class: Wall
    geometry: {type: box, size: [0.18, 0.01, 0.07]}
    pose: {position: [0.0, -0.095, 0.085]}
  - name: plate
    class: Plate
    mobility: fixed
    geometry:
      type: block
      size: [0.2, 0.2, 0.02]
      holes: [{name: window, section: {shape: rectangle, size: [0.024, 0.024]}, at: [-0.04, 0.0], through: true}]
    pose: {position: [0.0, 0.0, 0.13]}

  - name: peg
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.02, 0.02, 0.04]}
    pose: {position: [0.07, -0.08, 0.22], orientation: [0.8191520443, 0.3441458618, -0.4588611491, 0.0]}
    semantics: {colour: red}

places:
  - {name: H_PLATE, hole: {body: plate, hole: window}}
  - {name: CHAMBER, region: {type: box, size: [0.18, 0.18, 0.07], pose: {position: [0.0, 0.0, 0.085]}}}
  - {name: H_GOAL, hole: {body: base, hole: socket}}
