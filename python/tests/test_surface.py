# Copyright (c) 2026 The Data_dependent_triangulation authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""ddt.SurfaceInterpolator, checked against the planar interpolator (another element's code),
rigid motions, closed forms and the mesh rules."""
import concurrent.futures

import numpy as np
import pytest
import scipy.spatial

import ddt
from test_interpolator import franke, franke_gradient, inside_queries, random_points


def planar_mesh(n, seed):
    """Random points of the unit square, their Delaunay triangles counter-clockwise."""
    p = random_points(n, seed)
    t = scipy.spatial.Delaunay(p).simplices.copy()
    a = p[t]
    clockwise = np.cross(a[:, 1] - a[:, 0], a[:, 2] - a[:, 0]) < 0
    t[clockwise] = t[clockwise][:, ::-1]
    return p, t


def lifted(p):
    return np.column_stack([p, np.zeros(len(p))])


def rotation(seed):
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def test_a_planar_mesh_gives_the_planar_spline():
    p, t = planar_mesh(200, 30)
    f, g = franke(p), franke_gradient(p)
    surface = ddt.SurfaceInterpolator(lifted(p), t, f, np.column_stack([g, np.zeros(len(p))]))
    plane = ddt.CloughTocher2DInterpolator(p, f, g, triangulation=t)
    q = inside_queries(p, 2000, 31)
    np.testing.assert_allclose(surface(lifted(q)), plane(q), rtol=0, atol=1e-12)
    assert surface.energy == pytest.approx(plane.energy, rel=1e-12)
    values, distances = surface.evaluate(lifted(q) + [0, 0, 0.25])
    np.testing.assert_allclose(values, plane(q), rtol=0, atol=1e-12)
    np.testing.assert_allclose(distances, 0.25, rtol=1e-15)


def test_values_and_energy_are_invariant_under_rigid_motions():
    p, t = planar_mesh(150, 32)
    f, g = franke(p), np.column_stack([franke_gradient(p), np.zeros(len(p))])
    bump = 0.1 * np.sin(3 * p[:, 0]) * np.cos(2 * p[:, 1])  # a curved surface
    points = np.column_stack([p, bump])
    R, shift = rotation(33), np.array([0.3, -2.0, 5.0])
    reference = ddt.SurfaceInterpolator(points, t, f, g)
    moved = ddt.SurfaceInterpolator(points @ R.T + shift, t, f, g @ R.T)
    q = lifted(inside_queries(p, 500, 34))
    np.testing.assert_allclose(moved(q @ R.T + shift), reference(q), rtol=0, atol=1e-10)
    assert moved.energy == pytest.approx(reference.energy, rel=1e-9)


def test_tangent_plane_fits_reproduce_a_quadratic_on_a_tilted_plane():
    p, t = planar_mesh(300, 35)
    R = rotation(36)
    points = lifted(p) @ R.T
    u, v = p[:, 0], p[:, 1]  # the in-plane coordinates
    quadratic = 0.5 + u - 2 * v + 1.5 * u * u - u * v + 0.25 * v * v
    f = ddt.SurfaceInterpolator(points, t, quadratic)
    assert f.gradient_status == ["ok"]
    q = inside_queries(p, 1000, 37)
    qu, qv = q[:, 0], q[:, 1]
    expected = 0.5 + qu - 2 * qv + 1.5 * qu * qu - qu * qv + 0.25 * qv * qv
    np.testing.assert_allclose(f(lifted(q) @ R.T), expected, rtol=0, atol=1e-9)


def test_the_surface_itself_passes_through_its_points_and_a_plane_stays_a_plane():
    p, t = planar_mesh(120, 38)
    R, shift = rotation(39), np.array([1.0, 2.0, 3.0])
    points = lifted(p) @ R.T + shift
    s = ddt.SurfaceInterpolator(points, t)
    np.testing.assert_allclose(s(points), points, rtol=0, atol=1e-12)
    # coordinates linear on the plane: zero up to the rounding of the normals (the same mesh
    # lifted by 0.1 sin(3x) gives 3.2e3)
    assert s.energy == pytest.approx(0, abs=1e-12)
    sampled, triangles, values = s.sample(3)
    assert values is None and len(triangles) == 9 * len(t)
    normal = R[:, 2]
    np.testing.assert_allclose((sampled - shift) @ normal, 0, atol=1e-12)


def test_several_value_columns_are_the_single_column_fits():
    p, t = planar_mesh(100, 40)
    points = np.column_stack([p, 0.2 * p[:, 0] * p[:, 1]])
    values = np.column_stack([franke(p), p[:, 0] ** 2])
    both = ddt.SurfaceInterpolator(points, t, values)
    q = lifted(inside_queries(p, 300, 41))
    for j in range(2):
        np.testing.assert_array_equal(both(q)[:, j], ddt.SurfaceInterpolator(points, t,
                                                                             values[:, j])(q))
    sampled, triangles, sampled_values = both.sample(2)
    assert sampled_values.shape == (len(sampled), 2)
    assert both.vertex_gradients.shape == (100, 2, 3)


def test_bad_meshes_raise_value_error_naming_the_problem():
    p, t = planar_mesh(30, 42)
    x = lifted(p)
    f = franke(p)
    cases = [
        (np.vstack([x, x[5]]), t, np.append(f, 0), "point 30 is an exact duplicate of point 5"),
        (x, np.vstack([t, [0, 1, 30]]), f, "names point 30, but there are 30 points"),
        (x, np.vstack([t, [0, 1, 1]]), f, "repeats a point"),
        (x, t[1:], f, None),  # fewer triangles: fine if every point is still used
        (x, t[:, ::-1][:1].tolist() + t[1:].tolist(), f, "not a manifold, consistently oriented"),
        (np.where(np.arange(30)[:, None] == 3, np.nan, x), t, f, "a coordinate of point 3 is nan"),
        (x, t, np.where(np.arange(30) == 2, np.inf, f), "a value of point 2 is inf"),
    ]
    for points, triangles, values, message in cases:
        if message is None:
            continue
        with pytest.raises(ValueError, match=message):
            ddt.SurfaceInterpolator(points, triangles, values)
    unused = np.vstack([x, [[5.0, 5.0, 5.0]]])
    with pytest.raises(ValueError, match="point 30 is in no triangle"):
        ddt.SurfaceInterpolator(unused, t, np.append(f, 0))
    flat = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]])
    with pytest.raises(ValueError, match="triangle 0 has collinear vertices"):
        ddt.SurfaceInterpolator(flat, [[0, 1, 2], [0, 2, 3]], np.zeros(4))
    with pytest.raises(ValueError, match=r"points must have shape \(n, 3\)"):
        ddt.SurfaceInterpolator(p, t, f)
    with pytest.raises(ValueError, match="gradients without values"):
        ddt.SurfaceInterpolator(x, t, None, np.zeros((30, 3)))


def test_concurrent_queries_give_the_sequential_results():
    p, t = planar_mesh(500, 43)
    points = np.column_stack([p, 0.1 * np.sin(4 * p[:, 0])])
    f = ddt.SurfaceInterpolator(points, t, franke(p))
    batches = [lifted(inside_queries(p, 3000, 44 + i)) for i in range(6)]
    sequential = [f(q) for q in batches]
    with concurrent.futures.ThreadPoolExecutor(max_workers=3) as pool:
        for a, b in zip(sequential, pool.map(f, batches)):
            np.testing.assert_array_equal(a, b)
