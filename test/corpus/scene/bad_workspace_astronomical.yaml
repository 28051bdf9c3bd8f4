# corpus case: a workspace that reaches 1e9 m (a unit mistake; the octree cannot resolve it)
name: corpus
units: metres
workspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 1.0e9, 0.3]}
bodies:
  - name: peg
    class: Peg
    mobility: movable
    geometry: {type: cylinder, radius: 0.009, length: 0.04}
    pose: {position: [0.1, 0.1, 0.15]}
