#!/usr/bin/env python3
"""Independent cross-check of the Clough-Tocher element: matplotlib's reduced HCT element
(CubicTriInterpolator(kind='user')), given the same triangulation and the same exact gradients,
must agree with `ddt fit --triangles` to round-off.

matplotlib first maps the data to the unit box, separately in x and in y; the reduced element
(linear *normal* derivatives) is not affine invariant, so the comparison is made on data whose
bounding box is a square, where that map is a similarity. (On other boxes the two elements differ
by design, about 1e-4 on Franke's data: a finding, not an error.)

usage: cross_check_matplotlib.py DDT_EXE DATA_CSV WORK_DIR
exit 0: agreement; 1: disagreement; 77: matplotlib missing (ctest SKIP_RETURN_CODE)."""
import os
import subprocess
import sys

try:
    import numpy as np
    import matplotlib.tri as mtri
except ImportError as e:  # the peer is absent: say so, never fake a result
    print(f"skipped: {e}")
    sys.exit(77)

ddt, data_csv, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
d = np.genfromtxt(data_csv, delimiter=",", names=True)
# square bounding box: scale y (and the y-derivative accordingly)
k = np.ptp(d["x"]) / np.ptp(d["y"])
x, y, f, fx, fy = d["x"], d["y"] * k, d["f"], d["fx"], d["fy"] / k
tri = mtri.Triangulation(x, y)  # matplotlib's own (Qhull) Delaunay triangulation, passed to ddt
inp, tris, grid = (os.path.join(work, n) for n in ("data.csv", "triangles.txt", "grid.csv"))
np.savetxt(inp, np.c_[x, y, f, fx, fy], delimiter=",", header="x,y,f,fx,fy", comments="",
           fmt="%.17g")
# ddt wants counter-clockwise triangles
T = tri.triangles.copy()
P = np.c_[x, y]
cw = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]) < 0
T[cw] = T[cw][:, ::-1]
np.savetxt(tris, T, fmt="%d")
subprocess.run([ddt, "fit", "--input", inp, "--triangles", tris, "--grid", "80", "--grid-out",
                grid, "--report", os.path.join(work, "report.json")], check=True)
g = np.genfromtxt(grid, delimiter=",", names=True)
s = mtri.CubicTriInterpolator(tri, f, kind="user", dz=(fx, fy))(g["x"], g["y"])
inside = ~np.isnan(g["s"]) & ~np.ma.getmaskarray(s)
if inside.sum() < 1000:
    print(f"too few grid points compared: {inside.sum()}")
    sys.exit(1)
diff = np.max(np.abs(np.ma.getdata(s)[inside] - g["s"][inside]))
scale = max(1.0, np.max(np.abs(f)))
print(f"{inside.sum()} grid points, max |ddt - matplotlib| = {diff:.3e}")
sys.exit(0 if diff <= 1e-12 * scale else 1)
