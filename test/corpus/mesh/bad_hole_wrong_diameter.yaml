# corpus case: the declared section is larger than the Factory socket's 8.1 mm bore
name: corpus
units: metres
workspace: {min: [-0.05, -0.05, 0.0], max: [0.05, 0.05, 0.1]}
bodies:
  - name: socket
    class: Container
    mobility: fixed
    geometry:
      type: mesh
      file: ../../../../shared/external/isaacgymenvs-factory/factory_round_hole_8mm_subdiv_3x.obj
      holes:
        - {name: bore, at: [0, 0, 0.008992], direction: [0, 0, -1], section: {shape: circle, radius: 0.0042}, through: true}
