#!/usr/bin/env python3
"""Writes report.md and its PNG pictures from the outputs of scripts/run_main_job.sh.

Usage: python3 scripts/make_report.py build/report
"""
import importlib.util
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (report name, data set, note); the JSON files are written by run_main_job.sh
RUNS = [
    ("plate_delaunay", "Sharma-Sha plate (Problem 1)", ""),
    ("plate_given", "Sharma-Sha plate (Problem 1)", "seed triangulation, planar data"),
    ("plate_surface", "Sharma-Sha plate (Problem 1), x,y,z", "seed triangulation in R^3"),
    ("ship", "Sharma-Sha ship (Problem 2)", ""),
    ("franke_100", "Franke F1, 100 nodes (Renka-Brown set 1)", ""),
]

# Energies and discrete maximum-norm errors the seed reports (Sharma & Sha 2006, Section 4)
PAPER = [
    ("plate (Problem 1)", "Delaunay", 53.7, 0.067, "plate_delaunay"),
    ("plate (Problem 1)", "data dependent (energy swaps)", 23.7, 0.079, None),
    ("ship (Problem 2)", "data dependent (energy swaps)", 33.7, 0.076, "ship"),
]


def franke_function():
    """F1 from data/make_data.py, the script that generated the data (one definition only)."""
    spec = importlib.util.spec_from_file_location("make_data",
                                                  os.path.join(ROOT, "data", "make_data.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return np.vectorize(lambda x, y: module.franke(x, y)[0])


def read_off(path):
    """Vertices (n x 3) and triangles (m x 3) of an OFF file of triangles."""
    with open(path) as f:
        tokens = [t for line in f for t in line.split("#")[0].split()]
    if tokens[0] != "OFF":
        raise ValueError(f"{path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    at = 4
    vertices = np.array(tokens[at:at + 3 * nv], dtype=float).reshape(nv, 3)
    at += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[at])
        if k != 3:
            raise ValueError(f"{path}: a face with {k} vertices")
        faces.append([int(t) for t in tokens[at + 1:at + 4]])
        at += 1 + k
    return vertices, np.array(faces, dtype=int)


def read_triangles(path):
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    return np.array(rows, dtype=int)


def franke_errors(report_dir, report):
    """Grid, the spline and |s - F1| on it (nan outside the hull)."""
    grid = np.loadtxt(os.path.join(report_dir, "franke_100_grid.csv"), delimiter=",", skiprows=1)
    n = report["grid"]["n"]
    x, y, s = (grid[:, k].reshape(n, n) for k in range(3))  # rows: y outer, x inner
    error = np.abs(s - franke_function()(x, y))
    return x, y, s, error


def plot_franke(report_dir, x, y, s, error):
    sites = np.loadtxt(os.path.join(ROOT, "data", "franke_100.csv"), delimiter=",", skiprows=1)
    triangles = read_triangles(os.path.join(report_dir, "franke_100_triangles.txt"))
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.6))
    ax = axes[0]
    filled = ax.contourf(x, y, s, levels=24, cmap="viridis")
    fig.colorbar(filled, ax=ax, shrink=0.9, label="s")
    ax.triplot(sites[:, 0], sites[:, 1], triangles, color="k", linewidth=0.4)
    ax.plot(sites[:, 0], sites[:, 1], "o", color="w", markeredgecolor="k", markersize=3)
    ax.set_title("Clough-Tocher spline s of Franke's F1\n(Delaunay triangulation, exact gradients)")
    ax = axes[1]
    finite = error[np.isfinite(error)]
    mesh = ax.pcolormesh(x, y, np.ma.masked_invalid(error), shading="nearest", cmap="magma",
                         norm=LogNorm(vmin=max(finite.min(), 1e-8), vmax=finite.max()))
    fig.colorbar(mesh, ax=ax, shrink=0.9, label="|s - F1|")
    ax.triplot(sites[:, 0], sites[:, 1], triangles, color="c", linewidth=0.3)
    ax.set_title(f"error |s - F1| on the {x.shape[0]} x {x.shape[1]} grid\n"
                 f"(max {finite.max():.3g}; blank: outside the convex hull)")
    for ax in axes:
        ax.set_aspect("equal")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
    fig.tight_layout()
    path = os.path.join(report_dir, "franke_100.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return os.path.basename(path)


def surface_axes(fig, position, vertices, title, zoom=1.0):
    ax = fig.add_subplot(position, projection="3d")
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    # true proportions: a ship hull must not be stretched into a cube
    ax.set_box_aspect(np.ptp(vertices, axis=0) + 1e-9 * np.ptp(vertices), zoom=zoom)
    return ax


def plot_sampled(ax, off_path, sites=None, triangles=None):
    vertices, faces = read_off(off_path)
    ax.plot_trisurf(vertices[:, 0], vertices[:, 1], vertices[:, 2], triangles=faces,
                    cmap="viridis", linewidth=0.1, edgecolor=(0, 0, 0, 0.15), antialiased=True)
    if sites is not None:
        ax.scatter(sites[:, 0], sites[:, 1], sites[:, 2], color="r", s=18, depthshade=False)
        for t in triangles:
            loop = sites[list(t) + [t[0]]]
            ax.plot(loop[:, 0], loop[:, 1], loop[:, 2], color="k", linewidth=0.8)
    return vertices


def plot_plate(report_dir):
    fig = plt.figure(figsize=(12, 5.4))
    plate = np.loadtxt(os.path.join(ROOT, "data", "sharma_sha_plate.csv"), delimiter=",",
                       skiprows=1)[:, :3]
    seed = read_triangles(os.path.join(ROOT, "data", "sharma_sha_plate_triangles.txt"))
    off = os.path.join(report_dir, "plate_delaunay.off")
    ax = surface_axes(fig, 121, read_off(off)[0], "planar data f = z, Delaunay triangulation")
    plot_sampled(ax, off, plate, [])
    ax.view_init(elev=28, azim=-125)
    off = os.path.join(report_dir, "plate_surface.off")
    ax = surface_axes(fig, 122, read_off(off)[0],
                      "x,y,z surface on the seed triangulation (1,2,3) (3,2,4)")
    plot_sampled(ax, off, plate, seed)
    ax.view_init(elev=28, azim=-125)
    fig.tight_layout()
    path = os.path.join(report_dir, "plate.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return os.path.basename(path)


def plot_ship(report_dir):
    fig = plt.figure(figsize=(11, 5.6))
    ship = np.loadtxt(os.path.join(ROOT, "data", "sharma_sha_ship.csv"), delimiter=",", skiprows=1)
    seed = read_triangles(os.path.join(ROOT, "data", "sharma_sha_ship_triangles.txt"))
    off = os.path.join(report_dir, "ship.off")
    ax = surface_axes(fig, 111, read_off(off)[0],
                      "ship patch (Problem 2): C1 parametric spline surface on the seed "
                      "triangulation (red: data points)", zoom=1.15)
    plot_sampled(ax, off, ship, seed)
    ax.set_yticks([0, 1, 2, 3])
    ax.view_init(elev=22, azim=62)
    fig.tight_layout()
    path = os.path.join(report_dir, "ship.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return os.path.basename(path)


def fmt(x, digits=6):
    return f"{x:.{digits}g}" if x is not None else "-"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    report_dir = sys.argv[1]
    reports = {}
    for name, _, _ in RUNS:
        path = os.path.join(report_dir, name + ".json")
        if os.path.exists(path):
            with open(path) as f:
                reports[name] = json.load(f)

    franke = reports.get("franke_100")
    max_error = None
    if franke:
        x, y, s, error = franke_errors(report_dir, franke)
        finite = error[np.isfinite(error)]
        max_error = finite.max()
        franke_png = plot_franke(report_dir, x, y, s, error)

    lines = ["# ddt fit: Clough-Tocher splines on the bundled data", "",
             "Written by `scripts/make_report.py` from the runs of `scripts/run_main_job.sh` "
             "(the `*.json` files next to this report are the full run reports).", "",
             "## Energy table", "",
             "| data set | mode | triangulation | gradients | vertices | triangles | energy "
             "| min angle (deg) | max \\|error\\| on grid | compute time (ms) |",
             "|---|---|---|---|---:|---:|---:|---:|---:|---:|"]
    rejected = []
    for name, label, note in RUNS:
        title = label + (f" ({note})" if note else "")
        r = reports.get(name)
        if r is None:
            err = os.path.join(report_dir, name + ".err")
            rejected.append((title, open(err).read().strip() if os.path.exists(err) else
                             "no report"))
            lines.append(f"| {title} | | rejected (see below) | | | | | | | |")
            continue
        error = fmt(max_error, 4) if name == "franke_100" else "-"
        ms = 1000 * sum(r["seconds"].values())
        lines.append(f"| {title} | {r['mode']} | {r['triangulation']} | {r['gradients']} "
                     f"| {r['vertices']} | {r['triangles']} | {fmt(r['energy'], 8)} "
                     f"| {fmt(r['min_angle_deg'], 4)} | {error} | {ms:.3g} |")
    lines.append("")
    if franke:
        inside = franke["grid"]["points"] - franke["grid"]["outside"]
        lines += [f"Franke: the error is max \\|s - F1\\| over the {inside} of the "
                  f"{franke['grid']['points']} grid points ({franke['grid']['n']} x "
                  f"{franke['grid']['n']} over the bounding box of the nodes) inside the convex "
                  "hull; the others are `nan` (no extrapolation).", ""]
    for title, message in rejected:
        lines += [f"Rejected: {title}:", "", "    " + message, ""]
    if "plate_given" not in reports:
        lines += ["The seed's plate triangulation (1,2,3) (3,2,4) is rejected as planar data: "
                  "both triangles lie on the same side of their shared edge from (0,1) to (1,1), "
                  "so in the plane they fold over and overlap (it uses both diagonals of the "
                  "square). In R^3 the same triangles form a valid, folded surface, fitted in "
                  "the row `x,y,z` above.", ""]

    lines += ["## The seed's figures", "",
              "| problem | triangulation | seed energy | seed error (max norm) | our energy |",
              "|---|---|---:|---:|---:|"]
    for problem, triangulation, energy, error, ours in PAPER:
        value = fmt(reports[ours]["energy"], 6) if ours in reports else "-"
        lines.append(f"| {problem} | {triangulation} | {energy} | {error} | {value} |")
    lines += ["",
              "The seed does not give its vertex gradients, so our gradient choice differs and "
              "the energies are not expected to match: the plate uses the gradients of the "
              "bilinear interpolant of its corners, f = 1 - x - y + 2xy, which is itself a "
              "quadratic, so the spline reproduces it on either diagonal and E = 8 (the "
              "energy of f over the unit square) for both triangulations: no swap can lower "
              "it. The ship uses the tangent-plane projectors of the vertex normals as "
              "gradients of its three coordinates (energy = sum of the coordinates' "
              "energies). Energy swaps (the seed's data-dependent triangulation) come with "
              "`ddt optimize`.", ""]

    lines += ["## Pictures", ""]
    if franke:
        lines += [f"![Franke F1: spline and error]({franke_png})", ""]
    if "plate_delaunay" in reports and "plate_surface" in reports:
        lines += [f"![plate]({plot_plate(report_dir)})", ""]
    if "ship" in reports:
        lines += [f"![ship]({plot_ship(report_dir)})", ""]

    path = os.path.join(report_dir, "report.md")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    print(path)


if __name__ == "__main__":
    main()
