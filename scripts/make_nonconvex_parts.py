#!/usr/bin/env python3
"""Generates the meshes of scenes/generality/nonconvex_sections (issue 11): a socket block with three
non-convex blind holes (a plus-shaped cross and a key hole on its top face, a U on its +x side face) and the
three pegs that fit them, as Wavefront OBJ in metres. Standard library only. Run from anywhere:

    python3 scripts/make_nonconvex_parts.py [out_dir]

Every peg is 0.2 mm smaller than its hole on each side (the cross: arms 6.0 mm in a 6.4 mm hole, span 18.0 mm
in 18.4 mm; the key: a 4.8 mm circle with a 3.6 mm tab in a 5.0 mm circle with a 4.0 mm tab; the U: 13.6 mm
with a 4.4 mm slot around a hole of 14.0 mm with a 4.0 mm tongue). Sections are written centred on their area
centroid, as the scene loader centres them. The meshes are closed and consistently oriented (outward normals).
"""
import math
import os
import sys

MM = 1e-3


def area(poly):
    return 0.5 * sum(poly[i][0] * poly[(i + 1) % len(poly)][1] - poly[(i + 1) % len(poly)][0] * poly[i][1]
                     for i in range(len(poly)))


def centroid(poly):
    a = area(poly)
    cx = cy = 0.0
    for i in range(len(poly)):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % len(poly)]
        w = x0 * y1 - x1 * y0
        cx += (x0 + x1) * w
        cy += (y0 + y1) * w
    return cx / (6 * a), cy / (6 * a)


def centred(poly):
    cx, cy = centroid(poly)
    return [(x - cx, y - cy) for x, y in poly]


def cross(poly_half_width, half_span):
    w, s = poly_half_width, half_span
    return [(w, -w), (s, -w), (s, w), (w, w), (w, s), (-w, s), (-w, w), (-s, w), (-s, -w), (-w, -w), (-w, -s),
            (w, -s)]


def key(radius, tab_half_width, tab_end, segments=31):
    """A circle of radius about the origin with a rectangular tab down to y = -tab_end; an odd number of arc
    segments keeps a vertex off the top of the circle (the tile's cut line)."""
    y = -math.sqrt(radius * radius - tab_half_width * tab_half_width)
    a0 = math.atan2(y, tab_half_width)
    a1 = math.atan2(y, -tab_half_width) + 2 * math.pi
    pts = [(tab_half_width, -tab_end), (tab_half_width, y)]
    n = segments
    for i in range(1, n):
        a = a0 + (a1 - a0) * i / n
        pts.append((radius * math.cos(a), radius * math.sin(a)))
    pts += [(-tab_half_width, y), (-tab_half_width, -tab_end)]
    return pts


def u_shape(half, slot_half_width, slot_bottom):
    """A square of side 2 half with a slot open at +y, of half-width slot_half_width, down to y = slot_bottom."""
    h, g, b = half, slot_half_width, slot_bottom
    return [(-h, -h), (h, -h), (h, h), (g, h), (g, b), (-g, b), (-g, h), (-h, h)]


