"""Degenerate planar data sets for the robustness study (issue 4, item 4).

Every generator returns a `Case`: the sites (x, y), the values f and the exact gradients
(fx, fy) of a smooth test function at the sites, a one-line description, and `exact`, a picklable
callable giving the true function at any query points (so errors can be measured off the sites).
Unless a case says otherwise the test function is Franke's F1 (Renka & Brown 1999, function 1)
evaluated at the point of the unit square the site came from, before any offset or scaling; the
gradients are transformed with the coordinates (chain rule), so they stay exact.

All random draws use fixed seeds: the same `cases(quick)` call gives the same bits on every run.

    cases(quick)               ordered dict name -> Case (quick: a few hundred points per case)
    write_case_csv(path, case) header x,y,f,fx,fy, every number as %.17g
"""
import collections
import functools
from typing import Callable, NamedTuple

import numpy as np

import renka_brown


class Case(NamedTuple):
    x: np.ndarray
    y: np.ndarray
    f: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    description: str
    exact: Callable  # exact(qx, qy) -> values of the function the data were sampled from


# --- test functions ------------------------------------------------------------------------------

def franke(x, y):
    """Franke's F1 and its exact gradient on the unit square (renka_brown's): (f, fx, fy)."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    return (renka_brown.f1(x, y), *renka_brown.f1_gradient(x, y))


def _franke_value(x, y):
    return franke(x, y)[0]


def _franke_affine(qx, qy, offset, scale):
    """F1 at ((qx - offset) / scale, (qy - offset) / scale): the truth for moved data sets."""
    return franke((np.asarray(qx) - offset) / scale, (np.asarray(qy) - offset) / scale)[0]


def _half_cylinder_height(qx, qy):
    """z = sqrt(1 - x^2), the height of the unit half-cylinder along the y axis."""
    return np.sqrt(np.clip(1.0 - np.asarray(qx, dtype=float) ** 2, 0.0, None))


def _franke_case(x, y, description):
    f, fx, fy = franke(x, y)
    return Case(x, y, f, fx, fy, description, _franke_value)


# --- generators ----------------------------------------------------------------------------------

def random_square(n, seed=1):
    """Control case: n uniform random points in the unit square."""
    rng = np.random.default_rng(seed)
    x, y = rng.random(n), rng.random(n)
    return _franke_case(x, y, f"{n} uniform random points in [0,1]^2 (control)")


def square_grid(k):
    """k x k regular grid in the unit square: every cell has four cocircular corners."""
    t = np.linspace(0.0, 1.0, k)
    gx, gy = np.meshgrid(t, t)
    return _franke_case(gx.ravel(), gy.ravel(), f"{k}x{k} regular grid (every cell cocircular)")


def concentric_circles(rings, per_ring):
    """Points on concentric circles about (0.5, 0.5), same angles on every ring, plus the centre.

    Consecutive rings at the same angles form isosceles trapezoids, so these quads are cocircular
    as well as the points of each ring.
    """
    angles = 2 * np.pi * np.arange(per_ring) / per_ring
    radii = 0.45 * np.arange(1, rings + 1) / rings
    r, a = np.meshgrid(radii, angles)
    x = np.concatenate([[0.5], 0.5 + (r * np.cos(a)).ravel()])
    y = np.concatenate([[0.5], 0.5 + (r * np.sin(a)).ravel()])
    return _franke_case(x, y, f"{rings} concentric circles x {per_ring} points + centre")


def nearly_collinear(n, seed=2, relative=1e-12, off_line=4):
    """n points on the line y = 0.3 + 0.4 x, each moved off it by up to `relative` (of the
    segment length) along the normal, plus `off_line` points far from the line."""
    rng = np.random.default_rng(seed)
    t = np.sort(rng.random(n))
    normal = np.array([-0.4, 1.0]) / np.hypot(0.4, 1.0)
    offset = relative * rng.uniform(-1.0, 1.0, n)
    x = t + offset * normal[0]
    y = 0.3 + 0.4 * t + offset * normal[1]
    far_x = np.array([0.1, 0.9, 0.2, 0.8])[:off_line]
    far_y = np.array([0.9, 0.1, 0.05, 0.95])[:off_line]
    return _franke_case(np.concatenate([x, far_x]), np.concatenate([y, far_y]),
                        f"{n} points within {relative:g} (relative) of a line + {off_line} off it")


def exactly_collinear(n, seed=3):
    """n points exactly on the diagonal y = x (exact in double): no triangulation exists."""
    t = np.random.default_rng(seed).random(n)
    return _franke_case(t, t.copy(), f"{n} points exactly on the line y = x")


def steep_half_cylinder(n, seed=4):
    """The half-cylinder z = sqrt(1 - x^2), 0 <= y <= 1, sampled uniformly in arc length and
    projected to the plane: points crowd near x = +-1 and the projected triangles are slivers.

    Values are the height z (not Franke's F1); gradients (-x/z, 0), large near the silhouette.
    """
    rng = np.random.default_rng(seed)
    theta = rng.uniform(0.0, np.pi, n)
    theta = np.clip(theta, 1e-6, np.pi - 1e-6)  # keep z > 0 so the exact gradient is finite
    x, y, z = np.cos(theta), rng.random(n), np.sin(theta)
    return Case(x, y, z, -x / z, np.zeros(n),
                f"{n} points uniform in arc length on the half-cylinder z = sqrt(1-x^2)",
                _half_cylinder_height)


def clusters(n, seed=5, count=5, radius=1e-10):
    """`count` clusters of radius `radius` at random centres in the unit square."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform(0.1, 0.9, (count, 2))
    which = np.arange(n) % count
    angle = rng.uniform(0.0, 2 * np.pi, n)
    r = radius * np.sqrt(rng.random(n))
    x = centres[which, 0] + r * np.cos(angle)
    y = centres[which, 1] + r * np.sin(angle)
    return _franke_case(x, y, f"{count} clusters of radius {radius:g}, {n} points")


def ulp_cluster(k, seed=8, line=300):
    """A k x k lattice spaced 3 and 2 units in the last place around (0.5, 0.5), plus `line`
    points within 1e-13 of a line through it and the unit square's corners: orientation and
    in-circle tests at the rounding level, and triangles of area ~1e-32 (their energies are far
    outside what double constructions compute correctly)."""
    ulp = np.spacing(0.5)
    i, j = np.meshgrid(np.arange(k), np.arange(k))
    t = np.random.default_rng(seed).random(line)
    x = np.concatenate([0.5 + 3 * ulp * i.ravel(), 0.5 + 1e-13 * t, [0.0, 1.0, 0.0, 1.0]])
    y = np.concatenate([0.5 + 2 * ulp * j.ravel(), 0.5 + 0.6180339887e-13 * t,
                        [0.0, 0.0, 1.0, 1.0]])
    points = np.unique(np.column_stack([x, y]), axis=0)  # the line may hit a lattice point
    return _franke_case(points[:, 0], points[:, 1],
                        f"{k}x{k} lattice of 3x2 ulp cells at (0.5, 0.5), {line} points within "
                        "1e-13 of a line through it, the square's corners")


def duplicates(n, seed=6, fraction=0.05, jump=0.5):
    """n random points of which `fraction` are exact copies of others, with value f + jump.

    The copies carry DIFFERENT values (F1 + jump; gradients those of F1), so an interpolant that
    silently merges the two sites is visible as an error of about jump/2 or more at the sites.
    """
    rng = np.random.default_rng(seed)
    copies = int(round(fraction * n))
    base = random_square(n - copies, seed)
    source = rng.choice(n - copies, copies, replace=False)
    x = np.concatenate([base.x, base.x[source]])
    y = np.concatenate([base.y, base.y[source]])
    f = np.concatenate([base.f, base.f[source] + jump])
    fx = np.concatenate([base.fx, base.fx[source]])
    fy = np.concatenate([base.fy, base.fy[source]])
    return Case(x, y, f, fx, fy,
                f"{n} random points, {copies} exact copies with values F1 + {jump:g}",
                _franke_value)


def moved_square(n, offset=0.0, scale=1.0, seed=7):
    """n random points of the unit square mapped by p -> scale * p + offset (both coordinates).

    Values are F1 at the original point; gradients are F1's divided by scale.
    """
    base = random_square(n, seed)
    x = scale * base.x + offset
    y = scale * base.y + offset
    words = []
    if offset:
        words.append(f"shifted by ({offset:g}, {offset:g})")
    if scale != 1.0:
        words.append(f"scaled by {scale:g}")
    return Case(x, y, base.f, base.fx / scale, base.fy / scale,
                f"{n} random points of [0,1]^2 " + " and ".join(words),
                functools.partial(_franke_affine, offset=offset, scale=scale))


# --- the study's list ----------------------------------------------------------------------------

def cases(quick=False):
    """Ordered dict name -> Case of every degenerate data set (quick: a few hundred points)."""
    n = 300 if quick else 2000
    moved = 300 if quick else 1000
    grid = 15 if quick else 45
    rings, per_ring = (10, 24) if quick else (25, 64)
    return collections.OrderedDict([
        ("random", random_square(n)),
        ("grid", square_grid(grid)),
        ("circles", concentric_circles(rings, per_ring)),
        ("nearly-collinear", nearly_collinear(n)),
        ("collinear", exactly_collinear(n)),
        ("half-cylinder", steep_half_cylinder(n)),
        ("clusters", clusters(n)),
        ("ulp-cluster", ulp_cluster(12 if quick else 24, line=100 if quick else 300)),
        ("duplicates", duplicates(n)),
        ("offset-1e6", moved_square(moved, offset=1e6)),
        ("offset-1e8", moved_square(moved, offset=1e8)),
        ("scaled-1e-8", moved_square(moved, scale=1e-8)),
    ])


def write_case_csv(path, data):
    """Write a Case (or any (x, y, f, fx, fy, ...) tuple) as CSV, header x,y,f,fx,fy, %.17g."""
    columns = np.column_stack([np.asarray(c, dtype=float) for c in data[:5]])
    np.savetxt(path, columns, fmt="%.17g", delimiter=",", header="x,y,f,fx,fy", comments="")


def _check_gradients():
    """Central differences against the exact gradients of F1 and of the half-cylinder."""
    rng = np.random.default_rng(0)
    px, py, h = rng.random(50), rng.random(50), 1e-6
    f, fx, fy = franke(px, py)
    dx = (franke(px + h, py)[0] - franke(px - h, py)[0]) / (2 * h)
    dy = (franke(px, py + h)[0] - franke(px, py - h)[0]) / (2 * h)
    assert np.allclose(dx, fx, atol=1e-6) and np.allclose(dy, fy, atol=1e-6)
    cyl = steep_half_cylinder(50)
    height = _half_cylinder_height
    dz = (height(cyl.x + h, cyl.y) - height(cyl.x - h, cyl.y)) / (2 * h)
    moderate = np.abs(cyl.x) < 0.9
    assert np.allclose(dz[moderate], cyl.fx[moderate], rtol=1e-5)


if __name__ == "__main__":
    _check_gradients()
    for name, case in cases(quick=False).items():
        # the truth reproduces the data, except at the copies carrying F1 + jump
        off_truth = np.count_nonzero(np.abs(case.exact(case.x, case.y) - case.f) > 1e-6)
        assert off_truth == (100 if name == "duplicates" else 0), (name, off_truth)
        print(f"{name:18s} {case.x.size:5d}  {case.description}")
