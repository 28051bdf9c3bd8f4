# corpus case: pegs: detect on a part with no protrusion (the socket cube with a hole, as a movable part)
name: corpus
units: metres
workspace: {min: [-0.16, -0.06, 0.0], max: [0.16, 0.3, 0.22]}
bodies:
  - name: socket
    class: Part
    mobility: movable
    geometry: {type: mesh, file: ../../../scenes/parts/cap_circle/socket.obj, pegs: detect}
    pose: {position: [0.0, 0.1, 0.1]}
