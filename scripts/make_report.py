#!/usr/bin/env python3
"""Writes report.md and its PNG pictures from the outputs of scripts/run_main_job.sh (the point-cloud
section comes from reconstruct_report.py).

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
    ("plate_ddt", "Sharma-Sha plate (Problem 1)", "from Delaunay"),
    ("plate_ddt_delaunay", "Sharma-Sha plate (Problem 1)", "from Delaunay"),
    ("plate_surface", "Sharma-Sha plate (Problem 1), x,y,z", "seed triangulation in R^3"),
    ("plate_surface_ddt", "Sharma-Sha plate (Problem 1), x,y,z", "from the seed triangulation"),
    ("ship", "Sharma-Sha ship (Problem 2)", "seed triangulation"),
    ("ship_ddt", "Sharma-Sha ship (Problem 2)", "from the seed triangulation"),
    ("ship_ddt_reestimated", "Sharma-Sha ship (Problem 2)", "normals re-estimated"),
    ("franke_100", "Franke F1, 100 nodes (Renka-Brown set 1)", ""),
    ("franke_100_ddt", "Franke F1, 100 nodes", "from Delaunay"),
    ("franke_100_ddt_delaunay", "Franke F1, 100 nodes", "from Delaunay"),
    ("franke_100_global_energy", "Franke F1, 100 nodes", "values only"),
    ("franke_100_global_energy_ddt", "Franke F1, 100 nodes", "values only, from Delaunay"),
]

# Energies and discrete maximum-norm errors the seed reports (Sharma & Sha 2006, Section 4), with
# our runs of the same triangulation
PAPER = [
    ("plate (Problem 1)", "Delaunay", 53.7, 0.067, ["plate_delaunay"]),
    ("plate (Problem 1)", "data dependent (energy swaps)", 23.7, 0.079,
     ["plate_ddt", "plate_surface_ddt"]),
    ("ship (Problem 2)", "data dependent (energy swaps)", 33.7, 0.076,
     ["ship_ddt", "ship_ddt_reestimated"]),
]


def bilinear_plate(x, y):
    """The plate's data f = z as a function: the bilinear interpolant of the four corners."""
    return 1 - x - y + 2 * x * y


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


def grid_errors(report_dir, name, report, function):
    """Grid, the spline and |s - function| on it (nan outside the hull)."""
    grid = np.loadtxt(os.path.join(report_dir, name + "_grid.csv"), delimiter=",", skiprows=1,
                      ndmin=2)
    n = report["grid"]["n"]
    x, y, s = (grid[:, k].reshape(n, n) for k in range(3))  # rows: y outer, x inner
    error = np.abs(s - function(x, y))
    return x, y, s, error


def max_error(report_dir, name, report):
    """max |s - f| over the grid points inside the hull, or None without a known f or grid."""
    if "grid" not in report:
        return None
    if name.startswith("franke_100"):
        function = franke_function()
    elif name.startswith("plate"):
        function = bilinear_plate
    else:
        return None
    error = grid_errors(report_dir, name, report, function)[3]
    return error[np.isfinite(error)].max()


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


def edges_of(triangles):
    return {tuple(sorted((int(t[i]), int(t[(i + 1) % 3])))) for t in triangles for i in range(3)}


