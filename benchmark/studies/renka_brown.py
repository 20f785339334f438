"""The accuracy harness of ACM TOMS Algorithm 792 (Renka & Brown 1999), shared by every method.

What it provides (nothing is measured here; the studies call these):
- the ten test functions F1..F10 with exact gradients derived by hand (`TEST_FUNCTIONS`);
- the node sets: "set1" (Franke's 100 nodes), "set2" (Franke's 33), "set5" (the 9x9 grid), read
  from benchmark/data/renka_brown_nodes.csv in file order, and "random1000", "random10000"
  (uniform in [0,1]^2, numpy default_rng(RANDOM_SEED); random1000 is the first 1000 points of
  random10000);
- the 33x33 evaluation grid (i/32, j/32);
- the one extrapolation rule used for every method (`EXTRAPOLATION_RULE`, `evaluation_points`);
- the metrics max |s - f|, mean |s - f| and SSE/SSM (`metrics`).

`python3 renka_brown.py` runs a self-check: the gradients against 4th-order central differences,
and the extrapolation rule on every node set.
"""
from collections import namedtuple
from pathlib import Path

import numpy as np
from scipy.spatial import ConvexHull

from exact_orientation import inside_convex_polygon

NODES_CSV = Path(__file__).resolve().parents[1] / "data" / "renka_brown_nodes.csv"
RANDOM_SEED = 792  # the algorithm's number; documented in the tables
GRID_SIZE = 33
INWARD_STEP = 1e-9  # times the bounding-box diagonal of the nodes
HULL_BAND_WIDTH = 0.1  # times the bounding-box diagonal of the nodes
EXTRAPOLATION_RULE = (
    "a grid point outside the closed convex hull of the nodes takes the value at its nearest "
    "point on the hull boundary, moved inward by 1e-9 x the bounding-box diagonal toward the "
    "hull's centroid (constant extension along the nearest-point map); the same for every method")

TestFunction = namedtuple("TestFunction", "name description value gradient")


def _squared_radius(x, y):
    return (x - 0.5) ** 2 + (y - 0.5) ** 2


# F1 Franke's exponential: four Gaussian terms a, b, c, d.
def _franke_terms(x, y):
    a = 0.75 * np.exp(-((9 * x - 2) ** 2 + (9 * y - 2) ** 2) / 4)
    b = 0.75 * np.exp(-(9 * x + 1) ** 2 / 49 - (9 * y + 1) / 10)
    c = 0.5 * np.exp(-((9 * x - 7) ** 2 + (9 * y - 3) ** 2) / 4)
    d = -0.2 * np.exp(-(9 * x - 4) ** 2 - (9 * y - 7) ** 2)
    return a, b, c, d


def f1(x, y):
    return sum(_franke_terms(x, y))


def f1_gradient(x, y):
    a, b, c, d = _franke_terms(x, y)
    fx = -4.5 * (9 * x - 2) * a - 18 / 49 * (9 * x + 1) * b - 4.5 * (9 * x - 7) * c \
        - 18 * (9 * x - 4) * d
    fy = -4.5 * (9 * y - 2) * a - 0.9 * b - 4.5 * (9 * y - 3) * c - 18 * (9 * y - 7) * d
    return fx, fy


# F2 cliff
def f2(x, y):
    return (np.tanh(9 * (y - x)) + 1) / 9


def f2_gradient(x, y):
    sech2 = 1 - np.tanh(9 * (y - x)) ** 2
    return -sech2, sech2


# F3 saddle: numerator N(y) over denominator D(x)
def f3(x, y):
    return (1.25 + np.cos(5.4 * y)) / (6 + 6 * (3 * x - 1) ** 2)


def f3_gradient(x, y):
    numerator, denominator = 1.25 + np.cos(5.4 * y), 6 + 6 * (3 * x - 1) ** 2
    return (-36 * (3 * x - 1) * numerator / denominator ** 2,
            -5.4 * np.sin(5.4 * y) / denominator)


def _gaussian_peak(rate):
    def value(x, y):
        return np.exp(-rate * _squared_radius(x, y)) / 3

    def gradient(x, y):
        v = value(x, y)
        return -2 * rate * (x - 0.5) * v, -2 * rate * (y - 0.5) * v
    return value, gradient


