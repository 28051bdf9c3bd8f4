# corpus case: a blind hole declared deeper than the mesh's (the first body's declaration is right, the second's goes 3 mm too deep)
name: corpus
units: metres
workspace: {min: [-0.1, -0.1, 0.0], max: [0.1, 0.1, 0.1]}
bodies:
  - name: plate
    class: Container
    mobility: fixed
    geometry: {type: mesh, file: data/blind_square_hole.obj, holes: [{name: h, at: [0, 0, 0.01], direction: [0, 0, -1], section: {shape: circle, radius: 0.003}, depth: 0.012}]}
    pose: {position: [0.05, 0, 0.01]}
  - name: socket
    class: Container
    mobility: fixed
    geometry: {type: mesh, file: data/blind_square_hole.obj, holes: [{name: h, at: [0, 0, 0.01], direction: [0, 0, -1], section: {shape: circle, radius: 0.003}, depth: 0.015}]}
    pose: {position: [-0.05, 0, 0.01]}
