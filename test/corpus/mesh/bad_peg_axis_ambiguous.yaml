# corpus case: a movable mesh without elements whose prism axis cannot be inferred (a cube)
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
        - {name: h1, section: {shape: regular, sides: 4, circumradius: 0.015}, at: [0, 0], depth: 0.03}
    pose: {position: [0, 0, 0.025]}
  - name: cube
    class: Peg
    mobility: movable
    geometry: {type: mesh, file: data/cube.obj}
    pose: {position: [0.1, 0.1, 0.15]}
places:
  - {name: P2, hole: {body: block, hole: h1}}
