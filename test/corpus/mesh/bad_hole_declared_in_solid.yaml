# corpus case: a hole declared where the mesh is solid (a corner of the Factory round 8 mm socket)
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
        - name: bore
          at: [0.009, 0.009, 0.008992]
          direction: [0, 0, -1]
          section: {shape: circle, radius: 0.002, segments: 32}
          depth: 0.005
