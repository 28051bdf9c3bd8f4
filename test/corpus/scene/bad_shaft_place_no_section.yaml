# corpus case: a shaft place around a body that is no prism (a block)
name: bad_shaft_place_no_section
workspace: {min: [-0.1, -0.1, 0.0], max: [0.1, 0.1, 0.2]}
bodies:
  - name: base
    class: Block
    geometry: {type: block, size: [0.05, 0.05, 0.02], holes: [{name: h, section: {shape: circle, radius: 0.005}, at: [0, 0], depth: 0.01}]}
    pose: {position: [0, 0, 0.05]}
places:
  - {name: S1, shaft: {body: base}}
