#!/usr/bin/env python3
"""Generates the bundled data sets of the main job (data/) and the ddt CLI tests (test/data/).

Run once from anywhere: python3 data/make_data.py [--shared DIR]
(DIR defaults to shared/data beside the repository's folder.)
The outputs are committed; re-running reproduces them byte for byte.

Sources (see the README.md of that folder):
  sharma_sha_plate.xyz     Problem 1 of Sharma & Sha (2006): 4 points, triangulation in the header
  sharma_sha_ship.xyz      Problem 2: 9 points of a hard-chine fishing vessel, triangulation strip
  renka_brown_nodes.csv    node sets of ACM TOMS Algorithm 792; set 1 = Franke's 100 nodes
"""
import argparse
import math
import os
import random
import re
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
TEST_DATA = os.path.join(ROOT, "test", "data")


def read_xyz(path):
    """Points and the 1-based triangles listed in the header comment."""
    points, triangles = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                triangles += [tuple(int(i) for i in t)
                              for t in re.findall(r"\((\d+),\s*(\d+),\s*(\d+)\)", line)]
            elif line.strip():
                points.append(tuple(float(v) for v in line.split()))
    return points, triangles


def write_csv(path, header, rows):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(repr(float(v)) for v in row) + "\n")


def write_triangles(path, comment, triangles):
    with open(path, "w") as f:
        for line in comment:
            f.write("# " + line + "\n")
        for t in triangles:
            f.write(" ".join(str(i) for i in t) + "\n")


def consistently_oriented_strip(triangles):
    """The seeds list strips as (1,2,3), (2,3,4), ...: consecutive triangles traverse their
    shared edge in the same direction. Reverse every second one so that all have the same
    rotational sense (ddt rejects inconsistent orientation instead of guessing)."""
    out = []
    for k, (a, b, c) in enumerate(triangles):
        out.append((a, b, c) if k % 2 == 0 else (c, b, a))
    return out


# --- Franke's F1 and its exact gradient -------------------------------------------------------

def franke(x, y):
    e1 = math.exp(-((9 * x - 2) ** 2 + (9 * y - 2) ** 2) / 4)
    e2 = math.exp(-(9 * x + 1) ** 2 / 49 - (9 * y + 1) / 10)
    e3 = math.exp(-((9 * x - 7) ** 2 + (9 * y - 3) ** 2) / 4)
    e4 = math.exp(-(9 * x - 4) ** 2 - (9 * y - 7) ** 2)
    f = 0.75 * e1 + 0.75 * e2 + 0.5 * e3 - 0.2 * e4
    fx = (0.75 * e1 * (-4.5 * (9 * x - 2)) + 0.75 * e2 * (-18 * (9 * x + 1) / 49)
          + 0.5 * e3 * (-4.5 * (9 * x - 7)) - 0.2 * e4 * (-18 * (9 * x - 4)))
    fy = (0.75 * e1 * (-4.5 * (9 * y - 2)) + 0.75 * e2 * (-0.9)
          + 0.5 * e3 * (-4.5 * (9 * y - 3)) - 0.2 * e4 * (-18 * (9 * y - 7)))
    return f, fx, fy


def check_gradient(function, points, tolerance=1e-7):
    """Central differences against the analytic gradient (relative to the gradient's size)."""
    h = 1e-5
    for x, y in points:
        _, fx, fy = function(x, y)
        dx = (function(x + h, y)[0] - function(x - h, y)[0]) / (2 * h)
        dy = (function(x, y + h)[0] - function(x, y - h)[0]) / (2 * h)
        scale = max(1.0, math.hypot(fx, fy))
        assert abs(dx - fx) < tolerance * scale and abs(dy - fy) < tolerance * scale, \
            f"gradient mismatch at ({x}, {y}): ({fx}, {fy}) vs ({dx}, {dy})"


# --- a quadratic with exact gradients, on a diamond (its hull is known in closed form) -------

QUADRATIC = (0.3, 1.1, -0.7, 0.9, -1.3, 0.6)  # c0 + c1 x + c2 y + c3 x^2 + c4 x y + c5 y^2