f4, f4_gradient = _gaussian_peak(5.0625)  # F4 gentle
f5, f5_gradient = _gaussian_peak(20.25)   # F5 steep


# F6 sphere
def f6(x, y):
    return np.sqrt(64 - 81 * _squared_radius(x, y)) / 9 - 0.5


def f6_gradient(x, y):
    root = np.sqrt(64 - 81 * _squared_radius(x, y))
    return -9 * (x - 0.5) / root, -9 * (y - 0.5) / root


# F7 trig
def f7(x, y):
    return 2 * np.cos(10 * x) * np.sin(10 * y) + np.sin(10 * x * y)


def f7_gradient(x, y):
    cross = 10 * np.cos(10 * x * y)
    return (-20 * np.sin(10 * x) * np.sin(10 * y) + y * cross,
            20 * np.cos(10 * x) * np.cos(10 * y) + x * cross)


# F8 synergistic Gaussian: T3(x) + 0.75 T4(y) (1 + T3(x))
def _f8_factors(x, y):
    return np.exp(-(5 - 10 * x) ** 2 / 2), np.exp(-(5 - 10 * y) ** 2 / 2)


def f8(x, y):
    t3, t4 = _f8_factors(x, y)
    return t3 + 0.75 * t4 * (1 + t3)


def f8_gradient(x, y):
    t3, t4 = _f8_factors(x, y)
    t3x, t4y = 10 * (5 - 10 * x) * t3, 10 * (5 - 10 * y) * t4
    return t3x * (1 + 0.75 * t4), 0.75 * t4y * (1 + t3)


# F9 cloverleaf: separable, T5^6 g(x) g(y) with g(u) = T1^2 T3^5 (T1 - 2 T3),
# T1 = exp((10 - 20u)/3), T3 = 1/(1 + T1).
_F9_T5 = 20 / 3


def _cloverleaf_factor(u):
    """g(u) and g'(u)."""
    t1 = np.exp((10 - 20 * u) / 3)
    t3 = 1 / (1 + t1)
    t1_du = -_F9_T5 * t1
    t3_du = _F9_T5 * t1 * t3 ** 2
    last = t1 - 2 * t3
    g = t1 ** 2 * t3 ** 5 * last
    g_du = t1 * t3 ** 4 * (2 * t1_du * t3 * last + 5 * t1 * t3_du * last
                           + t1 * t3 * (t1_du - 2 * t3_du))
    return g, g_du


def f9(x, y):
    return _F9_T5 ** 6 * _cloverleaf_factor(x)[0] * _cloverleaf_factor(y)[0]


def f9_gradient(x, y):
    (gx, gx_du), (gy, gy_du) = _cloverleaf_factor(x), _cloverleaf_factor(y)
    return _F9_T5 ** 6 * gx_du * gy, _F9_T5 ** 6 * gx * gy_du


# F10 cosine peak, a function of t = |(80x - 40, 90y - 45)|: a cone at the centre.
def _f10_distance(x, y):
    return np.hypot(80 * x - 40, 90 * y - 45)


def f10(x, y):
    t = _f10_distance(x, y)
    return np.exp(-0.04 * t) * np.cos(0.15 * t)


def f10_gradient(x, y):
    """At the centre (t = 0) F10 has no gradient; we return (0, 0), the symmetric choice (the
    centre of its generalized gradient), which matters for set 5, whose node 41 is the centre."""
    t = _f10_distance(x, y)
    f_t = np.exp(-0.04 * t) * (-0.04 * np.cos(0.15 * t) - 0.15 * np.sin(0.15 * t))
    safe_t = np.where(t > 0, t, 1.0)
    scale = np.where(t > 0, f_t / safe_t, 0.0)
    return scale * 80 * (80 * x - 40), scale * 90 * (90 * y - 45)


