"""The point-cloud section of the main job's report: the `ddt reconstruct` runs of
scripts/run_main_job.sh (named reconstruct_*), tabulated, with pictures of the parameterization,
the triangulation of the samples and the smooth surface."""
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# (run name, what the samples are); the files are written by run_main_job.sh
RUNS = [
    ("reconstruct_wigley", "Wigley-type hull, 3000 irregular samples (synthetic, truth known)"),
    ("reconstruct_nefertiti", "nefertiti.off vertices (299, a scanned face)"),
    ("reconstruct_mushroom", "mushroom.off vertices (2337)"),
    ("reconstruct_patch-01", "patch-01.off vertices (735, a CAD patch)"),
]


def read_off(path):
    with open(path) as f:
        words = [w for line in f if not line.lstrip().startswith("#") for w in line.split()]
    nv, nf = int(words[1]), int(words[2])
    vertices = np.array(words[4:4 + 3 * nv], float).reshape(-1, 3)
    k, faces = 4 + 3 * nv, []
    for _ in range(nf):
        d = int(words[k])
        face = [int(w) for w in words[k + 1:k + 1 + d]]
        faces += [[face[0], face[i], face[i + 1]] for i in range(1, d - 1)]
        k += 1 + d
    return vertices, np.array(faces, int)


def fmt(x, digits=4):
    return "-" if x is None else f"{x:.{digits}g}"


def picture(report_dir, name, title):
    files = {k: os.path.join(report_dir, f"{name}_{k}.off") for k in ("uv", "mesh", "surface")}
    if not all(os.path.exists(p) for p in files.values()):
        return None
    fig = plt.figure(figsize=(15, 4.8))
    uv, uv_faces = read_off(files["uv"])
    ax = fig.add_subplot(131)
    ax.triplot(uv[:, 0], uv[:, 1], uv_faces, linewidth=0.25)
    ax.set_aspect("equal")
    ax.set_title("mesh parameterization of the optimized triangulation", fontsize=9)
    for k, key in enumerate(("mesh", "surface")):
        v, f = read_off(files[key])
        ax = fig.add_subplot(132 + k, projection="3d")
        ax.plot_trisurf(v[:, 0], v[:, 1], v[:, 2], triangles=f, cmap="viridis",
                        linewidth=0.08 if key == "mesh" else 0,
                        edgecolor=(0, 0, 0, 0.35) if key == "mesh" else None, antialiased=True)
        ax.set_box_aspect(np.ptp(v, axis=0) + 1e-9 * np.ptp(v))
        ax.set_title("triangulation of the samples (after edge swaps)" if key == "mesh"
                     else "smooth surface (B-spline fit, sampled)", fontsize=9)
        ax.set_axis_off()
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = os.path.join(report_dir, f"{name}.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return os.path.basename(path)


def section(report_dir):
    """Markdown lines of the section (empty when no reconstruct run is there)."""
    runs = []
    for name, what in RUNS:
        path = os.path.join(report_dir, name + ".json")
        if os.path.exists(path):
            with open(path) as f:
                runs.append((name, what, json.load(f)))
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
             "(the scans, whose vertices are the samples). patch-01 is a CAD part with sharp 90 degree "
             "edges, which a smooth bicubic surface rounds off: its distances are about 1% of its "
             "size.", "",
             "| samples | n | swaps | mean curvature before → after | angle distortion (deg, "
             "mean) | flipped or degenerate uv triangles | rms / max distance samples → surface | "
             "rms / max distance surface → reference | bounding box diagonal | seconds |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name, what, r in runs:
        swaps = r["triangulation"]["edge_swaps"]
        mp = r["mesh_parameterization"]
        ref = r.get("reference", {}).get("surface_to_reference")
        lines.append(
            f"| {what} | {r['samples']} | {swaps.get('swaps', 0)} | "
            f"{fmt(swaps.get('cost_before'))} → {fmt(swaps.get('cost_after'))} | "
            f"{fmt(mp['mean_angle_distortion_deg'])} | {mp['flipped_triangles']} | "
            f"{fmt(r['rms_distance'])} / {fmt(r['max_distance'])} | "
            + (f"{fmt(ref['rms'])} / {fmt(ref['max'])}" if ref else "-")
            + f" | {fmt(r.get('bounding_box_diagonal'))} | {fmt(r['seconds']['total'], 3)} |")
    lines.append("")
    for name, what, r in runs:
        png = picture(report_dir, name, what)
        if png:
            lines += [f"![{what}]({png})", ""]
    return lines
