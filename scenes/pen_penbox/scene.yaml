# Use-case 1 of Zhao et al. (RCIM 2022), section 4.2: insert a pen into a penbox.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Fit: the pen is a 32-segment cylinder of radius 5.0 mm (width 9.98 mm across flats) with a conical tip;
# the slot is a 32-segment blind hole of radius 5.15 mm, 100 mm deep.
# Radial clearance = (5.15 - 5.00) mm * cos(pi/32) = 0.150 mm = 1.5 % of the pen's width.
name: pen_penbox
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
    # Away from the box, lying tilted: not aligned with the slot.
    pose:
      position: [0.09, -0.07, 0.2]
      orientation: [0.8660254037844387, 0.35355339059327373, 0.35355339059327373, 0.0]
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
