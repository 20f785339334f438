#!/usr/bin/env python3
"""Study of `ddt reconstruct` (Hormann's pipeline) on synthetic surfaces with known ground truth.

For a saddle, a hemisphere cap, a Wigley-type hull and a wavy height field, sampled irregularly
(uniform random parameters) with and without noise at growing densities, it runs

    ddt reconstruct --input cloud.xyz --reference truth.off --report r.json --mesh-out m.off

and tabulates: whether the triangulation of the samples is a disk with every sample a vertex, the
distances of the samples to the smooth surface, the distance of the smooth surface to the true
surface (a fine mesh of it), and the observed convergence rate of that distance with the sample
spacing h ~ n^(-1/2). Its performance part times every stage at 10^4, 10^5 and 10^6 samples
(peak memory too). Its bridging part (reconstruct_bridging.py) counts the triangles that leave
the surface where parts of it come close in space or bend sharply, ours against CGAL's
advancing-front reconstruction of the same samples. Writes Markdown, CSV and PNG files under
--out (default benchmark/results).

Usage: reconstruct_study.py --ddt build/bin/ddt [--quick] [--out DIR]
                            [--part convergence|performance|bridging]
       reconstruct_study.py --write-cloud SURFACE|pieces N FILE.xyz
"""
import argparse
import csv
import datetime
import json
import math
import os
import platform
import subprocess
import sys

import numpy as np


# --- the surfaces: (s, t) in a parameter domain -> R^3 ----------------------------------------

def saddle(s, t):  # unit disk
    return np.stack([s, t, 0.5 * (s * s - t * t)], axis=-1)


def cap(s, t):  # unit disk -> the sphere of radius 1 above polar angle 60 degrees
    r = np.sqrt(s * s + t * t) * math.sin(math.radians(60))
    phi = np.arctan2(t, s)
    return np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(1 - r * r)], axis=-1)


def wigley(s, t):  # [0,1]^2 -> one side of a Wigley hull, length 2, beam 0.4, draft 0.25
    x = 2 * s - 1
    z = -0.25 * t
    y = 0.2 * (1 - x * x) * (1 - (z / 0.25) ** 2) + 0.02  # keep it a graph over the centre plane
    return np.stack([x, y, z], axis=-1)


def wavy(s, t):  # [0,1]^2 -> a wavy height field
    return np.stack([s, t, 0.1 * np.sin(3 * math.pi * s) * np.cos(2 * math.pi * t)], axis=-1)


def saddle_error(p):
    return p[:, 2] - 0.5 * (p[:, 0] ** 2 - p[:, 1] ** 2)


def cap_error(p):
    return np.linalg.norm(p, axis=1) - 1


def wigley_error(p):
    x, z = p[:, 0], p[:, 2]
    return p[:, 1] - (0.2 * (1 - x * x) * (1 - (z / 0.25) ** 2) + 0.02)


def wavy_error(p):
    return p[:, 2] - 0.1 * np.sin(3 * math.pi * p[:, 0]) * np.cos(2 * math.pi * p[:, 1])


# Analytic error of a point: its offset from the true surface along the graph direction (the
# radial distance for the cap), an upper bound of the distance that does not depend on a mesh.
ERRORS = {"saddle": saddle_error, "cap": cap_error, "wigley": wigley_error, "wavy": wavy_error}

SURFACES = {
    "saddle": (saddle, "disk"),
    "cap": (cap, "disk"),
    "wigley": (wigley, "square"),
    "wavy": (wavy, "square"),
}


def sample_parameters(domain, n, rng):
    if domain == "square":
        return rng.random(n), rng.random(n)
    r = np.sqrt(rng.random(n))
    a = 2 * math.pi * rng.random(n)
    return r * np.cos(a), r * np.sin(a)


def write_xyz(path, points):
    np.savetxt(path, points, fmt="%.17g")


def write_truth(path, surface, domain, m=201):
    """A fine triangle mesh of the true surface (m x m grid, the disk by a polar grid)."""
    f, _ = SURFACES[surface]
    u = np.linspace(0, 1, m)
    if domain == "square":
        s, t = np.meshgrid(u, u, indexing="ij")
    else:
        r, a = np.meshgrid(u, np.linspace(0, 2 * math.pi, m), indexing="ij")
        s, t = r * np.cos(a), r * np.sin(a)
    p = f(s.ravel(), t.ravel())
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(p), 2 * (m - 1) ** 2))
        for q in p:
            out.write("%.17g %.17g %.17g\n" % tuple(q))
        for i in range(m - 1):
            for j in range(m - 1):
                a, b, c, d = i * m + j, (i + 1) * m + j, (i + 1) * m + j + 1, i * m + j + 1
                out.write("3 %d %d %d\n3 %d %d %d\n" % (a, b, c, a, c, d))


