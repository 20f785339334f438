"""The bridging part of reconstruct_study.py (issue 15): does the triangulation of the samples
follow the surface where parts of it come close in space or bend sharply?

Cases: two steep peaks side by side (their flanks face each other across a narrow valley), a thin
fold (a sheet bent back on itself, the arms `gap` apart), three faces of a box meeting at a
corner (two creases and a cone point), two separate pieces (a dome and a wavy square a third of
the dome's radius apart: `ddt reconstruct` reconstructs each on its own), and the vertices of the
bundled scans (their own meshes as the truth). For `ddt reconstruct` (defaults) and CGAL's
advancing-front reconstruction of the same samples (reconstruct_advancing_front.cpp, CGAL's
defaults) it counts the bridging triangles: those whose centroid is more than 1% of the
bounding-box diagonal off the true surface.

Distances to the true surface are distances to a lattice on each of its triangles (fine meshes
of the analytic surfaces), of spacing at most 0.1% of the diagonal: they overestimate the exact
distance by less than that spacing.
"""
import math
import os
import subprocess
import time

import numpy as np
from scipy.spatial import cKDTree

BRIDGE_FRACTION = 0.01  # of the bounding-box diagonal
LATTICE_FRACTION = 0.001


# --- the cases: samples and a fine triangle mesh of the true surface -----------------------------

def peaks_height(x, y, width=0.12, height=1.2, half_gap=0.17):
    return height * (np.exp(-((x - half_gap) ** 2 + y ** 2) / width ** 2) +
                     np.exp(-((x + half_gap) ** 2 + y ** 2) / width ** 2))


def peaks_samples(n, rng):
    """Uniform on the surface (rejection by the area element): uniform parameters would leave
    the steep flanks (slope up to 8.6) so sparse that they look like holes."""
    chunks, have, bound = [], 0, 12.0
    while have < n:
        m = 20 * n
        r, a = np.sqrt(rng.random(m)), 2 * math.pi * rng.random(m)
        x, y = r * np.cos(a), r * np.sin(a)
        e = 1e-6
        gx = (peaks_height(x + e, y) - peaks_height(x - e, y)) / (2 * e)
        gy = (peaks_height(x, y + e) - peaks_height(x, y - e)) / (2 * e)
        keep = rng.random(m) * bound < np.sqrt(1 + gx ** 2 + gy ** 2)
        chunks.append(np.c_[x[keep], y[keep], peaks_height(x[keep], y[keep])])
        have += int(keep.sum())
    return np.vstack(chunks)[:n]


def grid_mesh(f, s, t):
    """The triangles of the parameter grid s x t (1-D arrays) mapped by f(S, T) -> (m, 3)."""
    S, T = np.meshgrid(s, t, indexing="ij")
    p = f(S.ravel(), T.ravel())
    i, j = np.meshgrid(np.arange(len(s) - 1), np.arange(len(t) - 1), indexing="ij")
    a = (i * len(t) + j).ravel()
    b, c, d = a + len(t), a + len(t) + 1, a + 1
    return p, np.r_[np.c_[a, b, c], np.c_[a, c, d]]


def peaks_truth():
    u = np.linspace(0, 1, 301)
    disk = lambda r, a: np.c_[r * np.cos(a), r * np.sin(a), peaks_height(r * np.cos(a),
                                                                          r * np.sin(a))]
    return grid_mesh(disk, u, 2 * math.pi * np.linspace(0, 1, 1201))


def fold_point(s, t, gap):
    """(s, t) in [0, 1]^2 -> a U-shaped sheet: two arms of length 1, `gap` apart, joined by a
    half cylinder."""
    radius = gap / 2
    u = s * (2 + math.pi * radius)
    y, z = np.full_like(u, -radius), 1 - u
    far = u > 1 + math.pi * radius
    y[far], z[far] = radius, u[far] - 1 - math.pi * radius
    bend = (u >= 1) & ~far
    angle = (u[bend] - 1) / radius
    y[bend], z[bend] = -radius * np.cos(angle), -radius * np.sin(angle)
    return np.c_[t, y, z]


def fold_truth(gap):
    return grid_mesh(lambda s, t: fold_point(s, t, gap), np.linspace(0, 1, 2001),
                     np.linspace(0, 1, 101))


