# corpus case: a millimetre mesh scaled by 1e9 instead of 0.001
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
      scale: 1.0e9
