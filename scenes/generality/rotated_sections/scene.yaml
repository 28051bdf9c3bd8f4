# Generality suite (issue 12): rotated sections of every other kind. One fixed block with four blind holes
# (35 mm deep) whose sections are rotated about the hole axis, and four movable prisms of matching shapes.
# The hexagonal peg's own section is rotated too, so its symmetric vector is not its body +x.
# Units: metres and radians; quaternions are [w, x, y, z].
#
# Designed fits (radial clearance = smallest gap between the outlines when aligned; width = the peg's
# smallest caliper width):
#   tri  (triangle, circumradius 16.0 mm, width 24.0 mm) in h_tri (triangle, circumradius 18.88 mm,
#        rotation 0.5): (18.88 - 16.0) cos(60 deg) = 1.44 mm = 6 %
#   rect (box 24 x 16 mm, width 16 mm) in h_rect (rectangle 24.48 x 16.48 mm, rotation 0.3): 0.24 mm = 1.5 %
#   hex  (hexagon, circumradius 12.0 mm, rotation 0.3, width 20.78 mm) in h_hex (hexagon, circumradius
#        12.96 mm, rotation 0.2): (12.96 - 12.0) cos(30 deg) = 0.831 mm = 4 %
#   poly (given convex pentagon, width 24.03 mm) in h_poly (the pentagon offset outwards by 0.721 mm,
#        vertices in the same order, rotation 0.4): 0.721 mm = 3 % about a common origin; the loader centres
#        each polygon on its own area centroid, 16.4 um apart for these two, which leaves 0.708 mm = 2.95 %.
#        The pentagon has no symmetry, so only one roll fits.
# Goal rolls about the hole axis: tri 0.5 (mod 120 deg), rect 0.3 (mod 180 deg), hex -0.1 (mod 60 deg),
# poly 0.4.
name: rotated_sections
units: metres
workspace: {min: [-0.2, -0.15, 0.0], max: [0.2, 0.15, 0.25]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 7}

bodies:
  - name: block
    class: ShapeSorter
    mobility: fixed
    geometry:
      type: block
      size: [0.28, 0.1, 0.05]
      holes:
        - {name: h_tri,  section: {shape: regular, sides: 3, circumradius: 0.01888, rotation: 0.5}, at: [-0.1, 0.0], depth: 0.035}
        - {name: h_rect, section: {shape: rectangle, size: [0.02448, 0.01648], rotation: 0.3}, at: [-0.035, 0.0], depth: 0.035}
        - {name: h_hex,  section: {shape: regular, sides: 6, circumradius: 0.01296, rotation: 0.2}, at: [0.03, 0.0], depth: 0.035}
        - name: h_poly
          section:
            shape: polygon
            vertices: [[0.015979, -0.000041], [0.004235, 0.013838], [-0.011687, 0.008531], [-0.012753, -0.007462], [0.002165, -0.013855]]
            rotation: 0.4
          at: [0.095, 0.0]
          depth: 0.035
    pose: {position: [0.0, 0.0, 0.025]}

  - name: tri
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 3, circumradius: 0.016, length: 0.04}
    pose: {position: [-0.15, 0.09, 0.15], orientation: [0.7660444431, -0.3639068241, 0.5094695538, 0.1455627297]}
  - name: rect
    class: ShapedObject
    mobility: movable
    geometry: {type: box, size: [0.024, 0.016, 0.04]}
    pose: {position: [-0.05, -0.1, 0.17], orientation: [0.9238795325, 0.3610451155, 0.04011612394, -0.1203483718]}
  - name: hex
    class: ShapedObject
    mobility: movable
    geometry: {type: prism, sides: 6, circumradius: 0.012, length: 0.04, rotation: 0.3}
    pose: {position: [0.06, 0.1, 0.16], orientation: [0.5735764364, 0.1040324137, -0.6241944819, 0.5201620683]}
  - name: poly
    class: ShapedObject
    mobility: movable
    geometry:
      type: polygon_prism
      shape: polygon
      vertices: [[0.015, 0.0], [0.004, 0.013], [-0.011, 0.008], [-0.012, -0.007], [0.002, -0.013]]
      length: 0.04
    pose: {position: [0.15, -0.08, 0.14], orientation: [0.8433914458, 0.3780044972, 0.3780044972, 0.05400064245]}

places:
  - {name: P_TRI, hole: {body: block, hole: h_tri}}
  - {name: P_RECT, hole: {body: block, hole: h_rect}}
  - {name: P_HEX, hole: {body: block, hole: h_hex}}
  - {name: P_POLY, hole: {body: block, hole: h_poly}}
