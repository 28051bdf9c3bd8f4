# Generality suite (issue 12): a hole upside down. A block hangs under a shelf (turned 180 degrees about x),
# so its blind hole opens downwards (towards -z) at z = 0.1425; the triangular peg starts lying on top of
# the shelf, so it must leave the shelf round one of its edges, get below it, turn leading face up and be
# inserted upwards from below. The shelf's four legs stand at its corners.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fit: peg = triangular prism, circumradius 14.0 mm (width 21.0 mm), 40 mm long; block/h_tri =
# triangle, circumradius 15.68 mm, 40 mm deep: radial clearance (15.68 - 14.0) cos(60 deg) = 0.84 mm = 4 %.
name: shelf_underside
units: metres
workspace: {min: [-0.2, -0.16, 0.0], max: [0.2, 0.16, 0.26]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: shelf
    class: Shelf
    geometry: {type: box, size: [0.3, 0.2, 0.015]}
    pose: {position: [0.0, 0.0, 0.2]}
  - name: leg_1
    class: Post
    geometry: {type: box, size: [0.015, 0.015, 0.1925]}
    pose: {position: [-0.1425, -0.0925, 0.09625]}
  - name: leg_2
    class: Post
    geometry: {type: box, size: [0.015, 0.015, 0.1925]}
    pose: {position: [-0.1425, 0.0925, 0.09625]}
  - name: leg_3
    class: Post
    geometry: {type: box, size: [0.015, 0.015, 0.1925]}
    pose: {position: [0.1425, -0.0925, 0.09625]}
  - name: leg_4
    class: Post
    geometry: {type: box, size: [0.015, 0.015, 0.1925]}
    pose: {position: [0.1425, 0.0925, 0.09625]}
  - name: block
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.08, 0.08, 0.05]
      holes: [{name: h_tri, section: {shape: regular, sides: 3, circumradius: 0.01568}, at: [0.0, 0.0], depth: 0.04}]
    pose: {position: [0.03, 0.0, 0.1675], orientation: [0.0, 1.0, 0.0, 0.0]}
  - name: tri
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 3, circumradius: 0.014, length: 0.04}
    pose: {position: [-0.08, 0.04, 0.223], orientation: [0.7071067812, 0.7071067812, 0.0, 0.0]}

places:
  - {name: H_UP, hole: {body: block, hole: h_tri}}
