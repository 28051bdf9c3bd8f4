# Generality suite (issue 12): a rotated section, the issue's own case. A 12-gon prism (section rotation 0)
# into a 12-gon hole whose section is rotated by 0.1745 rad (10 degrees, a third of the 30-degree symmetry
# period), so the goal orientation must turn the peg by 10 degrees (mod 30) about the hole's axis.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fit: peg = regular 12-gon, circumradius 12.0 mm (width 2 * 12.0 * cos(15 deg) = 23.18 mm), 40 mm
# long; hole = regular 12-gon, circumradius 12.288 mm, rotation 0.1745, 40 mm deep. Aligned (roll 10 deg),
# radial clearance = (12.288 - 12.0) cos(15 deg) = 0.278 mm = 1.2 % of the width. The fit is tight enough
# that the roll matters: the peg's circumradius (12.0 mm) exceeds the hole's apothem (11.869 mm), so with
# the roll 10 degrees off (e.g. left at 0) the peg's vertices cut the hole's edges. (Above 1.76 % a 12-gon
# fits at every roll and a wrong roll would go unnoticed.)
name: rotated_12gon
units: metres
workspace: {min: [-0.15, -0.15, 0.0], max: [0.15, 0.15, 0.25]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: block
    class: HoleBlock
    mobility: fixed
    geometry:
      type: block
      size: [0.1, 0.1, 0.05]
      holes: [{name: h12, section: {shape: regular, sides: 12, circumradius: 0.012288, rotation: 0.1745}, at: [0.0, 0.0], depth: 0.04}]
    pose: {position: [0.0, 0.0, 0.025]}
  - name: p12
    class: Peg
    mobility: movable
    geometry: {type: prism, sides: 12, circumradius: 0.012, length: 0.04}
    pose: {position: [0.08, -0.07, 0.16], orientation: [0.8660254038, 0.09805806757, 0.4902903378, 0.0]}
    semantics: {colour: green}

places:
  - {name: P2, hole: {body: block, hole: h12}}
