#!/usr/bin/env python3
"""ASCII STL of a closed drum, for LIGGGHTS's fix mesh/surface (bench/liggghts_compare.py
--case drum, issue 14).

The drum of bench/decks/in.drum: LAMMPS's `region cylinder y 0 0 R -L/2 L/2 side in`, a
cylinder about the y axis through the origin, radius R = 20 mm, length L = 20 mm, with both
end caps (a finite LAMMPS cylinder region has flat ends, and fix wall/gran/region touches
them). The mantle is a polygon of `segments` sides cut into `rings` axial bands, each
rectangle split into two triangles; each cap is a fan of `segments` triangles about the axis,
sharing the mantle's end vertices (closed, watertight surface). The bands do not change the
geometry (the same flat rectangles, cut into more triangles); LIGGGHTS's mesh wall costs
more the more triangles it has (bench/results/liggghts_drum_rings20.md: 20 bands, 7560
triangles, make its dry drum step 3 x dearer than 1 band, 720 triangles, the default).

A polygon lies inside the circle between its vertices: the vertices sit at R_v = h / cos(a),
a = pi / segments, with the apothem h = R / (1 + a^2 / 6), so that the mean distance of the
flat facets from the axis (averaged along a facet) is R; with 180 segments the facets lie
between R - 1.0 um and R + 2.0 um of the cylinder (0.01 % of R; bead radii 460-920 um).

    python3 bench/drum_stl.py OUT.stl [--radius 0.020] [--length 0.020] [--segments 180]
        [--rings 1]

No third-party code; units are those of the numbers (SI here).
"""
import argparse
import math
import sys


def drum_triangles(radius, length, segments, rings):
    """Triangles (three (x, y, z) vertices each) of the closed drum, oriented by the STL
    convention: counter-clockwise seen from outside, normals pointing out of the enclosed
    volume (LIGGGHTS's mesh walls act on both sides; the orientation does not matter)."""
    a = math.pi / segments
    apothem = radius / (1.0 + a * a / 6.0)
    rv = apothem / math.cos(a)
    ring = [(rv * math.cos(2 * a * i), rv * math.sin(2 * a * i)) for i in range(segments)]
    ys = [-0.5 * length + length * j / rings for j in range(rings + 1)]

    def v(i, j):
        x, z = ring[i % segments]
        return (x, ys[j], z)

    tris = []
    for j in range(rings):
        for i in range(segments):
            # quad v(i,j), v(i+1,j), v(i+1,j+1), v(i,j+1)
            tris.append((v(i, j), v(i, j + 1), v(i + 1, j + 1)))
            tris.append((v(i, j), v(i + 1, j + 1), v(i + 1, j)))
    for j, sign in ((0, 1.0), (rings, -1.0)):
        centre = (0.0, ys[j], 0.0)
        for i in range(segments):
            if sign > 0:
                tris.append((centre, v(i, j), v(i + 1, j)))
            else:
                tris.append((centre, v(i + 1, j), v(i, j)))
    return tris, rv, apothem


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    ux, uy, uz = bx - ax, by - ay, bz - az
    wx, wy, wz = cx - ax, cy - ay, cz - az
    n = (uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx)
    s = math.sqrt(sum(c * c for c in n)) or 1.0
    return tuple(c / s for c in n)


def write_stl(path, radius=0.020, length=0.020, segments=180, rings=1, name="drum"):
    tris, rv, apothem = drum_triangles(radius, length, segments, rings)
    out = ["solid %s" % name]
    for t in tris:
        out.append("  facet normal %.9e %.9e %.9e" % normal(t))
        out.append("    outer loop")
        for p in t:
            out.append("      vertex %.12e %.12e %.12e" % p)
        out.append("    endloop")
        out.append("  endfacet")
    out.append("endsolid %s" % name)
    with open(path, "w") as handle:
        handle.write("\n".join(out) + "\n")
    return {"triangles": len(tris), "vertex_radius": rv, "apothem": apothem,
            "radius": radius, "length": length, "segments": segments, "rings": rings}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out")
    parser.add_argument("--radius", type=float, default=0.020)
    parser.add_argument("--length", type=float, default=0.020)
    parser.add_argument("--segments", type=int, default=180)
    parser.add_argument("--rings", type=int, default=1)
    args = parser.parse_args(argv)
    info = write_stl(args.out, args.radius, args.length, args.segments, args.rings)
    print("wrote %s: %d triangles, vertices at r = %.9g, apothem %.9g" % (
        args.out, info["triangles"], info["vertex_radius"], info["apothem"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
