# Generality suite (issue 12): hole axes far from vertical, tilted. Two blocks, each with one blind hole:
# block_a is tilted 35 degrees about the world y axis (its hole opens towards [0.574, 0, 0.819]); block_b
# is tilted 55 degrees about [1, -1, 0] / sqrt(2) (its hole opens towards [-0.579, -0.579, 0.574]). Both
# lean towards the workspace centre, where the pegs start on the far side.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fits:
#   box_peg (cuboid 30 x 20 x 40 mm, width 20 mm) in block_a/h_a (rectangle 32.2 x 22.2 mm, 45 mm deep):
#     1.1 mm = 5.5 %
#   cyl_peg (cylinder r 10.0 mm, 32 segments, 50 mm long) in block_b/h_b (circle r 11.4 mm, 32 segments,
#     50 mm deep): 1.4 mm x cos(pi/32) = 7 %
name: tilted_holes
units: metres
workspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.25]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: block_a
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.08, 0.08, 0.06]
      holes: [{name: h_a, section: {shape: rectangle, size: [0.0322, 0.0222]}, at: [0.0, 0.0], depth: 0.045}]
    pose: {position: [-0.08, 0.0, 0.08], orientation: [0.9537169507, 0.0, 0.3007057995, 0.0]}
  - name: block_b
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.07, 0.07, 0.07]
      holes: [{name: h_b, section: {shape: circle, radius: 0.0114, segments: 32}, at: [0.0, 0.0], depth: 0.05}]
    pose: {position: [0.08, 0.08, 0.09], orientation: [0.8870108332, 0.3265055756, -0.3265055756, 0.0]}

  - name: box_peg
    class: Peg
    mobility: movable
    geometry: {type: box, size: [0.03, 0.02, 0.04]}
    pose: {position: [0.1, -0.12, 0.12], orientation: [0.7933533403, -0.1211480524, 0.5451662356, 0.2422961047]}
  - name: cyl_peg
    class: Peg
    mobility: movable
    geometry: {type: cylinder, radius: 0.01, length: 0.05, segments: 32}
    pose: {position: [-0.1, 0.12, 0.14], orientation: [0.2588190451, 0.4604870697, -0.1841948279, 0.8288767254]}

places:
  - {name: H_A, hole: {body: block_a, hole: h_a}}
  - {name: H_B, hole: {body: block_b, hole: h_b}}
