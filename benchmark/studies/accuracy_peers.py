"""The Python peers of the accuracy study, run on the same nodes and points as ours, and their
thin-plate energies computed independently of our C++.

Peers (Debian's python3-scipy and python3-matplotlib; a peer that cannot be imported gives rows
with status 'skipped: <reason>' and no values, never a substitute):
- SciPy CloughTocher2DInterpolator, default options: Qhull Delaunay, gradients by SciPy's global
  curvature minimization (Nielson 1983 / Renka-Cline 1984). Its element is a Clough-Tocher split
  at the centroid, but not the reduced element of matplotlib and of ours: SciPy makes the
  derivative along the centroid-to-neighbour-centroid direction linear on each edge (an affine
  invariant choice), not the normal derivative (see scipy/interpolate/interpnd.pyx).
- SciPy LinearNDInterpolator (piecewise linear on Qhull Delaunay).
- matplotlib CubicTriInterpolator, kind='min_E' and kind='geom', on matplotlib's Triangulation
  (Qhull Delaunay): the reduced Hsieh-Clough-Tocher element (normal derivatives linear along
  edges). matplotlib first rescales x and y *separately* to the unit box, and the reduced
  element is not affine invariant, so on a non-square bounding box it is a different spline
  from the reduced element in the original coordinates (ours), even with the same gradients;
  min_E also minimizes its energy in the rescaled coordinates.

Energies: on each micro-triangle (each triangle split at its centroid) a peer's interpolant is a
cubic, so its Hessian is linear. We sample the Hessian at the three interior points of the
degree-2 quadrature rule (barycentric (2/3, 1/6, 1/6) and permutations, weights area/3) and
integrate s_xx^2 + 2 s_xy^2 + s_yy^2. The Hessian comes from central differences along the
micro-triangle's edge directions, with steps of 1/12 of the edge, which keep every stencil point
inside the micro-triangle. They are exact up to round-off: first differences of the (quadratic)
gradient (matplotlib's `gradient()`), or, for SciPy's CT which exposes no gradient, second
differences of the (cubic) values. The values route loses more to round-off in slivers (as
1/height^2); the self-check measures it against the gradient route on matplotlib's interpolant.

Finding: on triangulations with slivers along the hull (set 1, random sets) min_E's stiffness
matrix is very ill-conditioned; its solver stops by its own preconditioned test while the plain
residual stays large (`min_e_solver_status`), and minimum-energy gradients at boundary nodes can
be far off.

`python3 accuracy_peers.py` runs the self-check and times the peers on random10000.
"""
from collections import namedtuple
import time
import warnings

import numpy as np

Peer = namedtuple("Peer", "row interpolant triangulation gradients cubic build")
# evaluate(qx, qy) -> values (NaN outside); gradient(qx, qy) -> (sx, sy) or None if not exposed
Fitted = namedtuple("Fitted", "evaluate gradient points triangles")


# --- the peers ----------------------------------------------------------------------------------

def _scipy_fit(class_name, x, y, f):
    import scipy.interpolate
    ip = getattr(scipy.interpolate, class_name)(np.c_[x, y], f)
    return Fitted(lambda qx, qy: np.asarray(ip(qx, qy), dtype=float), None, ip.tri.points,
                  ip.tri.simplices)


def _unmasked(a):
    return np.ma.filled(np.ma.asarray(a).astype(float), np.nan)


def _matplotlib_fit(kind, x, y, f):
    import matplotlib.tri as mtri
    triangulation = mtri.Triangulation(x, y)
    ip = mtri.CubicTriInterpolator(triangulation, f, kind=kind)
    return Fitted(lambda qx, qy: _unmasked(ip(qx, qy)),
                  lambda qx, qy: tuple(_unmasked(c) for c in ip.gradient(qx, qy)),
                  np.c_[x, y], triangulation.triangles)


