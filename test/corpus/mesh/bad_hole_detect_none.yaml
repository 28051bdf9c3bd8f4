# corpus case: `holes: detect` on a mesh without any hole (a closed cube)
name: corpus
units: metres
workspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.3]}
bodies:
  - name: socket
    class: Container
    mobility: fixed
    geometry: {type: mesh, file: data/cube.obj, holes: detect}
    pose: {position: [0, 0, 0.01]}
