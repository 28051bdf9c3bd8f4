# corpus case: a through hole declared on a blind one
name: corpus
units: metres
workspace: {min: [-0.1, -0.1, 0.0], max: [0.1, 0.1, 0.1]}
bodies:
  - name: socket
    class: Container
    mobility: fixed
    geometry:
      type: mesh
      file: data/blind_square_hole.obj
      holes:
        - {name: pocket, at: [0, 0, 0.01], direction: [0, 0, -1], section: {shape: regular, sides: 4, circumradius: 0.006, rotation: 0.7853981633974483}, through: true}
    pose: {position: [0, 0, 0.01]}
