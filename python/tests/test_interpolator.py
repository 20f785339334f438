# Copyright (c) 2026 The Data_dependent_triangulation authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""ddt.CloughTocher2DInterpolator and ddt.data_dependent_triangulation, checked against
independent computations: matplotlib's element, SciPy's triangulation, hull and estimator,
closed forms for quadratics, and the ddt program."""
import concurrent.futures
import json
import os
import subprocess

import numpy as np
import pytest
import scipy.interpolate
import scipy.spatial

import ddt


def random_points(n, seed):
    return np.random.default_rng(seed).random((n, 2))


def square_box(points):
    """The points with their bounding box made square by scaling y (matplotlib maps x and y to
    [0, 1] separately; its element is then ours only on a square box)."""
    p = points.copy()
    p[:, 1] = (p[:, 1] - p[:, 1].min()) * np.ptp(p[:, 0]) / np.ptp(p[:, 1]) + p[:, 0].min()
    return p


def franke(p):
    x, y = p[:, 0], p[:, 1]
    return (0.75 * np.exp(-((9 * x - 2) ** 2 + (9 * y - 2) ** 2) / 4)
            + 0.75 * np.exp(-(9 * x + 1) ** 2 / 49 - (9 * y + 1) / 10)
            + 0.5 * np.exp(-((9 * x - 7) ** 2 + (9 * y - 3) ** 2) / 4)
            - 0.2 * np.exp(-(9 * x - 4) ** 2 - (9 * y - 7) ** 2))


def franke_gradient(p, h=1e-6):
    """Central differences: accurate to about 1e-10, plenty for data (any gradient is valid)."""
    ex, ey = np.array([h, 0.0]), np.array([0.0, h])
    return np.column_stack([(franke(p + ex) - franke(p - ex)) / (2 * h),
                            (franke(p + ey) - franke(p - ey)) / (2 * h)])


# A quadratic q(x, y) = a + b x + c y + d x^2 + e x y + g y^2 and its derivatives.
A, B, C, D, E, G = 0.3, -1.2, 0.7, 2.0, -1.5, 0.8


def quadratic(p):
    x, y = p[..., 0], p[..., 1]
    return A + B * x + C * y + D * x * x + E * x * y + G * y * y


def quadratic_gradient(p):
    x, y = p[..., 0], p[..., 1]
    return np.stack([B + 2 * D * x + E * y, C + E * x + 2 * G * y], axis=-1)


QUADRATIC_HESSIAN = np.array([[2 * D, E], [E, 2 * G]])


def inside_queries(points, k, seed):
    """k points inside the convex hull of `points` (rejection sampling in the bounding box)."""
    hull = scipy.spatial.Delaunay(points)
    rng = np.random.default_rng(seed)
    lo, hi = points.min(axis=0), points.max(axis=0)
    q = lo + (hi - lo) * rng.random((4 * k, 2))
    return q[hull.find_simplex(q) >= 0][:k]


# --- the element ---------------------------------------------------------------------------

def test_values_and_gradients_agree_with_matplotlib_reduced_hct_to_round_off():
    import matplotlib.tri as mtri
    p = square_box(random_points(300, 1))
    f, g = franke(p), franke_gradient(p)
    ours = ddt.CloughTocher2DInterpolator(p, f, g)
    peer = mtri.CubicTriInterpolator(mtri.Triangulation(p[:, 0], p[:, 1], ours.triangles), f,
                                     kind="user", dz=(g[:, 0], g[:, 1]))
    q = inside_queries(p, 2000, 2)
    expected = peer(q[:, 0], q[:, 1])
    assert not np.ma.getmaskarray(expected).any()
    np.testing.assert_allclose(ours(q), expected.data, rtol=0, atol=1e-12)
    peer_gradient = np.column_stack([d.data for d in peer.gradient(q[:, 0], q[:, 1])])
    np.testing.assert_allclose(ours.gradient(q), peer_gradient, rtol=0, atol=1e-9)


@pytest.mark.parametrize("triangulation", ["delaunay", "ddt"])
def test_quadratics_are_reproduced_with_their_derivatives_and_energy(triangulation):
    p = random_points(400, 3)
    f = ddt.CloughTocher2DInterpolator(p, quadratic(p), quadratic_gradient(p),
                                       triangulation=triangulation)
    q = inside_queries(p, 3000, 4)
    np.testing.assert_allclose(f(q), quadratic(q), rtol=0, atol=1e-12)
    np.testing.assert_allclose(f.gradient(q), quadratic_gradient(q), rtol=0, atol=1e-10)
    np.testing.assert_allclose(f.hessian(q), np.broadcast_to(QUADRATIC_HESSIAN, (len(q), 2, 2)),
                               rtol=0, atol=1e-7)
    # thin-plate energy of a quadratic: (q_xx^2 + 2 q_xy^2 + q_yy^2) times the hull's area
    area = scipy.spatial.ConvexHull(p).volume
    expected = ((2 * D) ** 2 + 2 * E ** 2 + (2 * G) ** 2) * area
    assert f.energy == pytest.approx(expected, rel=1e-10)


def test_linear_extrapolation_reproduces_linear_functions_outside_the_hull():
    p = random_points(100, 5)
    linear = 0.5 + 2.0 * p[:, 0] - 3.0 * p[:, 1]
    gradients = np.tile([2.0, -3.0], (len(p), 1))
    f = ddt.CloughTocher2DInterpolator(p, linear, gradients, extrapolation="linear")
    q = np.array([[-1.0, -1.0], [2.0, 0.5], [0.5, 3.0], [-0.2, 1.4]])
    np.testing.assert_allclose(f(q), 0.5 + 2.0 * q[:, 0] - 3.0 * q[:, 1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(f.hessian(q), 0.0, atol=0)


# --- SciPy's conventions and SciPy's interpolator --------------------------------------------

def test_outside_the_hull_is_the_fill_value_exactly_where_scipy_says_so():
    p = random_points(200, 6)
    values = franke(p)
    ours = ddt.CloughTocher2DInterpolator(p, values)
    scipys = scipy.interpolate.CloughTocher2DInterpolator(p, values)
    q = np.random.default_rng(7).uniform(-0.2, 1.2, (5000, 2))
    outside = np.isnan(scipys(q))
    assert 0 < outside.sum() < len(q)
    np.testing.assert_array_equal(np.isnan(ours(q)), outside)
    filled = ddt.CloughTocher2DInterpolator(p, values, fill_value=-7.5)(q)
    np.testing.assert_array_equal(filled[outside], -7.5)
    assert np.all(np.isnan(ours.gradient(q)[outside]))
    assert np.all(np.isnan(ours([[np.nan, 0.5], [0.5, np.inf]])))


def test_global_curvature_gradients_are_scipys_estimate():
    p = random_points(500, 8)
    values = franke(p)
    ours = ddt.CloughTocher2DInterpolator(p, values)
    scipys = scipy.interpolate.CloughTocher2DInterpolator(p, values)
    assert ours.gradient_status == ["ok"]
    # the same minimum-curvature functional; SciPy stops at its tolerance 1e-6
    np.testing.assert_allclose(ours.vertex_gradients, scipys.grad[:, 0, :], rtol=0, atol=1e-4)
    # SciPy's element differs from ours (a linear derivative along the centroid-to-centroid
    # direction instead of the normal one), so values agree only where both interpolate:
    # at the data points, with SciPy's gradients
    with_scipys = ddt.CloughTocher2DInterpolator(p, values, scipys.grad[:, 0, :])
    np.testing.assert_array_equal(with_scipys(p), values)
    np.testing.assert_allclose(with_scipys.gradient(p), scipys.grad[:, 0, :], rtol=0, atol=1e-12)
    np.testing.assert_allclose(scipys(p), values, rtol=0, atol=1e-15)


def test_calling_conventions_and_shapes_follow_scipy():
    p = random_points(120, 10)
    values = np.column_stack([franke(p), quadratic(p), p[:, 0]])
    ours = ddt.CloughTocher2DInterpolator(p, values)
    scipys = scipy.interpolate.CloughTocher2DInterpolator(p, values)
    x, y = np.linspace(0.2, 0.8, 5)[:, None], np.linspace(0.3, 0.7, 4)[None, :]
    assert ours(x, y).shape == scipys(x, y).shape == (5, 4, 3)
    np.testing.assert_array_equal(ours(x, y), ours((x, y)))
    xi = np.stack(np.broadcast_arrays(x, y), axis=-1)
    np.testing.assert_array_equal(ours(x, y), ours(xi))
    assert ours.gradient(xi).shape == (5, 4, 3, 2)
    assert ours.hessian(xi).shape == (5, 4, 3, 2, 2)
    assert ours.vertex_gradients.shape == (120, 3, 2)
    assert ours.energy.shape == (3,)
    # one column of a multi-column fit is the fit of that column
    single = ddt.CloughTocher2DInterpolator(p, values[:, 1])
    np.testing.assert_array_equal(ours(xi)[..., 1], single(xi))
    assert single(0.5, 0.5).shape == ()
    # points as a tuple of coordinate arrays
    np.testing.assert_array_equal(ddt.CloughTocher2DInterpolator((p[:, 0], p[:, 1]),
                                                                 values[:, 1])(xi), single(xi))


def test_complex_values_are_interpolated_by_parts():
    p = random_points(80, 11)
    re, im = franke(p), quadratic(p)
    f = ddt.CloughTocher2DInterpolator(p, re + 1j * im)
    q = inside_queries(p, 200, 12)
    expected = (ddt.CloughTocher2DInterpolator(p, re)(q)
                + 1j * ddt.CloughTocher2DInterpolator(p, im)(q))
    np.testing.assert_array_equal(f(q), expected)


# --- data-dependent triangulations -------------------------------------------------------------

def triangle_set(triangles):
    return {tuple(sorted(t)) for t in np.asarray(triangles).tolist()}


def test_ddt_lowers_the_energy_and_keeps_a_triangulation_of_the_hull():
    p = random_points(300, 13)
    values = franke(p)
    delaunay = ddt.CloughTocher2DInterpolator(p, values)
    f = ddt.CloughTocher2DInterpolator(p, values, triangulation="ddt")
    s = f.statistics
    assert s["swaps"] > 0 and s["criterion"] == "energy"
    assert s["energy_before"] == delaunay.energy
    assert s["energy_after"] == f.energy < delaunay.energy
    hull = len(scipy.spatial.ConvexHull(p).vertices)
    assert len(f.triangles) == 2 * len(p) - 2 - hull
    assert len(triangle_set(f.triangles)) == len(f.triangles)
    assert delaunay.statistics is None


def test_ddt_from_given_triangles_is_the_ddt_from_the_delaunay_ones():
    # given gradients: an estimate iterated to a tolerance depends on the vertex order in storage
    p = random_points(200, 14)
    values, gradients = franke(p), franke_gradient(p)
    qhull = scipy.spatial.Delaunay(p).simplices  # an independent Delaunay triangulation
    from_given = ddt.data_dependent_triangulation(p, values, gradients, triangles=qhull)
    from_delaunay = ddt.data_dependent_triangulation(p, values, gradients)
    assert from_given["statistics"]["initial_triangulation"] == "given"
    assert from_delaunay["statistics"]["swaps"] > 0
    assert triangle_set(from_given["triangles"]) == triangle_set(from_delaunay["triangles"])
    assert from_given["statistics"]["swaps"] == from_delaunay["statistics"]["swaps"]
    # the same spline, summed over the faces in another order
    assert from_given["energy"] == pytest.approx(from_delaunay["energy"], rel=1e-13)


def test_delaunay_criterion_from_any_triangulation_gives_the_delaunay_triangulation():
    p = random_points(150, 15)
    values = franke(p)
    energy = ddt.data_dependent_triangulation(p, values)
    assert triangle_set(energy["triangles"]) != triangle_set(scipy.spatial.Delaunay(p).simplices)
    back = ddt.data_dependent_triangulation(p, values, criterion="delaunay",
                                            triangles=energy["triangles"])
    assert back["statistics"]["swaps"] > 0
    assert triangle_set(back["triangles"]) == triangle_set(scipy.spatial.Delaunay(p).simplices)


def test_reestimation_keeps_the_round_of_lowest_energy():
    # Renka and Brown's set 1 with Franke's function: the minimum-curvature gradients re-estimated
    # after the first round raise the energy
    path = os.path.join(os.path.dirname(__file__), "..", "..", "test", "data", "franke_100.csv")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    p, values = data[:, :2], data[:, 2]
    f = ddt.CloughTocher2DInterpolator(p, values, gradient_estimator="global-curvature",
                                       triangulation="ddt", reestimate=4)
    s = f.statistics
    after = [r["energy_after"] for r in s["rounds"]]
    assert max(after) > min(after), "the data no longer make a round worse than another"
    assert s["kept_round"] == after.index(min(after)) + 1
    assert s["energy_after"] == min(after) <= s["energy_before"]
    # the interpolator is the kept round's: its energy, computed again, and its triangles are
    # those of a run stopped after that round
    assert f.energy == pytest.approx(s["energy_after"], rel=1e-12)
    shorter = ddt.CloughTocher2DInterpolator(p, values, gradient_estimator="global-curvature",
                                             triangulation="ddt", reestimate=s["kept_round"])
    assert triangle_set(shorter.triangles) == triangle_set(f.triangles)
    np.testing.assert_array_equal(shorter.vertex_gradients, f.vertex_gradients)


@pytest.mark.parametrize("estimator", ["local", "global-curvature"])
def test_reestimation_rounds_lower_the_energy_of_their_own_gradients(estimator):
    p = random_points(300, 24)
    values = franke(p)
    f = ddt.CloughTocher2DInterpolator(p, values, gradient_estimator=estimator,
                                       triangulation="ddt", reestimate=4)
    rounds = f.statistics["rounds"]
    assert 1 < len(rounds) <= 4
    assert all(r["energy_after"] < r["energy_before"] for r in rounds if r["swaps"] > 0)
    assert f.statistics["swaps"] == sum(r["swaps"] for r in rounds)
    if rounds[-1]["swaps"] == 0 and f.statistics["kept_round"] == len(rounds):
        # converged and kept: the gradients are the estimate on the result
        again = ddt.CloughTocher2DInterpolator(p, values, gradient_estimator=estimator,
                                               triangulation=f.triangles)
        # the local fits use nearest neighbours only; the curvature iteration's last digits
        # depend on the order of the vertices in storage
        np.testing.assert_allclose(again.vertex_gradients, f.vertex_gradients, rtol=0,
                                   atol=0 if estimator == "local" else 1e-5)


def test_sliver_circle_ratio_zero_gives_the_plain_minimum_energy_gradients():
    # The plain minimiser has the lowest energy over all gradients: at most that of the exact
    # gradients, and below the default weighted estimate's on random nodes (hull slivers).
    p = random_points(300, 31)
    v = franke(p)
    plain = ddt.CloughTocher2DInterpolator(p, v, gradient_estimator="global-energy",
                                           sliver_circle_ratio=0)
    weighted = ddt.CloughTocher2DInterpolator(p, v, gradient_estimator="global-energy")
    explicit = ddt.CloughTocher2DInterpolator(p, v, gradient_estimator="global-energy",
                                              sliver_circle_ratio=0.01)
    exact = ddt.CloughTocher2DInterpolator(p, v, franke_gradient(p))
    assert plain.energy < weighted.energy
    assert plain.energy <= exact.energy * (1 + 1e-12)
    assert np.array_equal(explicit.vertex_gradients, weighted.vertex_gradients)


@pytest.mark.skipif("DDT_EXE" not in os.environ, reason="the ddt program is not built")
def test_the_module_and_the_ddt_program_build_the_same_ddt(tmp_path):
    p = random_points(250, 16)
    values = franke(p)
    csv = tmp_path / "samples.csv"
    np.savetxt(csv, np.column_stack([p, values]), delimiter=",", header="x,y,f", comments="",
               fmt="%.17g")
    subprocess.run([os.environ["DDT_EXE"], "optimize", "--input", str(csv), "--gradients",
                    "global-curvature", "--triangles-out", str(tmp_path / "t.txt"), "--report",
                    str(tmp_path / "report.json")], check=True, capture_output=True)
    report = json.loads((tmp_path / "report.json").read_text())
    ours = ddt.data_dependent_triangulation(p, values)
    assert ours["statistics"]["swaps"] == report["swaps"]
    assert ours["energy"] == pytest.approx(report["energy"], rel=1e-12)
    tool_triangles = np.loadtxt(tmp_path / "t.txt", dtype=np.int64, delimiter=None, ndmin=2)
    assert triangle_set(ours["triangles"]) == triangle_set(tool_triangles)


# --- inputs ------------------------------------------------------------------------------------

def test_the_callers_arrays_are_never_modified():
    p = random_points(100, 17)
    values, gradients = franke(p), franke_gradient(p)
    q = inside_queries(p, 100, 18)
    copies = [a.copy() for a in (p, values, gradients, q)]
    for a in (p, values, gradients, q):
        a.flags.writeable = False  # a write would raise
    f = ddt.CloughTocher2DInterpolator(p, values, gradients, triangulation="ddt")
    f(q), f.gradient(q), f.hessian(q)
    for a, copy in zip((p, values, gradients, q), copies):
        np.testing.assert_array_equal(a, copy)


@pytest.mark.parametrize("change, message", [
    (lambda p, v: (p[:2], v[:2]), "at least 3 points"),
    (lambda p, v: (np.where(np.arange(len(p))[:, None] == 4, np.nan, p), v),
     "a coordinate of point 4 is nan"),
    (lambda p, v: (p, np.where(np.arange(len(v)) == 6, np.inf, v)), "a value of point 6 is inf"),
    (lambda p, v: (np.vstack([p, p[3]]), np.append(v, 0.0)),
     "point 40 (.*) is an exact duplicate of point 3"),
    (lambda p, v: (np.column_stack([np.arange(5.0), 2 * np.arange(5.0)]), v[:5]),
     "all 5 points are collinear"),
    (lambda p, v: (p[:, :1], v), r"points must have shape \(n, 2\)"),
    (lambda p, v: (p, v[:-1]), "values must have shape"),
    (lambda p, v: (p * 1e-20, v), "outside"),
])
def test_bad_samples_raise_value_error_naming_the_problem(change, message):
    p, v = change(random_points(40, 19), franke(random_points(40, 19)))
    with pytest.raises(ValueError, match=message):
        ddt.CloughTocher2DInterpolator(p, v)


@pytest.mark.parametrize("kwargs, message", [
    ({"gradient_estimator": "nearest"}, "gradient_estimator='nearest' is not one of"),
    ({"triangulation": "ddt", "criterion": "area"}, "criterion='area' is not one of"),
    ({"extrapolation": "cubic"}, "extrapolation='cubic' is not one of"),
    ({"triangulation": "ddt", "aggregation": "l3"}, "aggregation='l3' is not one of"),
    ({"reestimate": 0}, "reestimate must be at least 1"),
    ({"gradient_estimator": "given"}, "needs gradients"),
    ({"gradient_estimator": "global-energy", "sliver_circle_ratio": 0.6},
     r"sliver_circle_ratio must be a circle ratio in \[0, 0.5\]"),
    ({"gradient_estimator": "global-energy", "sliver_circle_ratio": float("nan")},
     r"sliver_circle_ratio must be a circle ratio in \[0, 0.5\]"),
    ({"sliver_circle_ratio": 0.1}, "sliver_circle_ratio is for gradient_estimator='global-energy'"),
])
def test_bad_settings_raise_value_error(kwargs, message):
    p = random_points(30, 20)
    with pytest.raises(ValueError, match=message):
        ddt.CloughTocher2DInterpolator(p, franke(p), **kwargs)


def test_bad_triangles_and_gradients_raise_value_error():
    p = random_points(30, 21)
    v = franke(p)
    delaunay = scipy.spatial.Delaunay(p).simplices
    with pytest.raises(ValueError, match="not a triangulation of the convex hull"):
        ddt.CloughTocher2DInterpolator(p, v, triangulation=delaunay[1:])
    with pytest.raises(ValueError, match="names point 30, but there are 30 points"):
        ddt.CloughTocher2DInterpolator(p, v, triangulation=np.vstack([delaunay, [0, 1, 30]]))
    with pytest.raises(ValueError, match="must be integers"):
        ddt.CloughTocher2DInterpolator(p, v, triangulation=delaunay.astype(float))
    with pytest.raises(ValueError, match=r"gradients must have shape \(30, 2\)"):
        ddt.CloughTocher2DInterpolator(p, v, np.zeros((30, 3)))
    with pytest.raises(ValueError, match="adapts the triangles to one value column"):
        ddt.CloughTocher2DInterpolator(p, np.column_stack([v, v]), triangulation="ddt")


# --- threads -----------------------------------------------------------------------------------

def test_concurrent_calls_give_the_sequential_results():
    p = random_points(2000, 22)
    values = franke(p)
    f = ddt.CloughTocher2DInterpolator(p, values, triangulation="ddt")
    batches = [inside_queries(p, 20000, 23 + i) for i in range(8)]
    sequential = [f(q) for q in batches]
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        concurrent_values = list(pool.map(f, batches))
        built = list(pool.map(
            lambda _: ddt.CloughTocher2DInterpolator(p, values, triangulation="ddt").energy,
            range(4)))
    for a, b in zip(sequential, concurrent_values):
        np.testing.assert_array_equal(a, b)
    assert built == [f.energy] * 4