def read_off_faces(path):
    with open(path) as f:
        words = [w for line in f if not line.startswith("#") for w in line.split()]
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    k = 4 + 3 * nv
    faces = []
    for _ in range(nf):
        d = int(words[k])
        faces.append(tuple(int(w) for w in words[k + 1:k + 1 + d]))
        k += 1 + d
    return nv, faces


def read_off_vertices(path):
    with open(path) as f:
        words = [w for line in f if not line.startswith("#") for w in line.split()]
    nv = int(words[1])
    return np.array(words[4:4 + 3 * nv], float).reshape(-1, 3)


def is_disk(nv, faces):
    """Euler characteristic 1, one border cycle, one component, every vertex used."""
    edges = {}
    for f in faces:
        for i in range(len(f)):
            e = tuple(sorted((f[i], f[(i + 1) % len(f)])))
            edges[e] = edges.get(e, 0) + 1
    if any(c > 2 for c in edges.values()):
        return False
    border = [e for e, c in edges.items() if c == 1]
    used = {v for f in faces for v in f}
    # one border cycle: every border vertex has two border edges and they connect
    adjacency = {}
    for a, b in border:
        adjacency.setdefault(a, []).append(b)
        adjacency.setdefault(b, []).append(a)
    if not border or any(len(x) != 2 for x in adjacency.values()):
        return False
    start = border[0][0]
    seen, prev, cur = {start}, None, start
    while True:
        nxt = [x for x in adjacency[cur] if x != prev][0]
        if nxt == start:
            break
        seen.add(nxt)
        prev, cur = cur, nxt
    return (len(used) == nv and nv - len(edges) + len(faces) == 1 and
            len(seen) == len(adjacency))


def face_components(faces):
    """The faces grouped by the connected components of the mesh (sharing a vertex)."""
    parent = {}

    def root(v):
        while parent.setdefault(v, v) != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v
    for f in faces:
        for v in f[1:]:
            parent[root(v)] = root(f[0])
    groups = {}
    for f in faces:
        groups.setdefault(root(f[0]), []).append(f)
    return list(groups.values())


def every_piece_a_disk(nv, faces, pieces):
    """Whether the mesh has `pieces` components, each a disk, and uses every vertex."""
    groups = face_components(faces)
    used = {v for f in faces for v in f}
    return (len(groups) == pieces and len(used) == nv and
            all(is_disk(len({v for f in g for v in f}), g) for g in groups))


def run_reconstruct(ddt, folder, name, points, extra, reference=None):
    cloud = os.path.join(folder, name + ".xyz")
    write_xyz(cloud, points)
    report = os.path.join(folder, name + ".json")
    mesh = os.path.join(folder, name + "_mesh.off")
    surface = os.path.join(folder, name + "_surface.off")
    command = [ddt, "reconstruct", "--input", cloud, "--report", report, "--mesh-out", mesh,
               "--surface-out", surface, "--quiet"] + extra
    if reference:
        command += ["--reference", reference]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        # the message names the input file: say where it is inside the scratch folder only, so
        # that the committed tables hold no path of a particular machine
        return None, done.stderr.strip().replace(folder + os.sep, "")
    with open(report) as f:
        r = json.load(f)
    nv, faces = read_off_faces(mesh)
    pieces = r.get("components", 1)
    r["disk"] = is_disk(nv, faces) if pieces == 1 else every_piece_a_disk(nv, faces, pieces)
    r["all_samples_vertices"] = nv == len(points)
    r["surface_file"] = surface
    return r, ""


def fmt(x, digits=3):
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "NO"
    if isinstance(x, (int, str)):
        return str(x)
    return "%.*g" % (digits, x)


