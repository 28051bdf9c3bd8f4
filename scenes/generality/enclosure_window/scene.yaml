# Generality suite (issue 12): a start inside an enclosure with one window. The hexagonal peg starts in a
# closed box room (floor, roof, three walls and a front wall with one square window, 50 x 50 mm, through
# its 10 mm thickness) and must leave through the window, then go into a blind hexagonal hole in a block
# outside the room. The window is wide (free), the hole narrow.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fits: peg = hexagonal prism, circumradius 12.0 mm (width 20.78 mm), 40 mm long;
#   target/h_hex = hexagon, circumradius 14.16 mm, 40 mm deep: (14.16 - 12.0) cos(30 deg) = 1.87 mm = 9 %
#   front/window = square 50 mm (another shape: no fit is measured; the peg's 46.6 mm diagonal passes).
# Topological path: ROOM -> B_ROOM_WINDOW -> WINDOW -> B_P1_WINDOW -> P1 -> B_P1_H_GOAL -> H_GOAL
# (3 borders, 1 narrow place). The start lies in ROOM, not in the default place.
#
# Layout: room interior x -0.16..-0.04, y -0.07..0.07, z 0.01..0.13; the front wall (x -0.04..-0.03) is a
# block turned +90 degrees about y so that its hole's axis is world +x; the window's centre is at
# y = 0.03, z = 0.05. The target block stands at [0.1, 0, 0.025].
name: enclosure_window
units: metres
workspace: {min: [-0.2, -0.15, 0.0], max: [0.2, 0.15, 0.25]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: floor
    class: Wall
    geometry: {type: box, size: [0.14, 0.16, 0.01]}
    pose: {position: [-0.1, 0.0, 0.005]}
  - name: roof
    class: Roof
    geometry: {type: box, size: [0.14, 0.16, 0.01]}
    pose: {position: [-0.1, 0.0, 0.135]}
  - name: back
    class: Wall
    geometry: {type: box, size: [0.01, 0.16, 0.12]}
    pose: {position: [-0.165, 0.0, 0.07]}
  - name: side_north
    class: Wall
    geometry: {type: box, size: [0.12, 0.01, 0.12]}
    pose: {position: [-0.1, 0.075, 0.07]}
  - name: side_south
    class: Wall
    geometry: {type: box, size: [0.12, 0.01, 0.12]}
    pose: {position: [-0.1, -0.075, 0.07]}
  - name: front
    class: Wall
    geometry:
      type: block
      size: [0.12, 0.16, 0.01]
      holes: [{name: window, section: {shape: rectangle, size: [0.05, 0.05]}, at: [0.02, 0.03], through: true}]
    pose: {position: [-0.035, 0.0, 0.07], orientation: [0.7071067812, 0.0, 0.7071067812, 0.0]}
  - name: target
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.08, 0.08, 0.05]
      holes: [{name: h_hex, section: {shape: regular, sides: 6, circumradius: 0.01416}, at: [0.0, 0.0], depth: 0.04}]
    pose: {position: [0.1, 0.0, 0.025]}
  - name: hex
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 6, circumradius: 0.012, length: 0.04}
    pose: {position: [-0.11, -0.02, 0.07], orientation: [0.9238795325, 0.3610451155, 0.04011612394, -0.1203483718]}

places:
  - {name: ROOM, region: {type: box, size: [0.12, 0.14, 0.12], pose: {position: [-0.1, 0.0, 0.07]}}}
  - {name: WINDOW, hole: {body: front, hole: window}}
  - {name: H_GOAL, hole: {body: target, hole: h_hex}}