TEST_FUNCTIONS = {tf.name: tf for tf in (
    TestFunction("F1", "Franke's exponential", f1, f1_gradient),
    TestFunction("F2", "cliff", f2, f2_gradient),
    TestFunction("F3", "saddle", f3, f3_gradient),
    TestFunction("F4", "gentle", f4, f4_gradient),
    TestFunction("F5", "steep", f5, f5_gradient),
    TestFunction("F6", "sphere", f6, f6_gradient),
    TestFunction("F7", "trig", f7, f7_gradient),
    TestFunction("F8", "synergistic Gaussian", f8, f8_gradient),
    TestFunction("F9", "cloverleaf asymmetric peak/valley", f9, f9_gradient),
    TestFunction("F10", "cosine peak", f10, f10_gradient),
)}

NODE_SET_NAMES = ("set1", "set2", "set5", "random1000", "random10000")


def node_set(name, csv_path=NODES_CSV):
    """Nodes (x, y) of a named set: "set1", "set2", "set5" from the CSV in file order, or
    "randomN" (N uniform points in [0,1]^2 from default_rng(RANDOM_SEED))."""
    if name.startswith("random"):
        points = np.random.default_rng(RANDOM_SEED).random((int(name[len("random"):]), 2))
        return points[:, 0].copy(), points[:, 1].copy()
    if name not in ("set1", "set2", "set5"):
        raise ValueError(f"unknown node set {name!r}; known: {', '.join(NODE_SET_NAMES)}")
    table = np.genfromtxt(csv_path, delimiter=",", names=True)
    rows = table[table["set"] == int(name[len("set"):])]
    return rows["x"].copy(), rows["y"].copy()


def grid(n=GRID_SIZE):
    """The n x n grid (i/(n-1), j/(n-1)) as flat arrays gx, gy; point k = n i + j."""
    ticks = np.arange(n) / (n - 1)
    gx, gy = np.meshgrid(ticks, ticks, indexing="ij")
    return gx.ravel(), gy.ravel()


# --- the extrapolation rule -------------------------------------------------------------------

def hull_polygon(x, y):
    """Hull vertices, counter-clockwise (Qhull's order in 2D)."""
    points = np.c_[x, y]
    return points[ConvexHull(points).vertices]


def _polygon_centroid(polygon):
    following = np.roll(polygon, -1, axis=0)
    cross = polygon[:, 0] * following[:, 1] - following[:, 0] * polygon[:, 1]
    return ((polygon + following) * cross[:, None]).sum(axis=0) / (3 * cross.sum())


def nearest_boundary_points(polygon, px, py):
    """For each point, its nearest point on the polygon's boundary (edges as closed segments)."""
    a, edge = polygon, np.roll(polygon, -1, axis=0) - polygon
    rel = np.stack([px, py], axis=1)[:, None, :] - a[None, :, :]            # (points, edges, 2)
    along = np.clip((rel * edge).sum(axis=2) / (edge * edge).sum(axis=1), 0.0, 1.0)
    foot = a[None, :, :] + along[:, :, None] * edge[None, :, :]
    best = np.argmin(((foot - np.stack([px, py], axis=1)[:, None, :]) ** 2).sum(axis=2), axis=1)
    return foot[np.arange(len(px)), best]


def evaluation_points(x, y, gx, gy):
    """Apply the extrapolation rule to the grid (gx, gy) for nodes (x, y).

    Returns (qx, qy, inside_mask): the points where every method is evaluated, and which grid
    points lie inside or on the closed convex hull (decided exactly, so the nodes of sets 2 and
    5 and the grid points on the unit square's sides count as inside). Outside points are
    replaced by their nearest hull-boundary point moved 1e-9 x the bounding-box diagonal toward
    the hull's centroid, so every method's point location finds a triangle."""
    gx, gy = np.asarray(gx, dtype=float), np.asarray(gy, dtype=float)
    polygon = hull_polygon(x, y)
    inside = inside_convex_polygon(polygon, np.c_[gx, gy], strictly=False)
    qx, qy = gx.copy(), gy.copy()
    outside = ~inside
    if outside.any():
        foot = nearest_boundary_points(polygon, gx[outside], gy[outside])
        toward = _polygon_centroid(polygon) - foot
        step = INWARD_STEP * np.hypot(np.ptp(x), np.ptp(y))
        moved = foot + step * toward / np.linalg.norm(toward, axis=1)[:, None]
        qx[outside], qy[outside] = moved[:, 0], moved[:, 1]
    return qx, qy, inside