def write_table(base, header, rows, title, notes):
    with open(base + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    with open(base + ".md", "w") as f:
        f.write("# " + title + "\n\n" + notes + "\n\n")
        f.write("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n")
        for row in rows:
            f.write("| " + " | ".join(fmt(x) for x in row) + " |\n")


def convergence(args, out, scratch, machine):
    sizes = [400, 1600] if args.quick else [500, 2000, 8000, 32000]
    noises = [0.0] if args.quick else [0.0, 0.002]
    rng = np.random.default_rng(20261212)
    header = ["surface", "noise", "samples", "disk", "all samples vertices", "swaps",
              "angle distortion (deg)", "rms sample distance", "max sample distance",
              "rms distance to truth mesh", "rms analytic error", "max analytic error",
              "seconds"]
    rows, series, failures = [], {}, []
    for surface, (f, domain) in SURFACES.items():
        truth = os.path.join(scratch, surface + "_truth.off")
        write_truth(truth, surface, domain)
        for noise in noises:
            for n in sizes:
                s, t = sample_parameters(domain, n, rng)
                p = f(s, t)
                if noise > 0:
                    p = p + noise * rng.standard_normal(p.shape)
                name = "%s_%g_%d" % (surface, noise, n)
                r, error = run_reconstruct(args.ddt, scratch, name, p, [], truth)
                if r is None:
                    failures.append((surface, noise, n, error))
                    rows.append([surface, noise, n] + [None] * (len(header) - 3))
                    continue
                ref = r["reference"]["surface_to_reference"]
                vertices = read_off_vertices(r["surface_file"])
                error = np.abs(ERRORS[surface](vertices))
                rms_error = float(np.sqrt(np.mean(error ** 2)))
                rows.append([surface, noise, n, r["disk"], r["all_samples_vertices"],
                             r["triangulation"]["edge_swaps"]["swaps"],
                             r["mesh_parameterization"]["mean_angle_distortion_deg"],
                             r["rms_distance"], r["max_distance"], ref["rms"], rms_error,
                             float(error.max()), r["seconds"]["total"]])
                series.setdefault((surface, noise), []).append((n, rms_error))
    rates = []
    for (surface, noise), pts in series.items():
        if len(pts) >= 2:
            n = np.array([a for a, _ in pts], float)
            e = np.array([b for _, b in pts], float)
            slope = np.polyfit(np.log(n), np.log(e), 1)[0]
            # error ~ h^p with h ~ n^(-1/2): p = -2 * slope
            rates.append([surface, noise, len(pts), -2 * slope])
    notes = ("`ddt reconstruct` with its defaults on irregular samples (uniform random "
             "parameters) of each surface, noise: uniform Gaussian of that standard deviation on "
             "every coordinate. 'distance to truth mesh': from the vertices of the sampled smooth "
             "surface (65 x 65) to a 201 x 201 grid mesh of the exact surface (limited by that "
             "mesh's own error, about 1e-5 to 1e-4); 'analytic error': the offset of those "
             "vertices from the exact surface along its graph direction (radially for the cap). "
             "Run %s on %s." % (machine["date"], machine["machine"]))
    failed = "".join("\n- %s, noise %g, %d samples: `%s`" % f for f in failures)
    write_table(os.path.join(out, "reconstruct_convergence"), header, rows,
                "Reconstruction of synthetic surfaces",
                notes + ("\n\nRuns that failed (exit status 2):" + failed if failed else ""))
    write_table(os.path.join(out, "reconstruct_rates"),
                ["surface", "noise", "densities", "observed order p (error ~ h^p)"], rates,
                "Observed convergence order of the smooth surface to the truth",
                "Least-squares slope of log(rms analytic error) against log(h), "
                "h = n^(-1/2). " + notes)
    plot_convergence(series, os.path.join(out, "reconstruct_convergence.png"))
    return failures


def plot_convergence(series, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for (surface, noise), pts in sorted(series.items()):
        n = [a for a, _ in pts]
        e = [b for _, b in pts]
        ax.loglog(n, e, "o-" if noise == 0 else "s--",
                  label="%s%s" % (surface, "" if noise == 0 else ", noise %g" % noise))
    ax.set_xlabel("samples n")
    ax.set_ylabel("rms analytic error of the smooth surface")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def performance(args, out, scratch, machine):
    sizes = [10000] if args.quick else [10000, 100000, 1000000]
    rng = np.random.default_rng(7)
    stages = ["read", "components", "denoising", "meshless parameterization", "triangulation",
              "edge swaps", "mesh parameterization", "remeshing", "smooth surface", "distances"]
    header = ["samples"] + ["%s (s)" % s for s in stages] + ["total (s)", "peak memory (MB)"]
    rows, failures = [], []
    for n in sizes:
        s, t = sample_parameters("square", n, rng)
        r, error = run_reconstruct(args.ddt, scratch, "perf_%d" % n, wavy(s, t), [])
        if r is None:
            failures.append(("wavy", 0, n, error))
            continue
        sec = r["seconds"]
        mem = r["peak_memory_mb"]
        rows.append([n] + [sec.get(x) for x in stages] + [sec["total"], max(mem.values())])
    notes = ("Wavy height field, uniform random samples, `ddt reconstruct` defaults. Times of "
             "one run per size (wall clock, seconds); peak resident memory of the process. "
             "Run %s on %s." % (machine["date"], machine["machine"]))
    write_table(os.path.join(out, "reconstruct_performance"), header, rows,
                "Reconstruction: time per stage", notes)
    if len(rows) >= 2:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.2))
        n = [r[0] for r in rows]
        for k, stage in enumerate(stages):
            ax.loglog(n, [max(r[1 + k], 1e-4) for r in rows], "o-", label=stage)
        ax.loglog(n, [r[-2] for r in rows], "k^-", label="total")
        ax.set_xlabel("samples n")
        ax.set_ylabel("seconds")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "reconstruct_performance.png"), dpi=120)
        plt.close(fig)
    return failures


