# Use-case 2 of Zhao et al. (RCIM 2022), section 4.3: a shape sorter. A fixed block O1 with four blind
# holes and four movable objects O2-O5 of matching shapes lying beside it.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Fits (radial clearance = smallest gap between the cross-sections when centred and aligned; width = the
# object's smallest cross-section width):
#   O2 cylinder, r 15.0 mm (32 segments, width 29.93 mm) in hole_cyl r 15.4 mm: 0.399 mm = 1.33 %
#   O3 triangular prism, circumradius 18.0 mm (width 27.0 mm) in hole_tri circumradius 19.0 mm:
#      apothem 9.0 -> 9.5 mm: 0.500 mm = 1.85 %
#   O4 cuboid 30 x 20 mm (width 20 mm) in hole_box 30.8 x 20.8 mm: 0.400 mm = 2.0 %
#   O5 pentagonal prism, circumradius 17.0 mm (width 30.75 mm) in hole_pent circumradius 17.6 mm:
#      apothem 13.753 -> 14.239 mm: 0.485 mm = 1.58 %
name: shape_sorter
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
        - {name: hole_cyl,  section: {shape: circle, radius: 0.0154, segments: 32},     at: [-0.05, -0.05], depth: 0.05}
        - {name: hole_box,  section: {shape: rectangle, size: [0.0308, 0.0208]},        at: [0.05, -0.05],  depth: 0.05}
        - {name: hole_pent, section: {shape: regular, sides: 5, circumradius: 0.0176},  at: [-0.05, 0.05],  depth: 0.05}
        - {name: hole_tri,  section: {shape: regular, sides: 3, circumradius: 0.019},   at: [0.05, 0.05],   depth: 0.05}
    pose: {position: [0.0, 0.0, 0.03]}
    semantics: {shape: cuboid, colour: yellow, function: sort}

  - name: O2
    class: ShapedObject
    mobility: movable
    geometry: {type: cylinder, radius: 0.015, length: 0.04, segments: 32}
    pose: {position: [0.17, -0.15, 0.2], orientation: [0.9238795325112867, 0.3826834323650898, 0.0, 0.0]}
    semantics: {colour: red}
  - name: O3
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 3, circumradius: 0.018, length: 0.04}
    pose: {position: [0.17, 0.15, 0.2], orientation: [0.9238795325112867, 0.0, 0.3826834323650898, 0.0]}
    semantics: {colour: green}
  - name: O4
    class: ShapedObject
    mobility: movable
    geometry: {type: box, size: [0.03, 0.02, 0.04]}
    pose: {position: [-0.17, -0.15, 0.2], orientation: [0.7071067811865476, 0.7071067811865476, 0.0, 0.0]}
    semantics: {colour: blue}
  - name: O5
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 5, circumradius: 0.017, length: 0.04}
    pose: {position: [-0.17, 0.15, 0.2], orientation: [0.9238795325112867, 0.2705980500730985, 0.2705980500730985, 0.0]}
    semantics: {colour: orange}

places:
  - {name: P2, hole: {body: O1, hole: hole_cyl}}
  - {name: P3, hole: {body: O1, hole: hole_box}}
  - {name: P4, hole: {body: O1, hole: hole_pent}}
  - {name: P5, hole: {body: O1, hole: hole_tri}}