def turn(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def ear_clip(poly):
    """Triangles (index triples, counter-clockwise) of a simple counter-clockwise polygon."""
    idx = list(range(len(poly)))
    out = []
    while len(idx) > 3:
        m = len(idx)
        for k in range(m):
            a, b, c = idx[k - 1], idx[k], idx[(k + 1) % m]
            if turn(poly[a], poly[b], poly[c]) <= 1e-18:
                continue
            if any(q not in (a, b, c) and poly[q] not in (poly[a], poly[b], poly[c]) and
                   turn(poly[a], poly[b], poly[q]) >= 0 and turn(poly[b], poly[c], poly[q]) >= 0 and
                   turn(poly[c], poly[a], poly[q]) >= 0 for q in idx):
                continue
            out.append((a, b, c))
            del idx[k]
            break
        else:
            raise ValueError("no ear: the polygon is not simple")
    out.append(tuple(idx))
    return out


class Mesh:
    def __init__(self):
        self.v = []
        self.index = {}
        self.f = []

    def vid(self, p):
        key = tuple(round(c, 12) for c in p)
        if key not in self.index:
            self.index[key] = len(self.v)
            self.v.append(p)
        return self.index[key]

    def tri(self, a, b, c):
        self.f.append((self.vid(a), self.vid(b), self.vid(c)))

    def polygon(self, poly, z, up, frame=None):
        """The counter-clockwise polygon at height z of the local frame (u, v, w) -> frame(u, v, w) (identity when
        None; a right-handed frame, so that up means +w)."""
        f = frame or (lambda u, v, w: (u, v, w))
        for a, b, c in ear_clip(poly):
            pa, pb, pc = [f(poly[i][0], poly[i][1], z) for i in (a, b, c)]
            if up:
                self.tri(pa, pb, pc)
            else:
                self.tri(pa, pc, pb)

    def walls(self, ring, z0, z1, outward, frame=None):
        f = frame or (lambda u, v, w: (u, v, w))
        for i in range(len(ring)):
            a, b = ring[i], ring[(i + 1) % len(ring)]
            a0, b0, a1, b1 = f(a[0], a[1], z0), f(b[0], b[1], z0), f(a[0], a[1], z1), f(b[0], b[1], z1)
            if outward:
                self.tri(a0, b0, b1)
                self.tri(a0, b1, a1)
            else:
                self.tri(a0, b1, b0)
                self.tri(a0, a1, b1)

    def write_obj(self, path, comment):
        with open(path, "w") as f:
            f.write("# " + comment + "\n# generated by scripts/make_nonconvex_parts.py; units: metres\n")
            for p in self.v:
                f.write("v %.9f %.9f %.9f\n" % p)
            for t in self.f:
                f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


def prism(section, length):
    m = Mesh()
    s = [(x * MM, y * MM) for x, y in section]
    m.walls(s, -length / 2, length / 2, True)
    m.polygon(s, length / 2, True)
    m.polygon(s, -length / 2, False)
    return m


def with_cut_points(hole, cx):
    """The counter-clockwise hole with the two points where the line x = cx crosses it inserted as vertices (the
    top face is split along that line, and the hole's walls must share its edges)."""
    out = []
    hits = 0
    for i in range(len(hole)):
        a, b = hole[i], hole[(i + 1) % len(hole)]
        if a[0] == cx:
            raise ValueError("a hole vertex lies on the cut line")
        out.append(a)
        if (a[0] - cx) * (b[0] - cx) < 0:
            t = (cx - a[0]) / (b[0] - a[0])
            out.append((cx, a[1] + t * (b[1] - a[1])))
            hits += 1
    if hits != 2:
        raise ValueError("the cut line must cross the hole twice")
    return out


def tile_faces(m, x0, x1, y0, y1, hole, z, frame=None):
    """Top face of the tile [x0, x1] x [y0, y1] around the counter-clockwise hole (from with_cut_points), as two
    simple polygons split by the vertical line x = cx through the tile's centre."""
    cx = 0.5 * (x0 + x1)
    n = len(hole)
    on = sorted((hole[i][1], i) for i in range(n) if hole[i][0] == cx)
    (_, ib), (_, it) = on

    def walk(i, j):
        """Vertices from index i to index j, counter-clockwise, both included."""
        out = [hole[i]]
        while i != j:
            i = (i + 1) % n
            out.append(hole[i])
        return out

    # The right side of a counter-clockwise hole runs upwards: from the bottom cut point to the top one.
    b_to_t, t_to_b = walk(ib, it), walk(it, ib)
    if not b_to_t[1][0] > cx:
        raise ValueError("the hole is not counter-clockwise")
    # Each half runs round the tile's half counter-clockwise, then along the hole clockwise.
    right = [(cx, y0), (x1, y0), (x1, y1), (cx, y1)] + list(reversed(b_to_t))
    left = [(cx, y1), (x0, y1), (x0, y0), (cx, y0)] + list(reversed(t_to_b))
    for poly in (right, left):
        if area(poly) <= 0:
            raise ValueError("tile polygon is clockwise")
        m.polygon(poly, z, True, frame)
    return [(x0, y0), (cx, y0), (x1, y0)], [(x1, y1), (cx, y1), (x0, y1)]


def socket(top_holes, side_hole, size, depth):
    """A box of size (mm) on z in [0, size z] with blind holes of the given depth (mm): top_holes (counter-clockwise,
    mm, already placed; None for a tile without a hole) open on +z, each in its own tile of equal width along x;
    side_hole (counter-clockwise in the (y, z) coordinates of the +x face, mm, placed) opens on +x."""
    sx, sy, sz = size
    m = Mesh()
    top, bottom = sz * MM, 0.0
    X0, X1, Y0, Y1 = -sx / 2 * MM, sx / 2 * MM, -sy / 2 * MM, sy / 2 * MM
    tile = sx / len(top_holes)
    south, north = [], []
    for k, hole in enumerate(top_holes):
        x0, x1 = (-sx / 2 + k * tile) * MM, (-sx / 2 + (k + 1) * tile) * MM
        cx = 0.5 * (x0 + x1)
        last = k == len(top_holes) - 1
        if hole is None:
            # A plain tile; the last one also carries the +x face's cut point (X1, 0) on its right edge.
            poly = [(x0, Y0), (cx, Y0), (x1, Y0)] + ([(x1, 0.0)] if last and side_hole else []) + [(x1, Y1), (cx, Y1), (x0, Y1)]
            m.polygon(poly, top, True)
            s, n = [(x0, Y0), (cx, Y0), (x1, Y0)], [(x1, Y1), (cx, Y1), (x0, Y1)]
        else:
            if last and side_hole:
                raise ValueError("the last top tile must be plain when the +x face has a hole")
            h = with_cut_points([(x * MM, y * MM) for x, y in hole], cx)
            s, n = tile_faces(m, x0, x1, Y0, Y1, h, top)
            floor = top - depth * MM
            m.walls(h, floor, top, False)
            m.polygon(h, floor, True)
        south += s if not south else s[1:]
        north = n + north[1:] if north else n
    # Bottom and sides: each side wall fans from a bottom corner to the top edge's points (the cut and tile
    # points), so that it shares every top-face edge.
    bottom_ring = [(X0, Y0), (X1, Y0)] + ([(X1, 0.0)] if side_hole else []) + [(X1, Y1), (X0, Y1)]
    m.polygon(bottom_ring, bottom, False)  # faces -z

    def wall(points, b0, b1, outward_normal):
        p = [(x, y, top) for x, y in points]
        tris = [(b0, p[i], p[i + 1]) for i in range(len(p) - 1)] + [(b0, p[-1], b1)]
        for a, b, c in tris:
            n = [(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                 (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                 (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])]
            if sum(n[i] * outward_normal[i] for i in range(3)) > 0:
                m.tri(a, b, c)
            else:
                m.tri(a, c, b)

    wall(south, (X0, Y0, bottom), (X1, Y0, bottom), (0, -1, 0))
    wall(north, (X1, Y1, bottom), (X0, Y1, bottom), (0, 1, 0))
    wall([(X0, Y1), (X0, Y0)], (X0, Y1, bottom), (X0, Y0, bottom), (-1, 0, 0))
    if side_hole:
        # The +x face in its own frame (u, v, w) = (y, z, x - X1): right-handed, w out of the part.
        frame = lambda u, v, w: (X1 + w, u, v)
        h = with_cut_points([(u * MM, v * MM) for u, v in side_hole], 0.0)
        tile_faces(m, Y0, Y1, bottom, top, h, 0.0, frame)
        m.walls(h, -depth * MM, 0.0, False, frame)
        m.polygon(h, -depth * MM, True, frame)
    else:
        wall([(X1, Y0), (X1, Y1)], (X1, Y0, bottom), (X1, Y1, bottom), (1, 0, 0))
    return m


def check_closed(m, name):
    edges = {}
    for t in m.f:
        for k in range(3):
            e = (t[k], t[(k + 1) % 3])
            edges[e] = edges.get(e, 0) + 1
    bad = [e for e, c in edges.items() if c != 1 or edges.get((e[1], e[0]), 0) != 1]
    if bad:
        raise SystemExit("%s: %d edges are not shared by exactly two opposite triangles" % (name, len(bad)))
    vol = 0.0
    for a, b, c in m.f:
        pa, pb, pc = m.v[a], m.v[b], m.v[c]
        vol += (pa[0] * (pb[1] * pc[2] - pb[2] * pc[1]) - pa[1] * (pb[0] * pc[2] - pb[2] * pc[0]) +
                pa[2] * (pb[0] * pc[1] - pb[1] * pc[0])) / 6
    if vol <= 0:
        raise SystemExit("%s: the mesh is inside out" % name)
    return vol


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes",
                                                              "generality", "nonconvex_sections")
    os.makedirs(out, exist_ok=True)
    gap = 0.2
    peg_sections = {
        "cross_peg": cross(3.0, 9.0),
        "key_peg": key(4.8, 1.8, 10.8),
        "u_peg": u_shape(6.8, 2.2, 0.8),
    }
    hole_sections = [
        cross(3.0 + gap, 9.0 + gap),
        key(4.8 + gap, 1.8 + gap, 10.8 + gap),
        u_shape(6.8 + gap, 2.2 - gap, 0.8 + gap),
    ]
    tile = 40.0
    # The cross and the key open on the top face (tiles centred at x = -40 and 0 mm); the U on the +x face,
    # centred 15 mm up its 30 mm height, its slot towards +z.
    placed = []
    for k, h in enumerate(hole_sections[:2]):
        cx = -tile + k * tile
        placed.append([(x + cx, y) for x, y in centred(h)])
    for h, cx in zip(placed, (-tile, 0.0)):
        for x, _ in h:
            if abs(x - cx) < 1e-9:
                raise SystemExit("a hole vertex lies on its tile's cut line")
    side = [(u, v + 15.0) for u, v in centred(hole_sections[2])]
    block = socket(placed + [None], side, (3 * tile, 50.0, 30.0), 20.0)
    check_closed(block, "socket")
    block.write_obj(os.path.join(out, "socket.obj"),
                    "socket 120 x 50 x 30 mm with blind holes 20 mm deep: cross and key on the top face, U on the +x "
                    "face (bottom face at z = 0)")
    for name, sec in peg_sections.items():
        m = prism(centred(sec), 0.04)
        check_closed(m, name)
        m.write_obj(os.path.join(out, name + ".obj"), name + ": 40 mm prism, section centred on its centroid")
    print("wrote", out)


if __name__ == "__main__":
    main()