def bridging(args, out, scratch, machine):
    # imported here: other studies load this file by path, without its folder on sys.path
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, here)
    import reconstruct_bridging
    data_dir = os.path.join(here, "..", "data")
    rows = reconstruct_bridging.bridging_rows(args.ddt, data_dir, scratch, args.quick,
                                              (run_reconstruct, write_xyz, is_disk))
    notes = (reconstruct_bridging.__doc__.split("\n\n", 1)[1].strip() + "\n\n"
             "Bridging triangles: centroid more than %g%% of the diagonal off the true surface. "
             "Disk: the triangulation is a topological disk (for the two pieces: two components, "
             "each a disk). "
             "`ddt reconstruct` with its defaults (its triangulation of the samples; the smooth "
             "surface's vertices against the truth); CGAL 5.5's "
             "`advancing_front_surface_reconstruction()` with its defaults. Run %s on %s."
             % (100 * reconstruct_bridging.BRIDGE_FRACTION, machine["date"], machine["machine"]))
    write_table(os.path.join(out, "reconstruct_bridging"), reconstruct_bridging.HEADER, rows,
                "Reconstruction: triangles that bridge between parts of the surface", notes)
    return []


def write_pieces_cloud(n, path):
    """The bridging study's two separate pieces (a dome and a wavy square, samples interleaved)
    and their true surfaces, as --write-cloud writes a surface."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import reconstruct_bridging
    write_xyz(path, reconstruct_bridging.pieces_samples(n, np.random.default_rng(1)))
    points, faces = reconstruct_bridging.pieces_truth()
    with open(os.path.splitext(path)[0] + "_truth.off", "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        out.writelines("%.17g %.17g %.17g\n" % tuple(q) for q in points)
        out.writelines("3 %d %d %d\n" % tuple(f) for f in faces)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ddt", help="the ddt executable (needed unless --write-cloud)")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results"))
    parser.add_argument("--quick", action="store_true", help="small sizes (a smoke test)")
    parser.add_argument("--part", choices=("convergence", "performance", "bridging"),
                        help="run only this part")
    parser.add_argument("--write-cloud", nargs=3, metavar=("SURFACE", "N", "FILE"),
                        help="only write N irregular samples of SURFACE (%s, or pieces: the "
                             "bridging study's two separate pieces) to FILE.xyz and its true "
                             "surface to FILE_truth.off" % ", ".join(SURFACES))
    args = parser.parse_args()
    if args.write_cloud and args.write_cloud[0] == "pieces":
        write_pieces_cloud(int(args.write_cloud[1]), args.write_cloud[2])
        return 0
    if args.write_cloud:
        surface, n, path = args.write_cloud
        f, domain = SURFACES[surface]
        s, t = sample_parameters(domain, int(n), np.random.default_rng(1))
        write_xyz(path, f(s, t))
        write_truth(os.path.splitext(path)[0] + "_truth.off", surface, domain)
        return 0
    if not args.ddt:
        parser.error("--ddt is required")
    out = os.path.join(args.out, "quick") if args.quick else args.out
    scratch = os.path.join(args.out, "tmp", "reconstruct_quick" if args.quick else "reconstruct")
    os.makedirs(out, exist_ok=True)
    os.makedirs(scratch, exist_ok=True)
    machine = {"date": datetime.date.today().isoformat(),
               "machine": "%s, %d cores, %s" % (platform.processor() or platform.machine(),
                                                os.cpu_count(), platform.platform())}
    failures = []
    for name, part in (("convergence", convergence), ("performance", performance),
                       ("bridging", bridging)):
        if args.part in (None, name):
            failures += part(args, out, scratch, machine)
    for surface, noise, n, error in failures:
        print("FAILED: %s noise %g n %d: %s" % (surface, noise, n, error), file=sys.stderr)
    print("tables and figures in", out)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
