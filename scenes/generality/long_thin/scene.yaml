# Generality suite (issue 12): a long thin object. A rod (a 16-segment cylinder of radius 3 mm with a
# 12 mm conical tip, 150 mm long: 25.5 times its width) lies horizontally above the workspace's middle and
# must be turned tip down and inserted 40-72 mm deep into a thin blind hole in a block that stands 25 mm
# from a tall box. Swinging a body this long near the box is the difficulty, not only the fit.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fit: rod r 3.0 mm (16 segments, width 2 * 3.0 * cos(pi/16) = 5.885 mm) in holder/bore (circle
# r 3.3 mm, 16 segments, 80 mm deep): (3.3 - 3.0) cos(pi/16) = 0.294 mm = 5 %.
name: long_thin
units: metres
workspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.3]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: holder
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.05, 0.05, 0.1]
      holes: [{name: bore, section: {shape: circle, radius: 0.0033, segments: 16}, at: [0.0, 0.0], depth: 0.08}]
    pose: {position: [0.05, 0.0, 0.05]}
  - name: tower
    class: Wall
    geometry: {type: box, size: [0.04, 0.1, 0.16]}
    pose: {position: [-0.02, 0.0, 0.08]}
  - name: rod
    class: Pen
    mobility: movable
    geometry: {type: tipped_cylinder, radius: 0.003, length: 0.15, tip_length: 0.012, segments: 16}
    pose: {position: [0.1, 0.1, 0.15], orientation: [0.7071067812, 0.0, 0.7071067812, 0.0]}

places:
  - {name: BORE, hole: {body: holder, hole: bore}}