def plot_franke_triangulations(report_dir, reports):
    """Delaunay vs the data-dependent triangulations of Franke's 100 nodes (edges that differ from
    Delaunay in red), over the contours of F1."""
    sites = np.loadtxt(os.path.join(ROOT, "data", "franke_100.csv"), delimiter=",", skiprows=1)
    delaunay = read_triangles(os.path.join(report_dir, "franke_100_triangles.txt"))
    panels = [("franke_100", "Delaunay", delaunay)]
    for name, label in [("franke_100_ddt", "DDT, energy criterion, exact gradients"),
                        ("franke_100_global_energy_ddt",
                         "DDT, energy criterion,\nglobal-energy gradients re-estimated")]:
        path = os.path.join(report_dir, name + "_triangles.txt")
        if name in reports and os.path.exists(path):
            panels.append((name, label, read_triangles(path)))
    xs = np.linspace(sites[:, 0].min(), sites[:, 0].max(), 161)
    ys = np.linspace(sites[:, 1].min(), sites[:, 1].max(), 161)
    gx, gy = np.meshgrid(xs, ys)
    f1 = franke_function()(gx, gy)
    reference = edges_of(delaunay)
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 6.2))
    for ax, (name, label, triangles) in zip(np.atleast_1d(axes), panels):
        r = reports[name]
        ax.contourf(gx, gy, f1, levels=20, cmap="Greys", alpha=0.35)
        ax.triplot(sites[:, 0], sites[:, 1], triangles, color="k", linewidth=0.45)
        changed = sorted(edges_of(triangles) - reference)
        for a, b in changed:
            ax.plot(sites[[a, b], 0], sites[[a, b], 1], color="r", linewidth=1.6)
        ax.plot(sites[:, 0], sites[:, 1], "o", color="w", markeredgecolor="k", markersize=3)
        energy = r.get("energy_after", r["energy"])
        text = f"{label}\nenergy {energy:.8g}"
        if "swaps" in r:
            text += f", {r['swaps']} swaps ({len(changed)} edges not in Delaunay, red)"
        ax.set_title(text, fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
    fig.tight_layout()
    path = os.path.join(report_dir, "franke_100_ddt.png")
    fig.savefig(path, dpi=100, bbox_inches="tight")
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


def seconds(r, stage):
    return 1000 * r["seconds"].get(stage, 0)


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
    errors = {name: max_error(report_dir, name, r) for name, r in reports.items()}

    franke = reports.get("franke_100")
    if franke:
        x, y, s, error = grid_errors(report_dir, "franke_100", franke, franke_function())
        franke_png = plot_franke(report_dir, x, y, s, error)

    lines = ["# ddt fit and ddt optimize: Clough-Tocher splines on the bundled data", "",
             "Written by `scripts/make_report.py` from the runs of `scripts/run_main_job.sh` "
             "(the `*.json` files next to this report are the full run reports).", "",
             "## Energy table", "",
             "| data set | mode | triangulation | criterion | gradients | vertices | triangles "
             "| energy | min angle (deg) | max \\|error\\| on grid | compute time (ms) |",
             "|---|---|---|---|---|---:|---:|---:|---:|---:|---:|"]
    rejected = []
    for name, label, note in RUNS:
        title = label + (f" ({note})" if note else "")
        r = reports.get(name)
        if r is None:
            err = os.path.join(report_dir, name + ".err")
            rejected.append((title, open(err).read().strip() if os.path.exists(err) else
                             "no report"))
            lines.append(f"| {title} | | rejected (see below) | | | | | | | | |")
            continue
        ms = 1000 * sum(r["seconds"].values())
        lines.append(f"| {title} | {r['mode']} | {r['triangulation']} "
                     f"| {r.get('criterion', '-')} | {r['gradients']} "
                     f"| {r['vertices']} | {r['triangles']} | {fmt(r['energy'], 8)} "
                     f"| {fmt(r['min_angle_deg'], 4)} | {fmt(errors[name], 4)} | {ms:.3g} |")
    lines.append("")
    if franke:
        inside = franke["grid"]["points"] - franke["grid"]["outside"]
        lines += [f"Errors: max \\|s - f\\| over the grid points inside the convex hull (the "
                  f"others are `nan`, no extrapolation); Franke: f = F1 on a "
                  f"{franke['grid']['n']} x {franke['grid']['n']} grid over the bounding box of "
                  f"the nodes ({inside} of {franke['grid']['points']} points inside); plate: f = "
                  "1 - x - y + 2xy, the bilinear interpolant of the corners (our assumption, see "
                  "below), on a 21 x 21 grid. The surfaces of the parametric runs have no "
                  "reference surface to measure against.", ""]
    for title, message in rejected:
        lines += [f"Rejected: {title}:", "", "    " + message, ""]
    if "plate_given" not in reports:
        lines += ["The seed's plate triangulation (1,2,3) (3,2,4) is rejected as planar data: "
                  "both triangles lie on the same side of their shared edge from (0,1) to (1,1), "
                  "so in the plane they fold over and overlap (it uses both diagonals of the "
                  "square). In R^3 the same triangles form a valid, folded surface, fitted in "
                  "the rows `x,y,z` above.", ""]

    optimized = [(name, label, note) for name, label, note in RUNS
                 if name in reports and "energy_before" in reports[name]]
    if optimized:
        lines += ["## ddt optimize: the data-dependent triangulations", "",
                  "Swaps of interior edges while the criterion strictly drops (decided exactly; "
                  "ties never swap), largest decrease first. `energy before` is the spline's "
                  "thin-plate energy on the initial triangulation, `energy after` on the "
                  "optimized one (see the gradients note below the table).", "",
                  "| run | criterion | gradients | initial | rounds | swaps | evaluations "
                  "| exact stage | invalid | energy before | energy after | min angle before "
                  "| min angle after | optimization (ms) |",
                  "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for name, label, note in optimized:
            r = reports[name]
            lines.append(f"| `{name}` | {r['criterion']} | {r['gradients']} "
                         f"| {r['initial_triangulation']} | {len(r['rounds'])} | {r['swaps']} "
                         f"| {r['evaluations']} | {r['exact_stage_calls']} "
                         f"| {r['invalid_candidates']} | {fmt(r['energy_before'], 8)} "
                         f"| {fmt(r['energy_after'], 8)} | {fmt(r['min_angle_deg_before'], 4)} "
                         f"| {fmt(r['min_angle_deg_after'], 4)} "
                         f"| {seconds(r, 'optimization'):.3g} |")
        lines.append("")
        for name, _, _ in optimized:
            r = reports[name]
            if len(r["rounds"]) > 1:
                steps = "; ".join(f"round {k + 1}: {q['swaps']} swaps, {fmt(q['energy_before'], 7)}"
                                  f" -> {fmt(q['energy_after'], 7)}"
                                  for k, q in enumerate(r["rounds"]))
                lines += [f"`{name}` ({r['energy_gradients']}): {steps}.", ""]

    lines += ["## The seed's figures next to ours", "",
              "| problem | triangulation | seed energy | seed error (max norm) | our run "
              "| our gradients | our swaps | our energy | our max error |",
              "|---|---|---:|---:|---|---|---:|---:|---:|"]
    for problem, triangulation, energy, error, ours in PAPER:
        for k, name in enumerate(ours):
            r = reports.get(name)
            seed = f"| {energy} | {error} " if k == 0 else "| | "
            head = f"| {problem if k == 0 else ''} | {triangulation if k == 0 else ''} "
            if r is None:
                lines.append(head + seed + f"| `{name}` (missing) | | | | |")
                continue
            lines.append(head + seed + f"| `{name}` ({r['mode']}) | {r['gradients']} "
                         f"| {r.get('swaps', '-')} | {fmt(r['energy'], 6)} "
                         f"| {fmt(errors.get(name), 3)} |")
    lines.append("")
    notes = []
    plate, plate_ddt = reports.get("plate_delaunay"), reports.get("plate_ddt")
    if plate and plate_ddt:
        notes.append(
            "**Plate.** Four points in convex position have exactly two triangulations, the two "
            "diagonals of the square. The seed gives neither the function nor the gradients "
            "behind its numbers; we take the data f = z as the bilinear interpolant of the "
            "corners, f = 1 - x - y + 2xy, with its gradients. That f is a quadratic, which the "
            "spline reproduces on either diagonal, so both triangulations have the same energy "
            f"({fmt(plate['energy'], 6)}, that of f over the unit square) and the error is "
            f"round-off ({fmt(errors.get('plate_delaunay'), 3)}). `ddt optimize` finds this "
            f"tie exactly ({plate_ddt['exact_stage_calls']} exact-stage call) and makes "
            f"{plate_ddt['swaps']} swaps: the data-dependent triangulation is the Delaunay one, "
            "and no energy drop like the seed's 53.7 -> 23.7 can occur with these data. The "
            "seed's drop, with a triangulation pattern that it calls similar to the Delaunay "
            "one, can only come from other data, gradients or energy normalisation, none of "
            "which the paper states.")
    plate_surface = reports.get("plate_surface_ddt")
    if plate_surface:
        notes.append(
            "In R^3 (parametric mode, the seed's folded triangulation) the one interior edge is "
            f"a valid candidate, but with the seed's vertex normals the swap would raise the "
            f"energy: {plate_surface['swaps']} swaps, energy {fmt(plate_surface['energy'], 6)}.")
    ship, ship_ddt = reports.get("ship"), reports.get("ship_ddt")
    if ship and ship_ddt:
        again = reports.get("ship_ddt_reestimated")
        text = (f"**Ship.** From the seed's strip of 7 triangles, energy swaps lower the energy "
                f"of the parametric spline from {fmt(ship_ddt['energy_before'], 6)} to "
                f"{fmt(ship_ddt['energy_after'], 6)} ({ship_ddt['swaps']} swaps; the gradients "
                "of the coordinates are the tangent-plane projectors of the seed mesh's vertex "
                "normals, fixed during the pass).")
        if again:
            text += (f" Re-estimating the normals on the new mesh and optimizing again "
                     f"({len(again['rounds'])} rounds, the last without a swap) ends at energy "
                     f"{fmt(again['energy_after'], 6)}: the same triangles with the final mesh's "
                     "normals (the energy changed with the gradients, not by a swap).")
        text += (f" The seed's 33.7 is {33.7 / ship_ddt['energy_after']:.0f} times ours: its "
                 "gradients, normals and energy scaling are not given, so the values are not "
                 "comparable; it gives no energy for its initial ship triangulation either, so "
                 "not even the relative drop can be compared. Its error of 0.076 is measured against a hull "
                 "surface that is not given (the spline interpolates the 9 points exactly), so we "
                 "cannot compute it.")
        notes.append(text)
    fr, fr_ddt = reports.get("franke_100"), reports.get("franke_100_ddt")
    if fr and fr_ddt:
        text = (f"**Franke's 100 nodes** (not in the seed). With F1's exact gradients the "
                f"energy drops by {fmt(fr_ddt['energy_before'] - fr_ddt['energy_after'], 4)} "
                f"({fr_ddt['swaps']} swaps), from {fmt(fr_ddt['energy_before'], 8)}: a small "
                "share, because the total is dominated by one sliver triangle on the convex hull "
                "(it carries 3.7157e7 of the energy, as measured in the user manual), which the "
                f"optimization keeps: the smallest angle is "
                f"{fmt(fr_ddt['min_angle_deg_before'], 4)} degrees before and "
                f"{fmt(fr_ddt['min_angle_deg_after'], 4)} after. The drop is "
                "still of the order of F1's own energy (about 214, user manual). The max error "
                f"on the grid goes from {fmt(errors.get('franke_100'), 6)} to "
                f"{fmt(errors.get('franke_100_ddt'), 6)}.")
        fd = reports.get("franke_100_ddt_delaunay")
        if fd:
            text += (f" The Delaunay criterion from the Delaunay triangulation makes "
                     f"{fd['swaps']} swaps, as it must.")
        ge, ge_ddt = reports.get("franke_100_global_energy"), reports.get(
            "franke_100_global_energy_ddt")
        if ge and ge_ddt:
            text += (f" With gradients estimated from the values (minimum global energy on the "
                     f"current triangulation, re-estimated after each round) the energy goes "
                     f"from {fmt(ge['energy'], 6)} (Delaunay) to {fmt(ge_ddt['energy'], 6)} "
                     f"({ge_ddt['swaps']} swaps in {len(ge_ddt['rounds'])} rounds), the max "
                     f"error from {fmt(errors.get('franke_100_global_energy'), 6)} to "
                     f"{fmt(errors.get('franke_100_global_energy_ddt'), 6)}.")
        notes.append(text)
    for note in notes:
        lines += [note, ""]

    lines += ["## Pictures", ""]
    if franke:
        lines += [f"![Franke F1: spline and error]({franke_png})", ""]
    if franke and "franke_100_ddt" in reports:
        lines += ["Franke's 100 nodes: the Delaunay and the data-dependent triangulations; red: "
                  "the edges that are not Delaunay edges.", "",
                  f"![Franke 100: Delaunay vs DDT]({plot_franke_triangulations(report_dir, reports)})",
                  ""]
    if "plate_delaunay" in reports and "plate_surface" in reports:
        lines += [f"![plate]({plot_plate(report_dir)})", ""]
    if "ship" in reports:
        lines += [f"![ship]({plot_ship(report_dir)})", ""]

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import reconstruct_report  # noqa: E402
    lines += reconstruct_report.section(report_dir)

    path = os.path.join(report_dir, "report.md")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    print(path)


if __name__ == "__main__":
    main()
