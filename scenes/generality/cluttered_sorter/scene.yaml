# Generality suite (issue 12): a cluttered approach. A shape-sorter-like block with four blind holes under a
# low roof (70 mm above the block's top, on four posts), and a wall (200 mm high, across the whole
# workspace) between the block and the four objects, which start behind the wall. Each object must go over
# the wall, come down in the 45 mm gap between the wall and the roof's edge or around the roof's sides, and
# slide under the roof to its hole. Clearances differ from the paper's sorter.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fits (radial clearance = smallest gap between the aligned sections; width = the object's
# smallest cross-section width):
#   O2 cylinder r 15.0 mm (32 segments, width 29.93 mm) in hole_cyl r 15.9 mm (32): 0.9 mm x cos = 3 %
#   O3 triangle, circumradius 18.0 mm (width 27.0 mm) in hole_tri circumradius 21.24 mm: 1.62 mm = 6 %
#   O4 cuboid 30 x 20 mm (width 20 mm) in hole_box 30.6 x 20.6 mm: 0.3 mm = 1.5 %
#   O5 pentagon, circumradius 17.0 mm (width 30.75 mm) in hole_pent circumradius 20.041 mm: 2.46 mm = 8 %
name: cluttered_sorter
units: metres
workspace: {min: [-0.25, -0.25, 0.0], max: [0.25, 0.25, 0.3]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: O1
    class: ShapeSorter
    mobility: fixed
    geometry:
      type: block
      size: [0.2, 0.2, 0.06]
      holes:
        - {name: hole_cyl,  section: {shape: circle, radius: 0.0159, segments: 32},      at: [-0.05, -0.05], depth: 0.05}
        - {name: hole_box,  section: {shape: rectangle, size: [0.0306, 0.0206]},         at: [0.05, -0.05],  depth: 0.05}
        - {name: hole_pent, section: {shape: regular, sides: 5, circumradius: 0.020041}, at: [-0.05, 0.05],  depth: 0.05}
        - {name: hole_tri,  section: {shape: regular, sides: 3, circumradius: 0.02124},  at: [0.05, 0.05],   depth: 0.05}
    pose: {position: [-0.04, 0.0, 0.03]}
    semantics: {shape: cuboid, colour: yellow, function: sort}
  - name: roof
    class: Roof
    geometry: {type: box, size: [0.26, 0.26, 0.01]}
    pose: {position: [-0.04, 0.0, 0.135]}
  - name: post_1
    class: Post
    geometry: {type: box, size: [0.01, 0.01, 0.13]}
    pose: {position: [-0.165, -0.125, 0.065]}
  - name: post_2
    class: Post
    geometry: {type: box, size: [0.01, 0.01, 0.13]}
    pose: {position: [-0.165, 0.125, 0.065]}
  - name: post_3
    class: Post
    geometry: {type: box, size: [0.01, 0.01, 0.13]}
    pose: {position: [0.085, -0.125, 0.065]}
  - name: post_4
    class: Post
    geometry: {type: box, size: [0.01, 0.01, 0.13]}
    pose: {position: [0.085, 0.125, 0.065]}
  - name: wall
    class: Wall
    geometry: {type: box, size: [0.01, 0.5, 0.2]}
    pose: {position: [0.14, 0.0, 0.1]}

  - name: O2
    class: ShapedObject
    mobility: movable
    geometry: {type: cylinder, radius: 0.015, length: 0.04, segments: 32}
    pose: {position: [0.2, -0.15, 0.08], orientation: [0.9238795325112867, 0.3826834323650898, 0.0, 0.0]}
    semantics: {colour: red}
  - name: O3
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 3, circumradius: 0.018, length: 0.04}
    pose: {position: [0.2, 0.15, 0.08], orientation: [0.9238795325112867, 0.0, 0.3826834323650898, 0.0]}
    semantics: {colour: green}
  - name: O4
    class: ShapedObject
    mobility: movable
    geometry: {type: box, size: [0.03, 0.02, 0.04]}
    pose: {position: [0.2, -0.05, 0.08], orientation: [0.7071067811865476, 0.7071067811865476, 0.0, 0.0]}
    semantics: {colour: blue}
  - name: O5
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 5, circumradius: 0.017, length: 0.04}
    pose: {position: [0.2, 0.05, 0.08], orientation: [0.9238795325112867, 0.2705980500730985, 0.2705980500730985, 0.0]}
    semantics: {colour: orange}

places:
  - {name: P2, hole: {body: O1, hole: hole_cyl}}
  - {name: P3, hole: {body: O1, hole: hole_box}}
  - {name: P4, hole: {body: O1, hole: hole_pent}}
  - {name: P5, hole: {body: O1, hole: hole_tri}}
