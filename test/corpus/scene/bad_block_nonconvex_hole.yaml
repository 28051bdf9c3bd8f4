# corpus case: a block's hole of non-convex section (a U), which the block generator does not build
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
        - name: h_u
          section: {shape: polygon, vertices: [[-0.01, -0.01], [0.01, -0.01], [0.01, 0.01], [0.003, 0.01], [0.003, 0.0], [-0.003, 0.0], [-0.003, 0.01], [-0.01, 0.01]]}
          at: [0, 0]
          depth: 0.03
    pose: {position: [0, 0, 0.025]}
  - name: peg
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.01, 0.01, 0.04]}
    pose: {position: [0.1, 0.1, 0.15]}
places:
  - {name: P2, hole: {body: block, hole: h_u}}
