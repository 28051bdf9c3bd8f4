# Generality suite (issue 12): several movable objects, where the others are obstacles. A rack with three
# blind holes (cylinder, square, hexagon) and four movable bodies: while one is planned, the other three
# stay where they are and are obstacles. The square peg stands on the rack 16 mm from the cylinder's hole;
# the hexagonal peg lies across the rack 4.8 mm beside the square hole's edge, over it; a tall movable box
# that no action moves (blocker) stands 9.4 mm from the hexagonal hole. The cylinder lies on the floor.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fits (all blind, 40 mm deep):
#   cyl (cylinder r 10.0 mm, 32 segments, 50 mm long) in hole_cyl (circle r 10.3 mm, 32): 0.3 mm x cos = 1.5 %
#   sq  (cuboid 20 x 20 x 40 mm) in hole_sq (square 21.6 mm): 0.8 mm = 4 %
#   hex (hexagon, circumradius 12.0 mm, width 20.78 mm, 40 mm long) in hole_hex (circumradius 13.44 mm):
#       (13.44 - 12.0) cos(30 deg) = 1.247 mm = 6 %
#   blocker (cuboid 30 x 30 mm) fits no hole.
name: several_movables
units: metres
workspace: {min: [-0.18, -0.15, 0.0], max: [0.18, 0.15, 0.22]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: rack
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.26, 0.09, 0.05]
      holes:
        - {name: hole_cyl, section: {shape: circle, radius: 0.0103, segments: 32}, at: [-0.08, 0.0], depth: 0.04}
        - {name: hole_sq, section: {shape: rectangle, size: [0.0216, 0.0216]}, at: [0.0, 0.0], depth: 0.04}
        - {name: hole_hex, section: {shape: regular, sides: 6, circumradius: 0.01344}, at: [0.08, 0.0], depth: 0.04}
    pose: {position: [0.0, 0.0, 0.025]}

  - name: cyl
    class: Peg
    mobility: movable
    geometry: {type: cylinder, radius: 0.01, length: 0.05, segments: 32}
    pose: {position: [0.06, -0.1, 0.011], orientation: [0.7071067812, 0.7071067812, 0.0, 0.0]}
  - name: sq
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.02, 0.02, 0.04]}
    pose: {position: [-0.04, 0.0, 0.071], orientation: [0.9659258263, 0.0, 0.0, 0.2588190451]}
  - name: hex
    class: Peg
    mobility: movable
    geometry: {type: prism, sides: 6, circumradius: 0.012, length: 0.04}
    pose: {position: [0.0, 0.026, 0.075], orientation: [0.7071067812, 0.0, 0.7071067812, 0.0]}
  - name: blocker
    class: Box
    mobility: movable
    geometry: {type: box, size: [0.03, 0.03, 0.09]}
    pose: {position: [0.08, 0.036, 0.096]}

places:
  - {name: H_CYL, hole: {body: rack, hole: hole_cyl}}
  - {name: H_SQ, hole: {body: rack, hole: hole_sq}}
  - {name: H_HEX, hole: {body: rack, hole: hole_hex}}