def hull_band(x, y, qx, qy, width=HULL_BAND_WIDTH):
    """The evaluation points (all in the closed hull: the grid points inside it and the moved
    outside ones, which lie on its boundary) closer than `width` x the bounding-box diagonal of
    the nodes to the hull boundary: a mask. The moved points sample the hull edges, where the
    slivers are."""
    qx, qy = np.asarray(qx, dtype=float), np.asarray(qy, dtype=float)
    foot = nearest_boundary_points(hull_polygon(x, y), qx, qy)
    return np.hypot(foot[:, 0] - qx, foot[:, 1] - qy) < width * np.hypot(np.ptp(x), np.ptp(y))


# --- metrics ------------------------------------------------------------------------------------

def metrics(s, f_true, mask=None):
    """max |s - f|, mean |s - f|, RMS and SSE/SSM = sum (s - f)^2 / sum (f - mean f)^2 over all
    points or over mask (the mean of f taken over the same points). A non-finite s is never hidden:
    'nonfinite' counts them and then the three metrics are NaN."""
    s, f_true = np.asarray(s, dtype=float), np.asarray(f_true, dtype=float)
    if mask is not None:
        s, f_true = s[mask], f_true[mask]
    nonfinite = int(np.count_nonzero(~np.isfinite(s)))
    result = {"points": int(s.size), "nonfinite": nonfinite}
    if nonfinite:
        return dict(result, max_error=np.nan, mean_error=np.nan, rms_error=np.nan, sse_ssm=np.nan)
    error = np.abs(s - f_true)
    return dict(result, max_error=float(error.max()), mean_error=float(error.mean()),
                rms_error=float(np.sqrt((error ** 2).mean())),
                sse_ssm=float((error ** 2).sum() / ((f_true - f_true.mean()) ** 2).sum()))


# --- self-check ---------------------------------------------------------------------------------

def _central_difference_gradient(value, x, y, h=1e-4):
    """Fourth-order central differences (truncation error h^4 f^(5)/30)."""
    def derivative(shift):
        return (8 * (shift(h) - shift(-h)) - (shift(2 * h) - shift(-2 * h))) / (12 * h)
    return derivative(lambda d: value(x + d, y)), derivative(lambda d: value(x, y + d))


def _check_gradients(tolerance=1e-8):
    """Normwise relative error of each exact gradient at 2000 random points (kept 0.05 away from
    F10's cone point)."""
    points = np.random.default_rng(1).random((2000, 2)) * 0.98 + 0.01
    points = points[np.hypot(points[:, 0] - 0.5, points[:, 1] - 0.5) > 0.05]
    x, y = points[:, 0], points[:, 1]
    for tf in TEST_FUNCTIONS.values():
        exact = np.stack(tf.gradient(x, y))
        relative = np.abs(np.stack(_central_difference_gradient(tf.value, x, y)) - exact).max() \
            / np.abs(exact).max()
        print(f"{tf.name:>3} {tf.description:<34} gradient vs differences: {relative:.2e}")
        assert relative < tolerance, tf.name


def _check_extrapolation():
    gx, gy = grid()
    for name in NODE_SET_NAMES:
        x, y = node_set(name)
        qx, qy, inside = evaluation_points(x, y, gx, gy)
        polygon = hull_polygon(x, y)
        moved = np.hypot(qx - gx, qy - gy)
        assert inside_convex_polygon(polygon, np.c_[qx, qy], strictly=False).all(), name
        assert inside_convex_polygon(polygon, np.c_[x, y], strictly=False).all(), name
        assert (moved[inside] == 0).all() and (moved[~inside] > 0).all(), name
        print(f"{name:>11}: {len(x)} nodes, {inside.sum()} grid points inside the hull, "
              f"{(~inside).sum()} moved (at most {moved.max():.3f})")
    assert evaluation_points(*node_set("set5"), gx, gy)[2].all()  # unit-square hull


if __name__ == "__main__":
    _check_gradients()
    _check_extrapolation()
    print("self-check passed")
