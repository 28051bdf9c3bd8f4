# corpus case: pegs declared on a fixed body (a fixed prism is a shaft, not a peg)
name: corpus
units: metres
workspace: {min: [-0.16, -0.06, 0.0], max: [0.16, 0.3, 0.22]}
bodies:
  - name: cap
    class: Part
    mobility: fixed
    geometry:
      type: mesh
      file: ../../../scenes/parts/cap_circle/cap.obj
      pegs:
        - {name: spigot, at: [0.0, 0.06, 0.0], direction: [0.0, 1.0, 0.0], section: {shape: circle, radius: 0.01, segments: 48}, length: 0.02}
    pose: {position: [0.06, 0.21, 0.11]}