def quadratic(x, y):
    c0, c1, c2, c3, c4, c5 = QUADRATIC
    return (c0 + c1 * x + c2 * y + c3 * x * x + c4 * x * y + c5 * y * y,
            c1 + 2 * c3 * x + c4 * y, c2 + c4 * x + 2 * c5 * y)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default_shared = os.path.join(os.path.dirname(os.path.dirname(HERE)), "shared", "data")
    parser.add_argument("--shared", default=default_shared, help="folder of the sources")
    args = parser.parse_args()
    os.makedirs(TEST_DATA, exist_ok=True)

    # (1) the plate as planar data f = z, with the gradient of the bilinear interpolant of the
    # corners, f = 1 - x - y + 2xy; and the same points as a parametric surface (x,y,z)
    points, triangles = read_xyz(os.path.join(args.shared, "sharma_sha_plate.xyz"))
    write_csv(os.path.join(HERE, "sharma_sha_plate.csv"), ["x", "y", "f", "fx", "fy"],
              [(x, y, z, -1 + 2 * y, -1 + 2 * x) for x, y, z in points])
    for x, y, z in points:
        assert z == 1 - x - y + 2 * x * y
    write_csv(os.path.join(HERE, "sharma_sha_plate_xyz.csv"), ["x", "y", "z"], points)
    write_triangles(os.path.join(HERE, "sharma_sha_plate_triangles.txt"),
                    ["Sharma & Sha (2006), Problem 1: the initial triangulation (1,2,3) (3,2,4),",
                     "as 0-based rows of sharma_sha_plate.csv. In the plane it folds over: both",
                     "triangles lie on the same side of their shared edge (0,1)-(1,1)."],
                    [tuple(i - 1 for i in t) for t in triangles])

    # (2) the ship patch, parametric surface mode
    points, triangles = read_xyz(os.path.join(args.shared, "sharma_sha_ship.xyz"))
    write_csv(os.path.join(HERE, "sharma_sha_ship.csv"), ["x", "y", "z"], points)
    write_triangles(os.path.join(HERE, "sharma_sha_ship_triangles.txt"),
                    ["Sharma & Sha (2006), Problem 2: the initial triangulation (1,2,3) (2,3,4)",
                     "... (7,8,9) as 0-based rows of sharma_sha_ship.csv, every second triangle",
                     "reversed so that all have the same orientation."],
                    [tuple(i - 1 for i in t) for t in consistently_oriented_strip(triangles)])

    # (3) Franke's 100 nodes (Renka-Brown set 1) with F1 and its exact gradient
    nodes = []
    with open(os.path.join(args.shared, "renka_brown_nodes.csv")) as f:
        next(f)
        for line in f:
            s, _, x, y = line.strip().split(",")
            if s == "1":
                nodes.append((float(x), float(y)))
    assert len(nodes) == 100
    check_gradient(franke, nodes + [(i / 7, j / 7) for i in range(8) for j in range(8)])
    write_csv(os.path.join(HERE, "franke_100.csv"), ["x", "y", "f", "fx", "fy"],
              [(x, y) + franke(x, y) for x, y in nodes])

    for name in ["sharma_sha_plate.csv", "sharma_sha_plate_xyz.csv",
                 "sharma_sha_plate_triangles.txt", "sharma_sha_ship.csv",
                 "sharma_sha_ship_triangles.txt", "franke_100.csv"]:
        shutil.copyfile(os.path.join(HERE, name), os.path.join(TEST_DATA, name))

    # test only: a quadratic on the diamond |x - 1/2| + |y - 1/2| <= 1/2 (bounding box [0,1]^2)
    rng = random.Random(20260101)
    sites = [(0.5, 0.0), (1.0, 0.5), (0.5, 1.0), (0.0, 0.5)]
    while len(sites) < 40:
        x, y = rng.random(), rng.random()
        if abs(x - 0.5) + abs(y - 0.5) < 0.45:
            sites.append((x, y))
    check_gradient(quadratic, sites)
    write_csv(os.path.join(TEST_DATA, "quadratic_diamond.csv"), ["x", "y", "f", "fx", "fy"],
              [(x, y) + quadratic(x, y) for x, y in sites])


if __name__ == "__main__":
    main()
