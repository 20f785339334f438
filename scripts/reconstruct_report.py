"""The point-cloud section of the main job's report: the `ddt reconstruct` runs of
scripts/run_main_job.sh (named reconstruct_*), tabulated, with pictures of the parameterization,
the triangulation of the samples and the smooth surface, coloured by their distances."""
import json
import os

import numpy as np
from matplotlib.colors import Normalize
from matplotlib.ticker import MaxNLocator
from scipy.spatial import cKDTree

import make_report as report  # the picture helpers (caption, colour bar) and the OFF reader

plt = report.plt

# (run name, what the samples are, reference); the files are written by run_main_job.sh
RUNS = [
    ("reconstruct_wigley", "Wigley-type hull, 3000 irregular samples (synthetic, truth known)",
     "the true hull surface (wigley_truth.off)"),
    ("reconstruct_pieces", "two separate pieces in one cloud, a dome and a wavy square, 3000 "
     "interleaved samples (synthetic, truth known)", "the true surfaces (pieces_truth.off)"),
    ("reconstruct_nefertiti", "nefertiti.off vertices (299, a scanned face)",
     "the scan mesh data/nefertiti.off"),
    ("reconstruct_mushroom", "mushroom.off vertices (2337)", "the scan mesh data/mushroom.off"),
    ("reconstruct_patch-01", "patch-01.off vertices (735, a CAD patch)",
     "the CAD mesh data/patch-01.off"),
]


def fmt(x, digits=4):
    return "-" if x is None else f"{x:.{digits}g}"


def distances_to_triangles(points, a, b, c):
    """Exact distances of points (m x 3) to triangles (a, b, c), row by row: to the plane where
    the projection is inside the triangle, else to the nearest of its three edges."""
    normal = np.cross(b - a, c - a)
    area2 = np.einsum("ij,ij->i", normal, normal)
    with np.errstate(invalid="ignore", divide="ignore"):  # degenerate triangles: edges only
        inside = np.ones(len(points), bool)
        for p, q in ((a, b), (b, c), (c, a)):
            inside &= np.einsum("ij,ij->i", np.cross(q - p, points - p), normal) >= 0
        plane = np.abs(np.einsum("ij,ij->i", points - a, normal)) / np.sqrt(area2)
    edges = np.min([distances_to_segments(points, p, q) for p, q in ((a, b), (b, c), (c, a))],
                   axis=0)
    return np.where(inside & (area2 > 0), plane, edges)


def distances_to_segments(points, p, q):
    d = q - p
    length2 = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", points - p, d) / np.where(length2 > 0, length2, 1), 0, 1)
    return np.linalg.norm(points - p - t[:, None] * d, axis=1)


def distances_to_mesh(points, vertices, faces):
    """Exact distance of each point to the triangle mesh. Candidates: the triangles whose centroid
    is within (distance to the nearest vertex) + (largest centroid-vertex distance), which
    contains the closest triangle."""
    corners = vertices[faces]
    centroids = corners.mean(axis=1)
    reach = np.linalg.norm(corners - centroids[:, None], axis=2).max()
    nearest_vertex = cKDTree(vertices[np.unique(faces)]).query(points)[0]
    candidates = cKDTree(centroids).query_ball_point(points, nearest_vertex + reach)
    counts = np.array([len(c) for c in candidates])
    rows = np.repeat(np.arange(len(points)), counts)
    triangles = np.concatenate(candidates).astype(int)
    d = distances_to_triangles(points[rows], *(corners[triangles, k] for k in range(3)))
    return np.minimum.reduceat(d, np.concatenate([[0], np.cumsum(counts)[:-1]]))


# thin shapes (the Wigley hull) get their short axes stretched to this share of the longest
LEAST_AXIS = 0.35
# the colour scales of the distances end at this percentile: a few large distances (sharp edges,
# the border) would leave the rest of the surface in one colour
TOP_PERCENTILE = 99


def distance_panel(fig, position, vertices, faces, distances, title, label, edges=0.0):
    """A 3D panel of the mesh coloured by the per-vertex distances, with the colour bar below."""
    # zoom < 1: room inside the axes for the z label
    ax = report.surface_axes(fig, position, vertices, title, zoom=0.9, least=LEAST_AXIS)
    norm = Normalize(0, np.percentile(distances, TOP_PERCENTILE))
    surface = report.coloured_surface(ax, vertices, faces, distances, norm, cmap="plasma",
                                      edges=edges)
    bar = report.colour_bar(fig, surface, ax, label, pad=0.06, location="bottom", extend="max")
    bar.locator = MaxNLocator(4)  # room for long labels like 0.00025
    bar.update_ticks()
    ax.tick_params(labelsize=8)
    return ax


def reference_file(run):
    """The --reference mesh of a run: as given (from the repository root, where the job runs)."""
    path = run.get("reference", {}).get("file")
    if path and not os.path.isabs(path) and not os.path.exists(path):
        path = os.path.join(report.ROOT, path)
    return path if path and os.path.exists(path) else None


def rms(values):
    return float(np.sqrt(np.mean(values ** 2)))


def distance_summary(distances, reported):
    """Our distances' rms and max, saying whether they are the run report's (to 1e-6)."""
    ours = (rms(distances), float(distances.max()))
    same = reported and np.allclose(ours, (reported["rms"], reported["max"]), rtol=1e-6)
    text = f"rms {fmt(ours[0])}, max {fmt(ours[1])}"
    if same:
        return text + ", as in the run report"
    if reported:
        return text + f" (run report: rms {fmt(reported['rms'])}, max {fmt(reported['max'])})"
    return text