def corner_samples(n, rng):
    face, a, b = rng.integers(0, 3, n), rng.random(n), rng.random(n)
    p = np.zeros((n, 3))
    for k in range(3):
        on = face == k
        p[on, (k + 1) % 3], p[on, (k + 2) % 3] = a[on], b[on]
    return p


def corner_truth():
    points, faces = [], []
    for k in range(3):
        def square(s, t, k=k):
            q = np.zeros((len(s), 3))
            q[:, (k + 1) % 3], q[:, (k + 2) % 3] = s, t
            return q
        p, f = grid_mesh(square, np.linspace(0, 1, 3), np.linspace(0, 1, 3))
        faces.append(f + sum(len(x) for x in points))
        points.append(p)
    return np.vstack(points), np.vstack(faces)


def dome(s, t):
    """The unit disk (polar parameters) -> a dome of height 0.3."""
    x, y = s * np.cos(t), s * np.sin(t)
    return np.c_[x, y, 0.3 * (1 - x ** 2 - y ** 2)]


def wavy_square(s, t, gap=1 / 3):
    """[0, 1]^2 -> a wavy square `gap` beyond the dome's rim along x."""
    return np.c_[1 + gap + s, t - 0.5, 0.1 * np.sin(2 * math.pi * s) * np.cos(math.pi * t)]


def pieces_samples(n, rng):
    """Uniform random parameters, the pieces' shares by their plane areas (pi and 1)."""
    on_dome = int(round(n * math.pi / (math.pi + 1)))
    r, a = np.sqrt(rng.random(on_dome)), 2 * math.pi * rng.random(on_dome)
    square = wavy_square(rng.random(n - on_dome), rng.random(n - on_dome))
    samples = np.vstack([dome(r, a), square])
    return samples[rng.permutation(n)]  # interleaved, as a scanner's file may be


def pieces_truth():
    u = np.linspace(0, 1, 301)
    first = grid_mesh(dome, u, 2 * math.pi * np.linspace(0, 1, 1201))
    second = grid_mesh(wavy_square, u, u)
    return np.vstack([first[0], second[0]]), np.vstack([first[1], second[1] + len(first[0])])


def read_off(path):
    with open(path) as f:
        words = [w for line in f if not line.startswith("#") for w in line.split()]
    nv, nf = int(words[1]), int(words[2])
    points = np.array(words[4:4 + 3 * nv], float).reshape(-1, 3)
    faces = np.array(words[4 + 3 * nv:4 + 3 * nv + 4 * nf], int).reshape(-1, 4)
    assert (faces[:, 0] == 3).all(), path + ": not a triangle mesh"
    return points, faces[:, 1:]


