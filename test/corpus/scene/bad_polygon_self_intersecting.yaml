# corpus case: a self-intersecting polygon section (a bow tie); a simple non-convex one is accepted
name: corpus
units: metres
workspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.3]}
bodies:
  - name: block
    class: Block
    mobility: fixed
    geometry:
      type: block
      size: [0.1, 0.1, 0.05]
      holes:
        - {name: h1, section: {shape: circle, radius: 0.01, segments: 16}, at: [0, 0], depth: 0.03}
    pose: {position: [0, 0, 0.025]}
  - name: peg
    class: Peg
    mobility: movable
    geometry: {type: polygon_prism, shape: polygon, vertices: [[0, 0], [0.02, 0.02], [0.02, 0], [0, 0.02]], length: 0.04}
    pose: {position: [0.1, 0.1, 0.15]}
places:
  - {name: P2, hole: {body: block, hole: h1}}