_MATPLOTLIB_ELEMENT = "reduced HCT (matplotlib; x, y rescaled separately to the unit box)"
PEERS = (
    Peer("SciPy CT", "Clough-Tocher (SciPy; C1 along centroid-to-centroid directions)",
         "Qhull Delaunay", "SciPy global curvature minimization (tol 1e-6, maxiter 400)", True,
         lambda x, y, f: _scipy_fit("CloughTocher2DInterpolator", x, y, f)),
    Peer("SciPy linear", "piecewise linear (SciPy)", "Qhull Delaunay", "-", False,
         lambda x, y, f: _scipy_fit("LinearNDInterpolator", x, y, f)),
    Peer("matplotlib min_E", _MATPLOTLIB_ELEMENT, "Qhull Delaunay",
         "min_E: minimum element energy in the rescaled box (Jacobi-PCG, tol 1e-10)", True,
         lambda x, y, f: _matplotlib_fit("min_E", x, y, f)),
    Peer("matplotlib geom", _MATPLOTLIB_ELEMENT, "Qhull Delaunay",
         "geom: local, angle-weighted triangle gradients", True,
         lambda x, y, f: _matplotlib_fit("geom", x, y, f)),
)


def _run(action):
    """(result, seconds, status, warnings text) of action(); status 'skipped: ...' when a peer
    cannot be imported, the exception text when it fails."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        start = time.perf_counter()
        try:
            result, status = action(), "ok"
        except ImportError as e:
            result, status = None, f"skipped: {e}"
        except Exception as e:  # a peer's failure is a result: record it
            result, status = None, f"{type(e).__name__}: {e}"
        seconds = time.perf_counter() - start
    return result, seconds, status, "; ".join(sorted({str(w.message) for w in caught}))


def _describe(peer):
    return {"row": peer.row, "interpolant": peer.interpolant,
            "triangulation": peer.triangulation, "gradients": peer.gradients}


def evaluate_peers(x, y, f, qx, qy):
    """Fit every peer to (x, y, f) and evaluate it at (qx, qy).

    Returns one dict per peer: row, interpolant, triangulation, gradients, values (numpy array,
    NaN where the peer gives none; None if it did not run), seconds (construction plus
    evaluation), status ('ok', 'skipped: <reason>' or the exception text) and warnings (the
    peer's warnings, e.g. min_E's solver not converging; '' if none)."""
    rows = []
    for peer in PEERS:
        values, seconds, status, caught = _run(lambda: peer.build(x, y, f).evaluate(qx, qy))
        rows.append(dict(_describe(peer), values=values, seconds=seconds, status=status,
                         warnings=caught))
    return rows


def min_e_solver_status(x, y, f):
    """How matplotlib's min_E solver (Jacobi-PCG, tol 1e-10, at most 1000 iterations) ended, for
    the study's tables: matplotlib warns only when its result is worse than the 'geom' starting
    guess, so an unconverged min_E is otherwise silent. Returns {relative_residual: |K u - b| /
    |b|, converged: matplotlib's own test sqrt(r^T D^-1 r) <= 1e-10 |b|, D = max(diag K, 1e-6)}
    at the u it returns, or None where matplotlib's private internals (3.6) differ."""
    try:
        import matplotlib.tri as mtri
        import matplotlib.tri.triinterpolate as internals
        estimator = internals._DOF_estimator_min_E(
            mtri.CubicTriInterpolator(mtri.Triangulation(x, y), f, kind="geom"))
        start = np.ravel(internals._DOF_estimator_geom.compute_dz(estimator))  # min_E's guess
        rows, cols, vals, rhs = internals._ReducedHCT_Element().get_Kff_and_Ff(
            mtri.CubicTriInterpolator._get_jacobian(estimator._tris_pts), estimator._eccs,
            estimator._triangles, estimator.z[estimator._triangles])
        stiffness = internals._Sparse_Matrix_coo(vals, rows, cols, shape=(len(rhs), len(rhs)))
        stiffness.compress_csc()
        solution, _ = internals._cg(A=stiffness, b=rhs, x0=start, tol=1e-10)
    except (AttributeError, ImportError, TypeError):
        return None
    residual = rhs - stiffness.dot(solution)
    preconditioned = np.sqrt(residual @ (residual / np.maximum(stiffness.diag, 1e-6)))
    return {"relative_residual": float(np.linalg.norm(residual) / np.linalg.norm(rhs)),
            "converged": bool(preconditioned <= 1e-10 * np.linalg.norm(rhs))}


# --- energies -----------------------------------------------------------------------------------

_QUADRATURE = np.array([[4, 1, 1], [1, 4, 1], [1, 1, 4]]) / 6  # degree 2, weights 1/3 each
_STEP = 1 / 12  # of an edge: keeps barycentric coordinates >= 1/12 from 1/6


def _micro_triangles(points, triangles):
    """Corners (m, 3, 3, 2): micro-triangles (B, C, G), (C, A, G), (A, B, G) of each triangle
    ABC with centroid G."""
    corners = np.asarray(points, dtype=float)[np.asarray(triangles)]
    centroid = corners.mean(axis=1)
    pairs = [(1, 2), (2, 0), (0, 1)]
    return np.stack([np.stack([corners[:, i], corners[:, j], centroid], axis=1) for i, j in pairs],
                    axis=1)


def _evaluate_at(function, p):
    """function(qx, qy) at points p (..., 2), result stacked as (..., k) or (...)."""
    result = function(p[..., 0].ravel(), p[..., 1].ravel())
    if isinstance(result, tuple):
        return np.stack([np.asarray(r).reshape(p.shape[:-1]) for r in result], axis=-1)
    return np.asarray(result).reshape(p.shape[:-1])


def _hessians_from_gradient(gradient_function, corners, p):
    """H at p (..., 2) in micro-triangles corners (..., 3, 2): H u = (g(p + t u) - g(p - t u))/2t
    along two edges u, v, then H = [Hu Hv] [u v]^-1."""
    u = corners[..., 1, :] - corners[..., 0, :]
    v = corners[..., 2, :] - corners[..., 0, :]
    h_u, h_v = ((_evaluate_at(gradient_function, p + _STEP * e)
                 - _evaluate_at(gradient_function, p - _STEP * e)) / (2 * _STEP) for e in (u, v))
    hessian = np.stack([h_u, h_v], axis=-1) @ np.linalg.inv(np.stack([u, v], axis=-1))
    return hessian[..., 0, 0], (hessian[..., 0, 1] + hessian[..., 1, 0]) / 2, hessian[..., 1, 1]


def _hessians_from_values(value_function, corners, p):
    """H at p from second differences e^T H e = (s(p + t e) - 2 s(p) + s(p - t e))/t^2 along the
    three edges e, solved for (s_xx, s_xy, s_yy)."""
    edges = [corners[..., j, :] - corners[..., i, :] for i, j in ((0, 1), (0, 2), (1, 2))]
    centre = _evaluate_at(value_function, p)
    second = np.stack([(_evaluate_at(value_function, p + _STEP * e) - 2 * centre
                        + _evaluate_at(value_function, p - _STEP * e)) / _STEP ** 2
                       for e in edges], axis=-1)
    system = np.stack([np.stack([e[..., 0] ** 2, 2 * e[..., 0] * e[..., 1], e[..., 1] ** 2],
                                axis=-1) for e in edges], axis=-2)
    sxx, sxy, syy = np.moveaxis(np.linalg.solve(system, second[..., None])[..., 0], -1, 0)
    return sxx, sxy, syy


def _triangle_energies(hessian_route, function, points, triangles):
    corners = _micro_triangles(points, triangles)                       # (m, 3, 3, 2)
    u = corners[..., 1, :] - corners[..., 0, :]
    v = corners[..., 2, :] - corners[..., 0, :]
    area = np.abs(u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]) / 2    # (m, 3)
    at_nodes = np.broadcast_to(corners[:, :, None], corners.shape[:2] + (3, 3, 2))
    p = np.einsum("qk,mskd->msqd", _QUADRATURE, corners)                 # (m, 3, 3, 2)
    sxx, sxy, syy = hessian_route(function, at_nodes, p)
    density = sxx ** 2 + 2 * sxy ** 2 + syy ** 2                         # (m, 3, 3)
    return (area * density.mean(axis=2)).sum(axis=1)


