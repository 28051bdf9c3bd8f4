# corpus case: a body placed 3e20 m away
name: corpus
units: metres
workspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.3]}
bodies:
  - name: peg
    class: Peg
    mobility: movable
    geometry: {type: cylinder, radius: 0.009, length: 0.04}
    pose: {position: [3.0e20, 0.1, 0.15]}
