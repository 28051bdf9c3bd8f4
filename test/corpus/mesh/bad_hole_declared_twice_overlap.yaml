# corpus case: two declared holes of one mesh whose free volumes overlap (the Factory socket's one bore, declared
# twice under two names, the second 1 mm off): one region of free space cannot be two places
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
        - {name: bore, at: [0, 0, 0.008992], direction: [0, 0, -1], section: {shape: circle, radius: 0.004}, through: true}
        - {name: bore_again, at: [0.001, 0, 0.008992], direction: [0, 0, -1], section: {shape: circle, radius: 0.002}, through: true}