def cases(data_dir, rng, quick):
    """(name, samples, (truth points, truth triangles)) of every case."""
    n = 1500 if quick else 4000
    out = [("two peaks, %d" % n, peaks_samples(n, rng), peaks_truth()),
           ("box corner, %d" % (n // 2), corner_samples(n // 2, rng), corner_truth())]
    for samples, gap in ((n, 0.06), (3 * n, 0.06)):
        s, t = rng.random(samples), rng.random(samples)
        out.append(("fold gap %g, %d" % (gap, samples), fold_point(s, t, gap), fold_truth(gap)))
    # after the folds, so that the earlier cases keep their samples
    out.append(("two pieces, %d" % n, pieces_samples(n, rng), pieces_truth()))
    for scan in ("nefertiti", "patch-01", "mushroom"):
        path = os.path.join(data_dir, scan + ".off")
        if os.path.exists(path):
            points, faces = read_off(path)
            out.append((scan, points, (points, faces)))
    return out


# --- distances -------------------------------------------------------------------------------

def lattice(points, faces, spacing):
    """Points on every triangle, a barycentric lattice whose edges are at most `spacing`."""
    a, b, c = points[faces[:, 0]], points[faces[:, 1]], points[faces[:, 2]]
    longest = np.max([np.linalg.norm(b - a, axis=1), np.linalg.norm(c - b, axis=1),
                      np.linalg.norm(a - c, axis=1)], axis=0)
    levels = np.maximum(1, np.ceil(longest / spacing)).astype(int)
    out = [points]
    for k in np.unique(levels):
        on = levels == k
        i, j = np.meshgrid(np.arange(k + 1), np.arange(k + 1), indexing="ij")
        keep = (i + j) <= k
        wi, wj = i[keep] / k, j[keep] / k
        base, u, v = a[on][:, None, :], (b - a)[on][:, None, :], (c - a)[on][:, None, :]
        out.append((base + wi[None, :, None] * u + wj[None, :, None] * v).reshape(-1, 3))
    return np.vstack(out)


class Truth:
    def __init__(self, mesh, diagonal):
        self.diagonal = diagonal
        self.tree = cKDTree(lattice(mesh[0], mesh[1], LATTICE_FRACTION * diagonal))

    def relative_distances(self, points):
        return self.tree.query(points)[0] / self.diagonal


# --- the two reconstructions -----------------------------------------------------------------

def advancing_front_binary(scratch):
    source = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                          "reconstruct_advancing_front.cpp")
    binary = os.path.join(scratch, "reconstruct_advancing_front")
    if not os.path.exists(binary) or os.path.getmtime(binary) < os.path.getmtime(source):
        subprocess.run(["g++", "-O2", "-DNDEBUG", "-std=c++17", "-frounding-math", source,
                        "-lgmp", "-lmpfr", "-o", binary], check=True)
    return binary


def triangulation_measures(points, faces, truth):
    """Bridges, largest centroid offset (% of the diagonal), whether every sample is a vertex."""
    if len(faces) == 0:
        return 0, 0, None, False
    offsets = truth.relative_distances(points[faces].mean(axis=1))
    used = np.zeros(len(points), bool)
    used[faces.ravel()] = True
    return (len(faces), int((offsets > BRIDGE_FRACTION).sum()), 100 * offsets.max(),
            bool(used.all()))


def run_ours(ddt, scratch, name, samples, truth, run_reconstruct):
    start = time.monotonic()
    report, error = run_reconstruct(ddt, scratch, name, samples, [])
    seconds = time.monotonic() - start
    if report is None:
        return ["ddt reconstruct"] + [None] * 8 + [round(seconds, 3), error.splitlines()[0]]
    points, faces = read_off(os.path.join(scratch, name + "_mesh.off"))
    triangles, bridges, worst, all_used = triangulation_measures(points, faces, truth)
    surface = truth.relative_distances(read_off(report["surface_file"])[0])
    parts = report.get("component_reports", [report])  # one report per piece, or the run's
    return ["ddt reconstruct", triangles, bridges, worst, report["disk"], all_used,
            sum(part["mesh_parameterization"]["flipped_triangles"] for part in parts),
            100 * math.sqrt((surface ** 2).mean()), 100 * surface.max(), round(seconds, 3), ""]


def run_advancing_front(binary, scratch, name, samples, truth, write_xyz, is_disk):
    cloud, mesh = os.path.join(scratch, name + ".xyz"), os.path.join(scratch, name + "_afsr.off")
    write_xyz(cloud, samples)
    start = time.monotonic()
    done = subprocess.run([binary, cloud, mesh], capture_output=True, text=True)
    seconds = time.monotonic() - start
    if done.returncode != 0:
        return ["CGAL advancing front"] + [None] * 8 + [round(seconds, 3), done.stderr.strip()]
    points, faces = read_off(mesh)
    triangles, bridges, worst, all_used = triangulation_measures(points, faces, truth)
    disk = is_disk(len(points), [tuple(f) for f in faces]) if all_used else False
    return ["CGAL advancing front", triangles, bridges, worst, disk, all_used, None, None, None,
            round(seconds, 3), ""]


HEADER = ["case", "method", "triangles", "bridging triangles", "max centroid offset (% diag)",
          "disk", "every sample a vertex", "flipped uv triangles", "surface RMS off truth (% diag)",
          "surface max off truth (% diag)", "seconds", "failure"]


def bridging_rows(ddt, data_dir, scratch, quick, helpers):
    """The table's rows; `helpers` = (run_reconstruct, write_xyz, is_disk) of the study."""
    run_reconstruct, write_xyz, is_disk = helpers
    binary = advancing_front_binary(scratch)
    rows = []
    for k, (name, samples, mesh) in enumerate(cases(data_dir, np.random.default_rng(20261225),
                                                     quick)):
        diagonal = float(np.linalg.norm(samples.max(axis=0) - samples.min(axis=0)))
        truth = Truth(mesh, diagonal)
        tag = "bridging_%d" % k
        rows.append([name] + run_ours(ddt, scratch, tag, samples, truth, run_reconstruct))
        rows.append([name] + run_advancing_front(binary, scratch, tag, samples, truth, write_xyz,
                                                 is_disk))
    return rows
