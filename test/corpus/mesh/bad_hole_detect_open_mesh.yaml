# corpus case: `holes: detect` on an open mesh whose sections do not close (a square tube without caps)
name: corpus
units: metres
workspace: {min: [-0.1, -0.1, 0.0], max: [0.1, 0.1, 0.1]}
bodies:
  - name: tube
    class: Container
    mobility: fixed
    geometry:
      type: mesh
      file: data/open_tube.obj
      holes: detect
