# corpus case: a part with a declared peg also given a pointing direction (the peg's is the part's)
name: corpus
units: metres
workspace: {min: [-0.16, -0.06, 0.0], max: [0.16, 0.3, 0.22]}
bodies:
  - name: cap
    class: Part
    mobility: movable
    geometry:
      type: mesh
      file: ../../../scenes/parts/cap_circle/cap.obj
      pegs:
        - {name: spigot, at: [0.0, 0.06, 0.0], direction: [0.0, 1.0, 0.0], section: {shape: circle, radius: 0.01, segments: 48}, length: 0.02}
    elements: {pointing_direction: [0, 0, -1]}
    pose: {position: [0.06, 0.21, 0.11]}
