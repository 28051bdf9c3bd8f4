# AGH CEAI scene_props insertion board (Apache-2.0): a 60 x 240 x 50 mm box with four shaped through holes and
# the four prism pegs, meshes used in place from <repository>/../shared/external/agh-ceai-scene_props (not
# copied; STL in millimetres, hence scale 0.001). Units: metres, radians, quaternions [w, x, y, z].
#
# Nothing is measured by hand: `holes: detect` finds the 4-, 6-, 8- and 12-gon holes (hole1..hole4 along y,
# at y = -90, -30, 30, 90 mm), each peg's axis, section, shape, leading face and symmetric vector are inferred
# from its mesh, and the rules send each peg to the hole of its own shape.
name: agh_insertion_box
units: metres
workspace: {min: [-0.2, -0.25, 0.0], max: [0.25, 0.25, 0.3]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: board
    class: Container
    mobility: fixed
    geometry:
      type: mesh
      file: ../../../shared/external/agh-ceai-scene_props/holes/insertion_box_t5mm.stl
      scale: 0.001
      holes: detect
    pose: {position: [0.0, 0.0, 0.025]}

  # The pegs stand beside the board, each tilted by 20 degrees about y.
  - name: peg4
    class: Peg
    mobility: movable
    geometry: {type: mesh, file: ../../../shared/external/agh-ceai-scene_props/pegs/4gon_peg.stl, scale: 0.001}
    pose: {position: [0.14, -0.09, 0.1], orientation: [0.984807753012208, 0.0, 0.17364817766693033, 0.0]}
  - name: peg6
    class: Peg
    mobility: movable
    geometry: {type: mesh, file: ../../../shared/external/agh-ceai-scene_props/pegs/6gon_peg.stl, scale: 0.001}
    pose: {position: [0.14, -0.03, 0.1], orientation: [0.984807753012208, 0.0, 0.17364817766693033, 0.0]}
  - name: peg8
    class: Peg
    mobility: movable
    geometry: {type: mesh, file: ../../../shared/external/agh-ceai-scene_props/pegs/8gon_peg.stl, scale: 0.001}
    pose: {position: [0.14, 0.03, 0.1], orientation: [0.984807753012208, 0.0, 0.17364817766693033, 0.0]}
  - name: peg12
    class: Peg
    mobility: movable
    geometry: {type: mesh, file: ../../../shared/external/agh-ceai-scene_props/pegs/12gon_peg.stl, scale: 0.001}
    pose: {position: [0.14, 0.09, 0.1], orientation: [0.984807753012208, 0.0, 0.17364817766693033, 0.0]}

places:
  - {name: P4, hole: {body: board, hole: hole1}, complexity: narrow}
  - {name: P6, hole: {body: board, hole: hole2}, complexity: narrow}
  - {name: P8, hole: {body: board, hole: hole3}, complexity: narrow}
  - {name: P12, hole: {body: board, hole: hole4}, complexity: narrow}
