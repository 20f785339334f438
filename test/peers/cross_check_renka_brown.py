#!/usr/bin/env python3
"""Cross-check of the Renka-Brown accuracy harness: CT with exact gradients, ours (`ddt fit`)
against matplotlib's reduced HCT element (CubicTriInterpolator(kind='user')), an independent
implementation, on the same triangulation and the same gradients.

Node sets 2 and 5 of ACM TOMS Algorithm 792 (both have the unit square as bounding box, where
matplotlib's separate rescaling of x and y is a similarity, so both codes build the same spline)
and all of F1..F10 with their exact gradients. matplotlib's own Delaunay triangulation (Qhull) is
passed to ddt with --triangles, so the cocircular quadruples (set 2: nodes 23, 25, 27, 28; set
5: every cell) get the same diagonals. On the 33x33 grid (all inside the hull) we require:
- values: max |ddt - matplotlib| <= 1e-12 max(1, max |f|);
- the harness's three metrics (max error, mean error, SSE/SSM) equal to a relative 1e-6;
- the thin-plate energy in ddt's report equal to `cubic_energy` of matplotlib's interpolant (an
  independent quadrature of its Hessian) to a relative 1e-8.
A negative control then perturbs one gradient given to ddt by 1e-3 and requires the value and
energy checks to notice, so the test can fail.

usage: cross_check_renka_brown.py DDT_EXE WORK_DIR
exit 0: agreement; 1: disagreement; 77: matplotlib or SciPy missing (ctest SKIP_RETURN_CODE)."""
import json
import os
from pathlib import Path
import subprocess
import sys

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmark" / "studies"))
try:
    import numpy as np
    import matplotlib.tri as mtri
    import renka_brown as rb  # needs SciPy (its convex hull)
    from accuracy_peers import cubic_energy
except ImportError as e:  # the peer is absent: say so, never fake a result
    print(f"skipped: {e}")
    sys.exit(77)

VALUE_TOLERANCE = 1e-12   # times max(1, max |f|)
METRIC_TOLERANCE = 1e-6   # relative
ENERGY_TOLERANCE = 1e-8   # relative


def counter_clockwise(points, triangles):
    """ddt wants counter-clockwise triangles."""
    t = triangles.copy()
    a, b, c = (points[t[:, k]] for k in range(3))
    cw = np.cross(b - a, c - a) < 0
    t[cw] = t[cw][:, ::-1]
    return t


def run_ddt(ddt, work, x, y, f, gradient, triangles, qx, qy):
    """Values of `ddt fit --triangles --query` at (qx, qy) and the energy of its report."""
    data, tris, query, out, report = (os.path.join(work, n) for n in (
        "data.csv", "triangles.txt", "query.csv", "query_out.csv", "report.json"))
    np.savetxt(data, np.c_[x, y, f, gradient[0], gradient[1]], delimiter=",",
               header="x,y,f,fx,fy", comments="", fmt="%.17g")
    np.savetxt(tris, triangles, fmt="%d")
    np.savetxt(query, np.c_[qx, qy], delimiter=",", header="x,y", comments="", fmt="%.17g")
    subprocess.run([ddt, "fit", "--input", data, "--triangles", tris, "--query", query,
                    "--query-out", out, "--report", report], check=True, stdout=subprocess.DEVNULL)
    with open(report) as r:
        energy = json.load(r)["energy"]
    return np.genfromtxt(out, delimiter=",", names=True)["s"], energy


def relative_difference(a, b):
    return abs(a - b) / max(abs(a), abs(b), np.finfo(float).tiny)


def compare(ddt, work, name, function, perturb=False):
    """One (set, function) case; returns ({check: passed}, line to print)."""
    x, y = rb.node_set(name)
    points = np.c_[x, y]
    f, gradient = function.value(x, y), np.array(function.gradient(x, y))
    gx, gy = rb.grid()
    qx, qy, inside = rb.evaluation_points(x, y, gx, gy)
    qx, qy = qx[inside], qy[inside]
    triangulation = mtri.Triangulation(x, y)
    ours_gradient = gradient.copy()
    if perturb:
        ours_gradient[0, len(x) // 2] += 1e-3
    s_ours, energy_ours = run_ddt(ddt, work, x, y, f, ours_gradient,
                                  counter_clockwise(points, triangulation.triangles), qx, qy)
    reduced_hct = mtri.CubicTriInterpolator(triangulation, f, kind="user", dz=tuple(gradient))
    s_peer = np.ma.filled(reduced_hct(qx, qy).astype(float), np.nan)
    energy_peer = cubic_energy(points, triangulation.triangles, lambda px, py: tuple(
        np.ma.filled(g.astype(float), np.nan) for g in reduced_hct.gradient(px, py)))

    value_difference = np.max(np.abs(s_ours - s_peer))  # NaN (a point not found) fails below
    f_true = function.value(qx, qy)
    ours, peer = rb.metrics(s_ours, f_true), rb.metrics(s_peer, f_true)
    metric_difference = max(relative_difference(ours[k], peer[k])
                            for k in ("max_error", "mean_error", "sse_ssm"))
    energy_difference = relative_difference(energy_ours, energy_peer)
    checks = {"grid inside": len(qx) == len(gx),  # sets 2 and 5: the hull is the unit square
              "values": value_difference <= VALUE_TOLERANCE * max(1.0, np.max(np.abs(f))),
              "metrics": metric_difference <= METRIC_TOLERANCE,
              "energy": energy_difference <= ENERGY_TOLERANCE}
    failed = [check for check, passed in checks.items() if not passed]
    line = (f"{name} {function.name:>3}: {len(qx)} points, max|ddt-mpl| {value_difference:.2e}, "
            f"max error {ours['max_error']:.6e}, mean error {ours['mean_error']:.6e}, "
            f"SSE/SSM {ours['sse_ssm']:.6e} (metrics rel. diff {metric_difference:.1e}), "
            f"energy {energy_ours:.10g} vs {energy_peer:.10g} (rel. diff {energy_difference:.1e})"
            f"  {'DISAGREE: ' + ', '.join(failed) if failed else 'ok'}")
    return checks, line


def main():
    ddt, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    all_passed = True
    for name in ("set2", "set5"):
        for function in rb.TEST_FUNCTIONS.values():
            checks, line = compare(ddt, work, name, function)
            print(line)
            all_passed &= all(checks.values())
    checks, line = compare(ddt, work, "set2", rb.TEST_FUNCTIONS["F1"], perturb=True)
    print("negative control (one gradient given to ddt off by 1e-3): " + line)
    detected = not checks["values"] and not checks["energy"]
    if not detected:
        print("the negative control was not detected by both the value and the energy check")
    return 0 if all_passed and detected else 1


if __name__ == "__main__":
    sys.exit(main())