def cubic_energy_per_triangle(triangulation_points, triangles, gradient_function):
    """Thin-plate energy of a Clough-Tocher interpolant (cubic on the three centroid micro-
    triangles of each triangle) on each triangle, from its exact gradient_function(qx, qy) ->
    (sx, sy); exact up to round-off."""
    return _triangle_energies(_hessians_from_gradient, gradient_function, triangulation_points,
                              triangles)


def cubic_energy(triangulation_points, triangles, gradient_function):
    """Total thin-plate energy: the sum of cubic_energy_per_triangle."""
    return float(cubic_energy_per_triangle(triangulation_points, triangles,
                                           gradient_function).sum())


def cubic_energy_per_triangle_from_values(triangulation_points, triangles, value_function):
    """As cubic_energy_per_triangle, from the values value_function(qx, qy) alone (for
    interpolants that expose no gradient); exact up to round-off, which grows as 1/edge^2."""
    return _triangle_energies(_hessians_from_values, value_function, triangulation_points,
                              triangles)


def peer_energies(x, y, f):
    """Thin-plate energy of every cubic peer fitted to (x, y, f).

    Returns one dict per peer: row, energy (float, or None), triangles, triangle_energy
    (per-triangle array, or None), route ('gradient' or 'values'), seconds, status."""
    rows = []
    for peer in PEERS:
        row = dict(_describe(peer), energy=None, triangles=None, triangle_energy=None, route="")
        if not peer.cubic:
            rows.append(dict(row, seconds=0.0, status="not applicable: piecewise linear"))
            continue
        fitted, seconds, status, _ = _run(lambda: peer.build(x, y, f))
        if fitted is not None:
            route = "gradient" if fitted.gradient is not None else "values"
            per_triangle = (cubic_energy_per_triangle(fitted.points, fitted.triangles,
                                                      fitted.gradient) if route == "gradient"
                            else cubic_energy_per_triangle_from_values(
                                fitted.points, fitted.triangles, fitted.evaluate))
            row.update(energy=float(per_triangle.sum()), triangles=fitted.triangles,
                       triangle_energy=per_triangle, route=route)
        rows.append(dict(row, seconds=seconds, status=status))
    return rows