def picture(report_dir, name, what, reference_name, run):
    """The figure of one run (markdown lines, with the caption), or [] if its files are missing."""
    files = {k: os.path.join(report_dir, f"{name}_{k}.off") for k in ("uv", "mesh", "surface")}
    reference = reference_file(run)
    if not all(os.path.exists(p) for p in files.values()) or not reference:
        return []
    (uv, uv_faces), (samples, mesh_faces), (surface, surface_faces) = (
        report.read_off(files[k]) for k in ("uv", "mesh", "surface"))
    to_surface = distances_to_mesh(samples, surface, surface_faces)
    to_reference = distances_to_mesh(surface, *report.read_off(reference))
    fig = plt.figure(figsize=(17, 6))
    ax = fig.add_subplot(131)
    ax.triplot(uv[:, 0], uv[:, 1], uv_faces, linewidth=0.25)
    ax.set_aspect("equal")
    ax.set_xlabel("u")
    ax.set_ylabel("v")
    ax.set_title("(a) mesh parameterization of the optimized triangulation", fontsize=9)
    distance_panel(fig, 132, samples, mesh_faces, to_surface,
                   "(b) triangulation of the samples (after edge swaps)",
                   "distance from sample to smooth surface (units of the input coordinates)", 0.08)
    distance_panel(fig, 133, surface, surface_faces, to_reference,
                   "(c) smooth surface (B-spline fit, sampled)",
                   "distance from surface to reference (units of the input coordinates)")
    fig.tight_layout()
    caption = (
        f"`ddt reconstruct` of {what}: (a) the parameter domain (u, v) of the triangulation of "
        f"the samples; (b) that triangulation ({len(samples)} samples, {len(mesh_faces)} "
        f"triangles), coloured by each sample's distance to the smooth surface "
        f"({distance_summary(to_surface, run_distances(run))}); (c) the smooth surface as "
        f"sampled by the tool ({len(surface)} vertices), coloured by each vertex's distance to "
        f"the reference, {reference_name} "
        f"({distance_summary(to_reference, run['reference'].get('surface_to_reference'))}). "
        "Distance: the exact Euclidean distance of a point to the nearest triangle of the other "
        f"mesh, computed here; a triangle's colour is the mean of its vertices', and the colour "
        f"bars end at the {TOP_PERCENTILE}th percentile of the distances (larger ones in the top "
        "colour). Axes x, y, z "
        f"in the input's units, {proportions(surface)} (bounding box diagonal "
        f"{fmt(run.get('bounding_box_diagonal'))}).")
    return report.save_picture(fig, report_dir, name, caption, dpi=100)


def proportions(vertices):
    stretched = report.box_aspect(vertices, LEAST_AXIS)[1]
    if not stretched:
        return "in true proportions"
    return (f"in true proportions except {' and '.join(stretched)}, stretched to "
            f"{LEAST_AXIS:g} of the longest axis")


def run_distances(run):
    """The run report's distances of the samples to the surface, as a {rms, max} pair."""
    return {"rms": run["rms_distance"], "max": run["max_distance"]}


def section(report_dir):
    """Markdown lines of the section (empty when no reconstruct run is there)."""
    runs = []
    for name, what, reference in RUNS:
        path = os.path.join(report_dir, name + ".json")
        if os.path.exists(path):
            with open(path) as f:
                runs.append((name, what, reference, json.load(f)))
    if not runs:
        return []
    lines = ["## ddt reconstruct: from point clouds to smooth surfaces", "",
             "Hormann's pipeline with the defaults of `ddt reconstruct`: meshless "
             "parameterization (16 nearest neighbours, shape-preserving weights, boundary on the "
             "unit square), Delaunay triangulation of the parameter points lifted to the samples, "
             "edge swaps lowering the absolute mean curvature, CGAL's mean-value mesh "
             "parameterization (square border), a quad remesh, and a cubic B-spline fitted to "
             "the samples with thin-plate smoothing. 'reference': the distance of the sampled "
             "smooth surface to the true surface (the synthetic hull) or to the original mesh "
             "(the scans, whose vertices are the samples). The cloud of two pieces is "
             "reconstructed piece by piece (the connected components of the 16-nearest-neighbour "
             "graph): its angle distortion is given per piece, the other numbers for both. "
             "patch-01 is a CAD part with sharp 90 degree "
             "edges, which a smooth bicubic surface rounds off: its distances are about 1% of its "
             "size.", "",
             "| samples | n | swaps | mean curvature before → after | angle distortion (deg, "
             "mean) | flipped or degenerate uv triangles | rms / max distance samples → surface | "
             "rms / max distance surface → reference | bounding box diagonal | seconds |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name, what, _, r in runs:
        # a cloud of several pieces: one report per piece; the costs are sums over the edges
        parts = r.get("component_reports", [r])
        swaps = [p["triangulation"]["edge_swaps"] for p in parts]
        mp = [p["mesh_parameterization"] for p in parts]
        ref = r.get("reference", {}).get("surface_to_reference")
        before, after = (sum(s[key] for s in swaps) if all(key in s for s in swaps) else None
                         for key in ("cost_before", "cost_after"))
        distortion = " / ".join(fmt(m["mean_angle_distortion_deg"]) for m in mp)
        lines.append(
            f"| {what} | {r['samples']} | {sum(s.get('swaps', 0) for s in swaps)} | "
            f"{fmt(before)} → {fmt(after)} | "
            f"{distortion} | {sum(m['flipped_triangles'] for m in mp)} | "
            f"{fmt(r['rms_distance'])} / {fmt(r['max_distance'])} | "
            + (f"{fmt(ref['rms'])} / {fmt(ref['max'])}" if ref else "-")
            + f" | {fmt(r.get('bounding_box_diagonal'))} | {fmt(r['seconds']['total'], 3)} |")
    lines.append("")
    for name, what, reference, r in runs:
        lines += picture(report_dir, name, what, reference, r)
    return lines
