#!/usr/bin/python3
"""Figures of the Data_dependent_triangulation user manual.

Run with Debian's Python (it has NumPy, SciPy and matplotlib):

    /usr/bin/python3 doc/make_figures.py            # writes doc/Data_dependent_triangulation/fig/*.png

The figures are committed; run this again after changing it. Figures 2 and 3 need spline values.
They are computed here by a NumPy port of the package's element (`ct_coefficients`, `ct_evaluate`:
the formulas of include/CGAL/Data_dependent_triangulation/internal/Clough_tocher_element.h,
same coefficient layout), written for the figures only. The port can be checked against the C++
examples, whose outputs it reads:

    /usr/bin/python3 doc/make_figures.py --check-2d clough_tocher_interpolant_2.off \\
                                         --check-3d clough_tocher_traits_3.csv

where the OFF file comes from `clough_tocher_interpolant_2 examples/data/franke_33.csv` and the
CSV from `clough_tocher_traits_3`.
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from scipy.spatial import Delaunay  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FIG = os.path.join(HERE, "Data_dependent_triangulation", "fig")
FRANKE_33 = os.path.join(HERE, "..", "examples", "data", "franke_33.csv")
SPHERE = os.path.join(HERE, "..", "examples", "data", "sphere.off")


# --------------------------------------------------------------------------------------------
# The reduced Clough-Tocher element (figures only), on triangles in R^3; planar data use z = 0,
# where the spatial element equals the planar one.

def nxt(i):
    return (i + 1) % 3


def prv(i):
    return (i + 2) % 3


def micro_table(k):
    """Global coefficient index of micro-triangle k = (P_a, P_b, C) by powers (i of P_a, j of P_b)."""
    a, b = nxt(k), prv(k)
    return {(3, 0): a, (0, 3): b, (0, 0): 18, (2, 1): 3 + 2 * a, (2, 0): 9 + a,
            (1, 2): 4 + 2 * b, (0, 2): 9 + b, (1, 0): 15 + a, (0, 1): 15 + b, (1, 1): 12 + k}


def domain_points(p):
    """The 19 domain points of the split of triangle p (3 x d), in the coefficient layout."""
    centroid = p.mean(axis=0)
    points = np.zeros((19, p.shape[1]))
    for k in range(3):
        a, b = nxt(k), prv(k)
        for (i, j), index in micro_table(k).items():
            points[index] = (i * p[a] + j * p[b] + (3 - i - j) * centroid) / 3
    return points


def ct_coefficients(p, f, g):
    """The 19 Bezier coefficients from vertex points p (3 x 3), values f (3), gradients g (3 x 3)."""
    c = np.zeros(19)
    for i in range(3):
        c[i] = f[i]
        c[3 + 2 * i] = f[i] + np.dot(p[nxt(i)] - p[i], g[i]) / 3
        c[4 + 2 * i] = f[i] + np.dot(p[prv(i)] - p[i], g[i]) / 3
        c[9 + i] = (c[i] + c[3 + 2 * i] + c[4 + 2 * i]) / 3
    for k in range(3):
        a, b = nxt(k), prv(k)
        e = p[b] - p[a]
        theta = (1 + np.dot(p[k] - p[a], e) / np.dot(e, e)) / 3
        t_ab, t_ba = c[3 + 2 * a], c[4 + 2 * b]
        d0 = c[9 + a] - (1 - theta) * c[a] - theta * t_ab
        d2 = c[9 + b] - (1 - theta) * t_ba - theta * c[b]
        c[12 + k] = (1 - theta) * t_ab + theta * t_ba + (d0 + d2) / 2
    for i in range(3):
        c[15 + i] = (c[9 + i] + c[12 + nxt(i)] + c[12 + prv(i)]) / 3
    c[18] = (c[15] + c[16] + c[17]) / 3
    return c


def barycentric(p, q):
    """Barycentric coordinates (m x 3) of the projections of points q (m x 3) on triangle p."""
    n = np.cross(p[1] - p[0], p[2] - p[0])
    nn = np.dot(n, n)
    beta = np.zeros((len(q), 3))
    for i in range(3):
        a, b = p[nxt(i)], p[prv(i)]
        beta[:, i] = np.cross(b - a, q - a) @ n / nn
    return beta


def ct_evaluate(c, beta):
    """Spline values at barycentric coordinates beta (m x 3); c is (19,) or (m, 19)."""
    c = np.broadcast_to(c, (len(beta), 19))
    k = np.argmin(beta, axis=1)  # lowest index on ties, as the package
    rows = np.arange(len(beta))
    a, b = (k + 1) % 3, (k + 2) % 3
    mu = np.stack([beta[rows, a] - beta[rows, k], beta[rows, b] - beta[rows, k],
                   3 * beta[rows, k]], axis=1)
    multinomial = {(3, 0): 1, (0, 3): 1, (0, 0): 1, (2, 1): 3, (2, 0): 3, (1, 2): 3, (0, 2): 3,
                   (1, 0): 3, (0, 1): 3, (1, 1): 6}
    value = np.zeros(len(beta))
    for kk in range(3):
        sel = k == kk
        for (i, j), index in micro_table(kk).items():
            value[sel] += (multinomial[(i, j)] * c[sel, index] * mu[sel, 0] ** i * mu[sel, 1] ** j
                           * mu[sel, 2] ** (3 - i - j))
    return value


# --------------------------------------------------------------------------------------------
# Data

def franke(x, y):
    e1 = 0.75 * np.exp(-((9 * x - 2) ** 2 + (9 * y - 2) ** 2) / 4)
    e2 = 0.75 * np.exp(-(9 * x + 1) ** 2 / 49 - (9 * y + 1) / 10)
    e3 = 0.5 * np.exp(-((9 * x - 7) ** 2 + (9 * y - 3) ** 2) / 4)
    e4 = 0.2 * np.exp(-(9 * x - 4) ** 2 - (9 * y - 7) ** 2)
    fx = -4.5 * (9 * x - 2) * e1 - 18 / 49 * (9 * x + 1) * e2 - 4.5 * (9 * x - 7) * e3 + \
        18 * (9 * x - 4) * e4
    fy = -4.5 * (9 * y - 2) * e1 - 0.9 * e2 - 4.5 * (9 * y - 3) * e3 + 18 * (9 * y - 7) * e4
    return e1 + e2 + e3 - e4, fx, fy


def read_off(path):
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    assert words[0].endswith("OFF"), path
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    stride = 7 if words[0] == "COFF" else 3
    v = np.array(words[pos:pos + stride * nv], dtype=float).reshape(nv, stride)[:, :3]
    pos += stride * nv
    faces = []
    for _ in range(nf):
        n = int(words[pos])
        faces.append([int(w) for w in words[pos + 1:pos + 1 + n]])
        pos += 1 + n
    return v, np.array(faces)


def franke_33():
    data = np.loadtxt(FRANKE_33, delimiter=",", skiprows=1)
    return data[:, :2], data[:, 2], data[:, 3:5]


def planar_spline(points, values, gradients):
    """Delaunay triangulation and the coefficients of every triangle (z = 0 embedding)."""
    tri = Delaunay(points)
    p3 = np.hstack([points, np.zeros((len(points), 1))])
    g3 = np.hstack([gradients, np.zeros((len(points), 1))])
    coefficients = np.array([ct_coefficients(p3[s], values[s], g3[s]) for s in tri.simplices])
    return tri, p3, coefficients


def planar_values(tri, p3, coefficients, x, y):
    """Spline values at points (x, y); NaN outside the convex hull."""
    q = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    simplex = tri.find_simplex(q[:, :2])
    out = np.full(x.size, np.nan)
    for s in np.unique(simplex[simplex >= 0]):
        sel = simplex == s
        out[sel] = ct_evaluate(coefficients[s], barycentric(p3[tri.simplices[s]], q[sel]))
    return out.reshape(x.shape)


# --------------------------------------------------------------------------------------------
# Figure 1: the split and the 19 domain points

def figure_split():
    p = np.array([[0.0, 0.0], [1.0, 0.0], [0.38, 0.86]])
    centroid = p.mean(axis=0)
    d = domain_points(p)
    fig, ax = plt.subplots(figsize=(7.2, 6.0))
    # control-net lattice of each micro-triangle, faint
    for k in range(3):
        t = micro_table(k)
        for i in range(3):
            for j in range(3 - i):
                tri = [t[(i + 1, j)], t[(i, j + 1)], t[(i, j)], t[(i + 1, j)]]
                ax.plot(d[tri, 0], d[tri, 1], color="0.85", lw=0.8, zorder=1)
    for i in range(3):
        ax.plot(*zip(p[i], p[nxt(i)]), color="black", lw=2.2, zorder=2)
        ax.plot(*zip(p[i], centroid), color="black", lw=1.2, ls="--", zorder=2)
    groups = [
        (range(0, 3), "tab:blue", r"$c_i = f_i$ (value)"),
        (range(3, 9), "tab:orange",
         r"$c_{3+2i} = f_i + (P_{i+1}-P_i)\cdot g_i/3$, $c_{4+2i}$: same towards $P_{i+2}$"),
        (range(9, 12), "tab:green", r"$c_{9+i}$: towards $C$ (vertex $C^1$)"),
        (range(12, 15), "tab:red", r"$c_{12+k}$: edge middle (linear cross derivative)"),
        (range(15, 18), "tab:purple", r"$c_{15+i}$: ring around $C$ (interior $C^1$)"),
        (range(18, 19), "black", r"$c_{18}$: centroid"),
    ]
    for indices, colour, label in groups:
        idx = list(indices)
        ax.scatter(d[idx, 0], d[idx, 1], s=70, color=colour, zorder=3, label=label,
                   edgecolors="white", linewidths=0.8)
    for index in range(19):
        # labels pushed away from the centroid (vertex labels below or beside the vertex), on a
        # white box so that edges do not cross them
        v = d[index] - centroid
        v = v / np.linalg.norm(v) if np.linalg.norm(v) > 1e-9 else np.array([0.6, -0.8])
        shift = {0: (0.0, -0.045), 1: (0.0, -0.045), 2: (0.05, 0.0)}.get(index, 0.042 * v)
        ax.annotate(str(index), d[index] + shift, fontsize=10, ha="center", va="center",
                    zorder=4, bbox=dict(boxstyle="round,pad=0.12", fc="white", ec="none",
                                        alpha=0.85))
    for i, (dx, dy) in enumerate([(-0.07, 0.0), (0.07, 0.0), (-0.06, 0.0)]):
        ax.annotate(rf"$P_{i}$", p[i] + [dx, dy], fontsize=14, ha="center", va="center")
    ax.annotate(r"$C$", centroid + [-0.045, 0.02], fontsize=13, ha="center", va="center")
    for k in range(3):
        # in the empty control triangle next to P_{k+1}
        a = nxt(k)
        spot = (d[12 + k] + d[9 + a] + d[3 + 2 * a]) / 3
        ax.annotate(rf"$T_{k}$", spot, fontsize=13, ha="center", va="center", color="0.35",
                    zorder=4)
    ax.set_xlim(-0.12, 1.12)
    ax.set_ylim(-0.08, 0.98)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.02), fontsize=9.5, frameon=False, ncol=1)
    ax.set_title("Clough-Tocher split: micro-triangle $T_k = (P_{k+1}, P_{k+2}, C)$, "
                 "19 coefficients", fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "clough_tocher_split.png"), dpi=110)
    plt.close(fig)


# --------------------------------------------------------------------------------------------
# Figure 2: contour lines, piecewise linear (C0) against Clough-Tocher (C1)

def figure_contours():
    points, values, gradients = franke_33()
    tri, p3, coefficients = planar_spline(points, values, gradients)
    n = 401
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    exact = franke(x, y)[0]
    ct = planar_values(tri, p3, coefficients, x, y)
    q = np.stack([x.ravel(), y.ravel()], axis=1)
    simplex = tri.find_simplex(q)
    transform = tri.transform[simplex]
    b2 = np.einsum("ijk,ik->ij", transform[:, :2], q - transform[:, 2])
    bary = np.hstack([b2, 1 - b2.sum(axis=1, keepdims=True)])
    linear = np.einsum("ij,ij->i", bary, values[tri.simplices[simplex]]).reshape(x.shape)
    levels = np.linspace(0.0, 1.2, 25)
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.8))
    panels = [(exact, "Franke's function F1"),
              (linear, "piecewise linear interpolant ($C^0$)"),
              (ct, "Clough-Tocher interpolant ($C^1$)")]
    for ax, (z, title) in zip(axes, panels):
        ax.triplot(points[:, 0], points[:, 1], tri.simplices, color="0.8", lw=0.7)
        ax.contour(x, y, z, levels=levels, cmap="viridis", linewidths=1.0)
        ax.plot(points[:, 0], points[:, 1], "k.", ms=4)
        ax.set_title(title, fontsize=11)
        ax.set_aspect("equal")
        ax.set_xticks([0, 0.5, 1])
        ax.set_yticks([0, 0.5, 1])
    fig.suptitle("Franke's 33 nodes, Delaunay triangulation, exact gradients: contour lines "
                 "0, 0.05, ..., 1.2", fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "clough_tocher_contours.png"), dpi=100)
    plt.close(fig)

    # the package logo: a crop of the C1 panel
    fig = plt.figure(figsize=(1.2, 1.2))
    ax = fig.add_axes([0, 0, 1, 1])
    ax.triplot(points[:, 0], points[:, 1], tri.simplices, color="0.75", lw=0.4)
    ax.contour(x, y, ct, levels=levels, cmap="viridis", linewidths=0.8)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.axis("off")
    fig.savefig(os.path.join(FIG, "data_dependent_triangulation_logo.png"), dpi=100)
    plt.close(fig)


# --------------------------------------------------------------------------------------------
# Figure 3: the spline of f = x y z on the icosphere, against linear interpolation on the faces

def figure_sphere():
    v, faces = read_off(SPHERE)
    f = v[:, 0] * v[:, 1] * v[:, 2]
    g = np.stack([v[:, 1] * v[:, 2], v[:, 0] * v[:, 2], v[:, 0] * v[:, 1]], axis=1)
    n = 8
    lattice = [(i, j) for i in range(n + 1) for j in range(n + 1 - i)]
    slot = {ij: s for s, ij in enumerate(lattice)}
    small = []
    for i, j in lattice:
        if i + j < n:
            small.append((slot[(i, j)], slot[(i + 1, j)], slot[(i, j + 1)]))
            if i + j + 1 < n:
                small.append((slot[(i + 1, j)], slot[(i + 1, j + 1)], slot[(i, j + 1)]))
    weights = np.array([[i / n, j / n, (n - i - j) / n] for i, j in lattice])
    # orthographic view from direction `view`, image basis (right, up)
    elevation, azimuth = np.radians(25), np.radians(35)
    view = np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                     np.sin(elevation)])
    right = np.cross([0, 0, 1], view)
    right /= np.linalg.norm(right)
    up = np.cross(view, right)
    light = view + 0.6 * up - 0.3 * right
    light /= np.linalg.norm(light)
    cmap = plt.get_cmap("coolwarm")
    extreme = 1 / (3 * np.sqrt(3))  # max of |x y z| on the unit sphere
    fig, axes = plt.subplots(1, 2, figsize=(10, 5.5))
    for ax, spline in zip(axes, [False, True]):
        polygons, colours, xy, values, triangles = [], [], [], [], []
        for face in faces:
            p = v[face]
            normal = np.cross(p[1] - p[0], p[2] - p[0])
            normal /= np.linalg.norm(normal)
            if normal @ view <= 0:
                continue  # back face
            q = weights @ p
            s = ct_evaluate(ct_coefficients(p, f[face], g[face]), weights) if spline \
                else weights @ f[face]
            shade = 0.6 + 0.4 * max(0.0, float(normal @ light))
            projected = np.stack([q @ right, q @ up], axis=1)
            base = len(xy)
            xy.extend(projected)
            values.extend(s)
            for t in small:
                polygons.append(projected[list(t)])
                rgb = np.array(cmap(0.5 + 0.5 * s[list(t)].mean() / extreme)[:3])
                colours.append(np.clip(rgb * shade, 0, 1))
                triangles.append([base + i for i in t])
        ax.add_collection(PolyCollection(polygons, facecolors=colours, edgecolors=colours,
                                         linewidths=0.3))
        xy = np.array(xy)
        ax.tricontour(xy[:, 0], xy[:, 1], triangles, np.array(values),
                      levels=np.linspace(-0.175, 0.175, 15), colors="black", linewidths=0.7,
                      negative_linestyles="solid")
        for face in faces:  # the mesh edges of the front faces
            p = v[face]
            if np.cross(p[1] - p[0], p[2] - p[0]) @ view <= 0:
                continue
            loop = p[[0, 1, 2, 0]]
            ax.plot(loop @ right, loop @ up, color="0.25", lw=0.3, alpha=0.5)
        ax.set_xlim(-1.02, 1.02)
        ax.set_ylim(-1.02, 1.02)
        ax.set_aspect("equal")
        ax.axis("off")
        ax.set_title("Clough-Tocher spline ($C^1$ across the edges)" if spline
                     else "linear interpolation on the faces ($C^0$)", fontsize=11)
    fig.suptitle("f = xyz on a 320-face icosphere, from values and 3D gradients at the vertices; "
                 "contour lines every 0.025", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(os.path.join(FIG, "clough_tocher_sphere.png"), dpi=80)
    plt.close(fig)


# --------------------------------------------------------------------------------------------
# Checks of the NumPy port against the C++ examples

def check_2d(off):
    v, _ = read_off(off)
    points, values, gradients = franke_33()
    tri, p3, coefficients = planar_spline(points, values, gradients)
    s = planar_values(tri, p3, coefficients, v[:, 0], v[:, 1])
    error = np.abs(s - v[:, 2])
    # Nodes 23, 25, 27 and 28 are cocircular: Qhull and CGAL may choose different diagonals of
    # their quadrilateral, so the splines differ there (and only there).
    from matplotlib.path import Path
    quad = Path(points[[22, 26, 27, 24]]).contains_points(v[:, :2], radius=1e-9)
    print(f"2D: {len(v)} samples, max |numpy - C++| = {error[~quad].max():.2e} outside the "
          f"cocircular quadrilateral ({quad.sum()} samples in it, max {error[quad].max():.2e})")


def check_3d(csv):
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    p = np.array([[1.0, 0, 0], [0, 2, 1], [-1, 1, 3]])

    def f(q):
        return q[:, 0] * q[:, 1] * q[:, 2] + q[:, 0] ** 2 - q[:, 2]

    g = np.array([[q[1] * q[2] + 2 * q[0], q[0] * q[2], q[0] * q[1] - 1] for q in p])
    c = ct_coefficients(p, f(p), g)
    q = data[:, :3] @ p
    s = ct_evaluate(c, barycentric(p, q))
    print(f"3D: {len(q)} samples, max |numpy - C++| = {np.abs(s - data[:, 3]).max():.2e}")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check-2d", metavar="OFF",
                        help="output of clough_tocher_interpolant_2 examples/data/franke_33.csv")
    parser.add_argument("--check-3d", metavar="CSV", help="output of clough_tocher_traits_3")
    args = parser.parse_args()
    if args.check_2d or args.check_3d:
        if args.check_2d:
            check_2d(args.check_2d)
        if args.check_3d:
            check_3d(args.check_3d)
        return 0
    os.makedirs(FIG, exist_ok=True)
    figure_split()
    figure_contours()
    figure_sphere()
    print("figures written to", FIG)
    return 0


if __name__ == "__main__":
    sys.exit(main())
