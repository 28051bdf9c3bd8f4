# corpus case: pegs on a generated box (a generated prism is a peg of itself)
name: corpus
units: metres
workspace: {min: [-0.16, -0.06, 0.0], max: [0.16, 0.3, 0.22]}
bodies:
  - name: cap
    class: Part
    mobility: movable
    geometry:
      type: box
      size: [0.02, 0.02, 0.04]
      pegs: detect
    pose: {position: [0.06, 0.21, 0.11]}
