# NVIDIA Factory round 8 mm peg and hole (Isaac Gym Envs, BSD-3-Clause), meshes used in place from
# <repository>/../shared/external/isaacgymenvs-factory (not copied). Units: metres, radians, quaternions [w, x, y, z].
#
# Nothing is measured by hand: the socket's hole is detected in its mesh (a through hole, diameter 8.1 mm per
# factory_asset_info_insertion.yaml), the peg's axis, section (diameter 7.995 mm), leading face and symmetric
# vector are inferred from its mesh. `ompl-semantic check` lists what was found; the radial gap (~0.05 mm)
# sets the motion resolution.
name: factory_round_8mm_tight
units: metres
workspace: {min: [-0.05, -0.05, 0.0], max: [0.05, 0.05, 0.12]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: socket
    class: Container
    mobility: fixed
    geometry:
      type: mesh
      file: ../../../shared/external/isaacgymenvs-factory/factory_round_hole_8mm_subdiv_3x.obj
      holes: detect
    pose: {position: [0.0, 0.0, 0.0]}

  - name: peg
    class: Peg
    mobility: movable
    geometry:
      type: mesh
      file: ../../../shared/external/isaacgymenvs-factory/factory_round_peg_8mm_tight.obj
    # Above the socket, tilted by 30 degrees about x.
    pose:
      position: [0.02, -0.015, 0.04]
      orientation: [0.9659258262890683, 0.25881904510252074, 0.0, 0.0]

places:
  - name: P2
    hole: {body: socket, hole: hole1}
    complexity: narrow
