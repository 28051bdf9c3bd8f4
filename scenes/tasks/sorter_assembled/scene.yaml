# The shape sorter with its four objects in their holes (where config/tasks/shape_sorter.yaml, GTO seed 1, leaves
# them: upright, their leading faces 34.4 mm deep) and the four trays of scenes/tasks/sorter_trays beside the
# block: the start of a disassembly (config/tasks/shape_sorter_disassembly.yaml).
# Units: metres and radians; quaternions are [w, x, y, z].
name: sorter_assembled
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
    pose: {position: [-0.05, -0.05, 0.0456]}
    semantics: {colour: red}
  - name: O3
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 3, circumradius: 0.018, length: 0.04}
    pose: {position: [0.05, 0.05, 0.0456]}
    semantics: {colour: green}
  - name: O4
    class: ShapedObject
    mobility: movable
    geometry: {type: box, size: [0.03, 0.02, 0.04]}
    pose: {position: [0.05, -0.05, 0.0456]}
    semantics: {colour: blue}
  - name: O5
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 5, circumradius: 0.017, length: 0.04}
    pose: {position: [-0.05, 0.05, 0.0456]}
    semantics: {colour: orange}

places:
  - {name: P2, hole: {body: O1, hole: hole_cyl}}
  - {name: P3, hole: {body: O1, hole: hole_box}}
  - {name: P4, hole: {body: O1, hole: hole_pent}}
  - {name: P5, hole: {body: O1, hole: hole_tri}}
  - {name: TRAY_E, region: {type: box, size: [0.12, 0.1, 0.06], pose: {position: [0.18, 0.0, 0.03]}}}
  - {name: TRAY_W, region: {type: box, size: [0.12, 0.1, 0.06], pose: {position: [-0.18, 0.0, 0.03]}}}
  - {name: TRAY_N, region: {type: box, size: [0.1, 0.12, 0.06], pose: {position: [0.0, 0.18, 0.03]}}}
  - {name: TRAY_S, region: {type: box, size: [0.1, 0.12, 0.06], pose: {position: [0.0, -0.18, 0.03]}}}
