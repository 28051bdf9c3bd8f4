# corpus case: an empty body list
name: corpus
units: metres
workspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.3]}
bodies: []
places:
  - {name: P2, hole: {body: block, hole: h1}}