# --- self-check ---------------------------------------------------------------------------------

def _check_quadratic_energy():
    """Both routes give the energy of a quadratic q: from q itself (the quadrature, to round-off)
    and from matplotlib's reduced element, which reproduces q (up to its own round-off, which
    slivers amplify: its gradients are off by up to ~1e-10 there)."""
    import matplotlib.tri as mtri
    from scipy.spatial import ConvexHull
    rng = np.random.default_rng(2)
    x, y = rng.random(60), rng.random(60)
    a, b, c = 0.7, -1.3, 2.1  # q = a x^2 + b x y + c y^2: q_xx = 2a, q_xy = b, q_yy = 2c

    def q(qx, qy):
        return a * qx * qx + b * qx * qy + c * qy * qy

    def q_gradient(qx, qy):
        return 2 * a * qx + b * qy, b * qx + 2 * c * qy
    tri = mtri.Triangulation(x, y)
    ip = mtri.CubicTriInterpolator(tri, q(x, y), kind="user", dz=q_gradient(x, y))
    expected = (4 * a * a + 2 * b * b + 4 * c * c) * ConvexHull(np.c_[x, y]).volume  # the area
    cases = (("q, gradient route", cubic_energy_per_triangle, q_gradient, 1e-13),
             ("q, values route", cubic_energy_per_triangle_from_values, q, 1e-9),
             ("matplotlib, gradient route", cubic_energy_per_triangle,
              lambda qx, qy: tuple(_unmasked(g) for g in ip.gradient(qx, qy)), 1e-8),
             ("matplotlib, values route", cubic_energy_per_triangle_from_values,
              lambda qx, qy: _unmasked(ip(qx, qy)), 1e-4))
    for name, route, function, tolerance in cases:
        relative = abs(route(np.c_[x, y], tri.triangles, function).sum() / expected - 1)
        print(f"energy of a quadratic, {name}: relative error {relative:.1e}")
        assert relative < tolerance, name


