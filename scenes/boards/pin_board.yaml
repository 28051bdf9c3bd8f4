# A pin board with duplicate holes: four cuboid holes, two cylindrical and two triangular ones in a fixed block,
# and four movable objects beside it (two cuboid pegs, a cylinder, a triangular prism). Every insertion has
# several fitting holes: the rules' goal is their union, ranked by goal_rank (by default the topological cost
# from the object's start); see README "Several goal places".
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Fits (as in scenes/shape_sorter): cuboid 30 x 20 mm in 30.8 x 20.8 mm (0.4 mm); cylinder r 15.0 mm in r 15.4 mm
# (0.4 mm); triangular prism circumradius 18 mm in 19 mm (0.5 mm).
name: pin_board
units: metres
workspace: {min: [-0.3, -0.25, 0.0], max: [0.3, 0.25, 0.3]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: board
    class: ShapeSorter
    mobility: fixed
    geometry:
      type: block
      size: [0.3, 0.2, 0.05]
      holes:
        - {name: box_a, section: {shape: rectangle, size: [0.0308, 0.0208]},       at: [-0.105, 0.05],  depth: 0.04}
        - {name: cyl_a, section: {shape: circle, radius: 0.0154, segments: 32},    at: [-0.035, 0.05],  depth: 0.04}
        - {name: tri_a, section: {shape: regular, sides: 3, circumradius: 0.019},  at: [0.035, 0.05],   depth: 0.04}
        - {name: box_b, section: {shape: rectangle, size: [0.0308, 0.0208]},       at: [0.105, 0.05],   depth: 0.04}
        - {name: box_c, section: {shape: rectangle, size: [0.0308, 0.0208]},       at: [-0.105, -0.05], depth: 0.04}
        - {name: tri_b, section: {shape: regular, sides: 3, circumradius: 0.019},  at: [-0.035, -0.05], depth: 0.04}
        - {name: cyl_b, section: {shape: circle, radius: 0.0154, segments: 32},    at: [0.035, -0.05],  depth: 0.04}
        - {name: box_d, section: {shape: rectangle, size: [0.0308, 0.0208]},       at: [0.105, -0.05],  depth: 0.04}
    pose: {position: [0.0, 0.0, 0.025]}
    semantics: {shape: cuboid, colour: grey, function: hold}

  - name: peg1
    class: ShapedObject
    mobility: movable
    geometry: {type: box, size: [0.03, 0.02, 0.04]}
    pose: {position: [0.22, 0.15, 0.2], orientation: [0.7071067811865476, 0.7071067811865476, 0.0, 0.0]}
    semantics: {colour: blue}
  - name: peg2
    class: ShapedObject
    mobility: movable
    geometry: {type: box, size: [0.03, 0.02, 0.04]}
    pose: {position: [-0.22, -0.15, 0.2], orientation: [0.9238795325112867, 0.0, 0.3826834323650898, 0.0]}
    semantics: {colour: red}
  - name: rod
    class: ShapedObject
    mobility: movable
    geometry: {type: cylinder, radius: 0.015, length: 0.04, segments: 32}
    pose: {position: [0.22, -0.15, 0.2], orientation: [0.9238795325112867, 0.3826834323650898, 0.0, 0.0]}
    semantics: {colour: green}
  - name: wedge
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 3, circumradius: 0.018, length: 0.04}
    pose: {position: [-0.22, 0.15, 0.2], orientation: [0.9238795325112867, 0.0, 0.3826834323650898, 0.0]}
    semantics: {colour: yellow}

places:
  - {name: P2, hole: {body: board, hole: box_a}}
  - {name: P3, hole: {body: board, hole: cyl_a}}
  - {name: P4, hole: {body: board, hole: tri_a}}
  - {name: P5, hole: {body: board, hole: box_b}}
  - {name: P6, hole: {body: board, hole: box_c}}
  - {name: P7, hole: {body: board, hole: tri_b}}
  - {name: P8, hole: {body: board, hole: cyl_b}}
  - {name: P9, hole: {body: board, hole: box_d}}
