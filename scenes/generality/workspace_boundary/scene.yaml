# Generality suite (issue 12): a hole near the workspace boundary. A block stands in the (+x, +y) corner of
# a small workspace, flush with two of its faces; its pentagonal hole's axis is 15 mm from both, and the
# workspace's ceiling is 70 mm above the opening, so the positions around the goal that a sampler may use
# are cut off on three sides. A low wall (70 mm high) across most of the workspace separates the peg's
# start from the block: the way round it is a 40 mm gap along the +y face, next to the block; over it
# there are 40 mm left below the ceiling.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fit: peg = pentagonal prism, circumradius 10.0 mm (width 10 (1 + cos 36 deg) = 18.09 mm), 40 mm
# long, in corner/h_pent = pentagon, circumradius 10.447 mm, 30 mm deep:
# (10.447 - 10.0) cos(36 deg) = 0.362 mm = 2 %.
name: workspace_boundary
units: metres
workspace: {min: [-0.1, -0.1, 0.0], max: [0.1, 0.1, 0.11]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: corner
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.06, 0.06, 0.04]
      holes: [{name: h_pent, section: {shape: regular, sides: 5, circumradius: 0.010447}, at: [0.015, 0.015], depth: 0.03}]
    pose: {position: [0.07, 0.07, 0.02]}
  - name: wall
    class: Wall
    geometry: {type: box, size: [0.01, 0.16, 0.07]}
    pose: {position: [0.0, -0.02, 0.035]}
  - name: pent
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 5, circumradius: 0.01, length: 0.04}
    pose: {position: [-0.06, -0.05, 0.07], orientation: [0.5, 0.5, 0.5, 0.5]}

places:
  - {name: H_CORNER, hole: {body: corner, hole: h_pent}}
