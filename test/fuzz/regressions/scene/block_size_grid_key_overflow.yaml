# corpus case: a block 1e127 m across (found by fuzz_scene: the mesh welding's integer grid key overflowed)
name: corpus
units: metres
workspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.3]}
bodies:
  - name: block
    class: Block
    mobility: fixed
    geometry:
      type: block
      size: [0.1, 5.5e127, 0.05]
      holes:
        - {name: h1, section: {shape: circle, radius: 0.01, segments: 16}, at: [0, 0], depth: 0.02}
    pose: {position: [0, 0, 0.025]}
