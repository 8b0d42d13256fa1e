#!/usr/bin/env python3
"""Writes a smooth height-field terrain mesh of a chosen triangle count and a HyQ problem over it.

The surface is the same function at every resolution (bumps of a few centimetres over a
6 m x 2 m area, x in [-1, 5], y in [-1, 1]); only its meshing changes, so the planner's cost can
be compared across triangle counts (issue 16, docs/performance.md). The grid has nx x ny cells
of two triangles each, nx / ny close to the area's 3 : 1, nx * ny * 2 close to --triangles.

    scripts/make-terrain.py --triangles 100000 -o build/terrain/t1e5 [--format stl|obj|ply]

writes build/terrain/t1e5.stl (binary STL; or an ASCII OBJ / binary PLY), t1e5.scene.yaml (one
mesh obstacle) and t1e5.problem.yaml (the shipped HyQ, data/robots/hyq, walking 5 m from
x = -0.5 to x = 4.5 with the settings of data/problems/hyq_rubble.yaml). Paths inside the
YAML files are relative, as the scene and problem formats want (docs/scene-format.md).
Python 3 standard library only.
"""
import argparse
import math
import os
import struct

X0, X1, Y0, Y1 = -1.0, 5.0, -1.0, 1.0
STANDING_HEIGHT = 0.59257  # HyQ's root height above a flat floor (data/problems/hyq_rubble.yaml)


def window(x):
    """0 on the start and goal areas (x < 0, x > 4), 1 on x in [0.5, 3.5], smooth in between."""
    def step(u):
        u = min(1.0, max(0.0, u))
        return u * u * u * (u * (6 * u - 15) + 10)  # C2 smootherstep
    return step(x / 0.5) * step((4.0 - x) / 0.5)


def height(x, y):
    """Bumps of about +-3 cm: a few incommensurate waves, flat (z = 0) where HyQ starts and stops."""
    return window(x) * (0.015 * math.sin(2 * math.pi * x / 1.3) * math.cos(2 * math.pi * y / 0.9)
            + 0.010 * math.sin(2 * math.pi * (x + 0.7 * y) / 2.1)
            + 0.006 * math.cos(2 * math.pi * (0.4 * x - y) / 0.7))


def grid(triangles):
    cells = max(1, triangles // 2)
    ny = max(1, round(math.sqrt(cells / 3.0)))
    nx = max(1, round(cells / ny))
    return nx, ny


def mesh(nx, ny):
    verts = []
    for j in range(ny + 1):
        y = Y0 + (Y1 - Y0) * j / ny
        for i in range(nx + 1):
            x = X0 + (X1 - X0) * i / nx
            verts.append((x, y, height(x, y)))
    tris = []
    w = nx + 1
    for j in range(ny):
        for i in range(nx):
            a, b, c, d = j * w + i, j * w + i + 1, (j + 1) * w + i + 1, (j + 1) * w + i
            tris.append((a, b, c))  # counter-clockwise seen from above: normals up
            tris.append((a, c, d))
    return verts, tris


def write_stl(path, verts, tris):
    with open(path, "wb") as f:
        f.write(b"acyclic make-terrain.py".ljust(80, b"\0"))
        f.write(struct.pack("<I", len(tris)))
        rec = struct.Struct("<12fH")
        for a, b, c in tris:
            pa, pb, pc = verts[a], verts[b], verts[c]
            u = [pb[k] - pa[k] for k in range(3)]
            v = [pc[k] - pa[k] for k in range(3)]
            n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            ln = math.sqrt(sum(t * t for t in n)) or 1.0
            f.write(rec.pack(n[0] / ln, n[1] / ln, n[2] / ln, *pa, *pb, *pc, 0))


def write_obj(path, verts, tris):
    with open(path, "w") as f:
        f.write("# acyclic make-terrain.py\n")
        f.writelines("v %.6f %.6f %.6f\n" % v for v in verts)
        f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris)


def write_ply(path, verts, tris):
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\ncomment acyclic make-terrain.py\n"
                 "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (len(verts), len(tris))).encode())
        vs = struct.Struct("<3f")
        for v in verts:
            f.write(vs.pack(*v))
        fs = struct.Struct("<B3i")
        for t in tris:
            f.write(fs.pack(3, *t))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--triangles", type=int, default=1000, help="wanted triangle count (about)")
    ap.add_argument("-o", "--output", required=True, help="output prefix: PREFIX.stl, PREFIX.scene.yaml, ...")
    ap.add_argument("--format", choices=["stl", "obj", "ply"], default="stl")
    ap.add_argument("--runs-seed", type=int, default=0, help="the problem's seed")
    a = ap.parse_args()
    nx, ny = grid(a.triangles)
    verts, tris = mesh(nx, ny)
    out_dir = os.path.dirname(os.path.abspath(a.output))
    os.makedirs(out_dir, exist_ok=True)
    base = os.path.basename(a.output)
    mesh_name = base + "." + a.format
    {"stl": write_stl, "obj": write_obj, "ply": write_ply}[a.format](
        os.path.join(out_dir, mesh_name), verts, tris)
    with open(os.path.join(out_dir, base + ".scene.yaml"), "w") as f:
        f.write("# Smooth height field, %d x %d cells, %d triangles, over x in [%g, %g], y in [%g, %g].\n"
                "# Generated by scripts/make-terrain.py --triangles %d (do not edit by hand).\n"
                "obstacles:\n  - name: terrain\n    mesh: %s\n"
                % (nx, ny, len(tris), X0, X1, Y0, Y1, a.triangles, mesh_name))
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    robot = os.path.relpath(os.path.join(repo, "data", "robots", "hyq", "hyq.yaml"), out_dir)
    sx, gx = -0.5, 4.5
    with open(os.path.join(out_dir, base + ".problem.yaml"), "w") as f:
        f.write(
            "# The shipped HyQ walking 5 m over a smooth terrain of %d triangles (issue 16 scaling\n"
            "# benchmark; flat at the start and the goal), settings of data/problems/hyq_rubble.yaml. Generated by\n"
            "# scripts/make-terrain.py --triangles %d (do not edit by hand).\n"
            "name: terrain_%d\n"
            "robot: %s\n"
            "scene: %s\n"
            "limbs: [lf, rf, lh, rh]\n"
            "heuristics: {lf: manipulability, rf: manipulability, lh: manipulability, rh: manipulability}\n"
            "surface_filters:\n"
            "  lf: {max_angle_deg: 45}\n  rf: {max_angle_deg: 45}\n"
            "  lh: {max_angle_deg: 45}\n  rh: {max_angle_deg: 45}\n"
            "start:\n  root: {xyz: [%.1f, 0.0, %.5f]}\n"
            "goal:\n  root: {xyz: [%.1f, 0.0, %.5f]}\n"
            "bounds:\n  position: {min: [-0.9, -0.6, 0.45], max: [4.9, 0.6, 0.9]}\n"
            "  rpy: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
            "parameters:\n  scale: 1.0\n  step: 0.15\n  friction: 0.5\n  robustness: 20\n"
            "  samples: 10000\n  seed: %d\n"
            % (len(tris), a.triangles, a.triangles, robot, base + ".scene.yaml",
               sx, STANDING_HEIGHT + height(sx, 0.0), gx, STANDING_HEIGHT + height(gx, 0.0), a.runs_seed))
    print("%s: %d x %d cells, %d triangles, %d vertices" % (os.path.join(out_dir, mesh_name), nx, ny, len(tris),
                                                            len(verts)))


if __name__ == "__main__":
    main()