def _check_routes_agree(name):
    """Gradient and values routes on matplotlib's min_E interpolant of F1 on a node set: the
    values route loses accuracy as 1/height^2 in slivers (hull triangles of Delaunay)."""
    import renka_brown as rb
    x, y = rb.node_set(name)
    energies = {r["row"]: r for r in peer_energies(x, y, rb.f1(x, y))}
    min_e = _matplotlib_fit("min_E", x, y, rb.f1(x, y))
    from_values = cubic_energy_per_triangle_from_values(min_e.points, min_e.triangles,
                                                        min_e.evaluate).sum()
    relative = abs(from_values / energies["matplotlib min_E"]["energy"] - 1)
    print(f"{name} F1 min_E energy, gradient vs values route: relative difference {relative:.1e}")
    assert relative < 1e-4
    for row, r in energies.items():
        print(f"  {row:<17} energy {r['energy']}  ({r['route'] or r['status']})")


def _compare_elements(x, y, f, fx, fy):
    """SciPy's CT and matplotlib's reduced HCT on the same triangles and gradients (a square box,
    where matplotlib's rescaling is a similarity): a finding, printed, not asserted."""
    import matplotlib.tri as mtri
    from scipy.interpolate import CloughTocher2DInterpolator
    from scipy.spatial import Delaunay
    delaunay = Delaunay(np.c_[x, y])
    scipy_ct = CloughTocher2DInterpolator(delaunay, f)
    scipy_ct.grad = np.ascontiguousarray(np.c_[fx, fy][:, None, :])
    reduced = mtri.CubicTriInterpolator(mtri.Triangulation(x, y, delaunay.simplices), f,
                                        kind="user", dz=(fx, fy))
    gx, gy = np.meshgrid(np.linspace(0, 1, 33), np.linspace(0, 1, 33))
    difference = np.nanmax(np.abs(scipy_ct(gx, gy) - _unmasked(reduced(gx, gy))))
    print(f"set2 F1, same triangles and exact gradients: max |SciPy CT - matplotlib user| = "
          f"{difference:.2e} (different elements)")


def _report_min_e_solver():
    import renka_brown as rb
    for name in rb.NODE_SET_NAMES:
        x, y = rb.node_set(name)
        print(f"{name} F1 min_E solver: {min_e_solver_status(x, y, rb.f1(x, y))}")


def _time_peers():
    import renka_brown as rb
    x, y = rb.node_set("random10000")
    qx, qy, _ = rb.evaluation_points(x, y, *rb.grid())
    for r in evaluate_peers(x, y, rb.f1(x, y), qx, qy):
        nan = "-" if r["values"] is None else int(np.isnan(r["values"]).sum())
        print(f"random10000 F1 {r['row']:<17} {r['seconds']:.3f} s  status {r['status']}  "
              f"NaN {nan}  {r['warnings']}")


if __name__ == "__main__":
    import renka_brown as rb
    _check_quadratic_energy()
    _check_routes_agree("set1")
    _check_routes_agree("random1000")
    x2, y2 = rb.node_set("set2")
    _compare_elements(x2, y2, rb.f1(x2, y2), *rb.f1_gradient(x2, y2))
    _report_min_e_solver()
    _time_peers()
    print("self-check passed")
