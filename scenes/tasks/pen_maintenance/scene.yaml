# The pen and its box of the paper (scenes/pen_penbox: the same box, pen and fit) for a maintenance task: the pen
# starts in its box, and a box place ASIDE on the table beside it (x -0.145 to -0.03, the whole depth, 40 mm high)
# is where it is put while the box is serviced (config/tasks/pen_maintenance.yaml).
# Units: metres and radians; quaternions are [w, x, y, z].
name: pen_maintenance
units: metres
workspace: {min: [-0.15, -0.15, 0.0], max: [0.15, 0.15, 0.3]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 8}

bodies:
  - name: penbox1
    class: Penbox
    mobility: fixed
    geometry:
      type: block
      size: [0.04, 0.04, 0.11]
      holes:
        - {name: slot, section: {shape: circle, radius: 0.00515, segments: 32}, at: [0, 0], depth: 0.1}
    pose: {position: [0.0, 0.0, 0.055]}
    semantics: {shape: cuboid, colour: blue, function: contain}

  - name: pen1
    class: Pen
    mobility: movable
    geometry: {type: tipped_cylinder, radius: 0.005, length: 0.14, tip_length: 0.015, segments: 32}
    # In its box, where config/tasks: insert the pen (GTO, seed 1) leaves it: tip down, 86 mm deep.
    pose:
      position: [0.0, 0.0, 0.094]
      orientation: [0.0, 0.7071067811865476, 0.7071067811865476, 0.0]
    semantics: {colour: red, function: writing}
    elements:
      origin: [0, 0, 0]
      central_axis: [0, 0, 1]
      pointing_direction: [0, 0, 1]   # towards the tip
      symmetric_vector: [1, 0, 0]

places:
  - name: P2
    hole: {body: penbox1, hole: slot}
    complexity: narrow
  - {name: ASIDE, region: {type: box, size: [0.115, 0.28, 0.04], pose: {position: [-0.0875, 0.0, 0.02]}}}
