# Copyright (c) 2026 The Data_dependent_triangulation authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""ddt.reconstruct, checked against the ddt program (the same stages run by another front end),
closed forms (a plane is reproduced), convergence to the sampled surface, and bad input."""
import concurrent.futures
import json
import os
import subprocess

import numpy as np
import pytest

import ddt


def jittered_grid(k, seed):
    """k x k points of the unit square, each moved by up to a third of the spacing."""
    rng = np.random.default_rng(seed)
    u, v = np.meshgrid(np.arange(k), np.arange(k))
    p = (np.column_stack([u.ravel(), v.ravel()]) + 0.5) / k
    return p + (rng.random(p.shape) - 0.5) * (2 / 3) / k


def paraboloid(p):
    return 0.5 * (p[:, 0] - 0.4) ** 2 + 0.3 * (p[:, 1] - 0.6) ** 2


def cloud(k, seed, height=paraboloid):
    p = jittered_grid(k, seed)
    return np.column_stack([p, height(p)])


def read_off(path):
    """(vertices (V, 3), faces (F, d)) of an OFF file with faces of one degree."""
    words = open(path).read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    numbers = words[4:]
    vertices = np.array(numbers[:3 * nv], dtype=np.float64).reshape(nv, 3)
    rest = numbers[3 * nv:]
    degree = int(rest[0])
    faces = np.array(rest, dtype=np.int64).reshape(nf, degree + 1)[:, 1:]
    return vertices, faces


def canonical(faces):
    """The faces as a sorted set of rows, each rotated to start at its smallest index."""
    rows = [tuple(np.roll(f, -int(np.argmin(f)))) for f in faces]
    return sorted(rows)


@pytest.mark.skipif("DDT_EXE" not in os.environ, reason="the ddt program is not built")
@pytest.mark.parametrize("options", [
    {},
    {"flips": "energy", "surface": "clough-tocher", "surface_samples": 2},
    {"border": "circle", "parameterization": "conformal", "surface": "bspline-fit",
     "control_points": 8},
])
def test_the_module_and_the_program_agree(tmp_path, options):
    points = cloud(18, 1)
    xyz = tmp_path / "cloud.xyz"
    np.savetxt(xyz, points, fmt="%.17g")
    args = [os.environ["DDT_EXE"], "reconstruct", "--input", str(xyz), "--quiet",
            "--report", str(tmp_path / "r.json"), "--mesh-out", str(tmp_path / "mesh.off"),
            "--surface-out", str(tmp_path / "surface.off")]
    for key, value in options.items():
        args += ["--" + key.replace("_", "-"), str(value)]
    subprocess.run(args, check=True)
    program = json.load(open(tmp_path / "r.json"))
    module = ddt.reconstruct(points, **options)
    report = module["report"]
    for key in ("rms_distance", "max_distance"):
        assert report[key] == program[key]
    for stage in ("meshless_parameterization", "mesh_parameterization", "remesh", "surface"):
        for key, value in report[stage].items():
            assert value == pytest.approx(program[stage][key], rel=1e-15, nan_ok=True), (stage, key)
    swaps = report["triangulation"]["edge_swaps"]
    for key, value in program["triangulation"]["edge_swaps"].items():
        assert swaps[key] == pytest.approx(value, rel=1e-15, nan_ok=True), key
    vertices, triangles = read_off(tmp_path / "mesh.off")
    assert np.array_equal(vertices, points)
    assert canonical(triangles) == canonical(module["triangles"])
    surface_vertices, surface_faces = read_off(tmp_path / "surface.off")
    assert np.array_equal(surface_vertices, module["surface"]["vertices"])
    assert np.array_equal(surface_faces, module["surface"]["faces"])


def two_pieces():
    """A paraboloid patch and, 3 units along x, a plane patch, their samples interleaved (labels
    0 and 1)."""
    first, second = cloud(16, 11), cloud(12, 12, height=lambda p: 0.3 * p[:, 0] - 0.2 * p[:, 1])
    second[:, 0] += 3
    points = np.vstack([first, second])
    labels = np.repeat([0, 1], [len(first), len(second)])
    order = np.random.default_rng(13).permutation(len(points))
    return points[order], labels[order]


def test_separate_pieces_are_reconstructed_one_by_one():
    points, labels = two_pieces()
    result = ddt.reconstruct(points)
    # the pieces numbered by their first sample
    expected = labels if labels[0] == 0 else 1 - labels
    assert np.array_equal(result["components"], expected)
    assert np.all(expected[result["triangles"]] == expected[result["triangles"]][:, :1])
    report = result["report"]
    assert report["components"] == 2
    parts = report["component_reports"]
    assert [part["samples"] for part in parts] == [np.sum(expected == c) for c in (0, 1)]
    assert [part["first_sample"] for part in parts] == [np.argmax(expected == c) for c in (0, 1)]
    assert report["max_distance"] == max(part["max_distance"] for part in parts)
    # each piece as it would be alone: its samples in input order give the same surface
    offset = 0
    for c, part in enumerate(parts):
        alone = ddt.reconstruct(points[expected == c])
        assert alone["report"]["rms_distance"] == part["rms_distance"]
        count = len(alone["surface"]["vertices"])
        assert np.array_equal(result["surface"]["vertices"][offset:offset + count],
                              alone["surface"]["vertices"])
        uv = result["parameters"][expected == c]
        assert np.allclose(uv - [part["parameter_offset_u"], 0], alone["parameters"], atol=1e-15)
        assert np.array_equal(result["control_points"][c], alone["control_points"])
        offset += count
    u0, u1 = (result["parameters"][expected == c, 0] for c in (0, 1))
    assert u0.max() < u1.min()


@pytest.mark.skipif("DDT_EXE" not in os.environ, reason="the ddt program is not built")
def test_the_program_reconstructs_the_pieces_as_the_module_does(tmp_path):
    points, _ = two_pieces()
    xyz = tmp_path / "cloud.xyz"
    np.savetxt(xyz, points, fmt="%.17g")
    subprocess.run([os.environ["DDT_EXE"], "reconstruct", "--input", str(xyz), "--quiet",
                    "--report", str(tmp_path / "r.json"), "--mesh-out", str(tmp_path / "mesh.off"),
                    "--uv-out", str(tmp_path / "uv.off"), "--surface-out",
                    str(tmp_path / "surface.off")], check=True)
    program = json.load(open(tmp_path / "r.json"))
    module = ddt.reconstruct(points)
    assert program["components"] == 2
    for key in ("rms_distance", "max_distance"):
        assert program[key] == module["report"][key]
    for mine, theirs in zip(module["report"]["component_reports"], program["component_reports"]):
        for key in ("samples", "first_sample", "parameter_offset_u", "rms_distance"):
            assert mine[key] == theirs[key], key
    vertices, triangles = read_off(tmp_path / "mesh.off")
    assert np.array_equal(vertices, points)
    assert canonical(triangles) == canonical(module["triangles"])
    uv, _ = read_off(tmp_path / "uv.off")
    assert np.array_equal(uv[:, :2], module["parameters"])
    surface_vertices, _ = read_off(tmp_path / "surface.off")
    assert np.array_equal(surface_vertices, module["surface"]["vertices"])


@pytest.mark.parametrize("surface", ["bspline-fit", "bspline-interpolation", "clough-tocher"])
def test_a_plane_is_reproduced(surface):
    """The fit and both interpolants are linear in the data and reproduce constants and the
    identity map: samples of a plane give a surface on that plane, to round-off."""
    def plane(p):
        return 0.3 * p[:, 0] - 0.2 * p[:, 1] + 0.1
    points = cloud(16, 2, plane)
    r = ddt.reconstruct(points, surface=surface)
    s = r["surface"]["vertices"]
    assert len(s) > 100
    np.testing.assert_allclose(s[:, 2], plane(s), rtol=0, atol=1e-12)
    if surface == "clough-tocher":  # the samples are corners of the sampled triangles
        assert r["report"]["max_distance"] < 1e-12
    np.testing.assert_allclose(r["remesh"]["vertices"][:, 2], plane(r["remesh"]["vertices"]),
                               rtol=0, atol=1e-12)


def test_the_surface_converges_to_the_sampled_one():
    """Four times the samples: the largest distance of the B-spline surface to the sampled
    paraboloid (measured vertically at the surface's vertices) falls."""
    errors = []
    for k in (12, 24, 48):
        s = ddt.reconstruct(cloud(k, 3))["surface"]["vertices"]
        inside = np.all((s[:, :2] > 0.1) & (s[:, :2] < 0.9), axis=1)
        errors.append(np.max(np.abs(s[inside, 2] - paraboloid(s[inside]))))
    assert errors[1] < 0.5 * errors[0] and errors[2] < 0.5 * errors[1], errors


def test_the_result_holds_every_stage():
    points = cloud(14, 4)
    r = ddt.reconstruct(points, remesh_resolution=9, surface_samples=5)
    n = len(points)
    assert r["triangles"].shape[1] == 3 and r["triangles"].max() == n - 1
    # a disk triangulation with b border vertices has 2n - b - 2 triangles
    b = r["report"]["triangulation"]["border_vertices"]
    assert len(r["triangles"]) == 2 * n - b - 2
    assert r["parameters"].shape == (n, 2)
    assert np.all((r["parameters"] >= 0) & (r["parameters"] <= 1))
    assert r["remesh"]["vertices"].shape == (81, 3) and r["remesh"]["faces"].shape == (64, 4)
    assert r["surface"]["vertices"].shape == (25, 3)
    assert r["control_points"].ndim == 3 and r["control_points"].shape[2] == 3
    assert r["report"]["triangulation"]["edge_swaps"]["criterion"] == "mean-curvature"
    assert (r["report"]["triangulation"]["edge_swaps"]["cost_after"]
            <= r["report"]["triangulation"]["edge_swaps"]["cost_before"])


def test_noisy_samples_are_smoothed_and_clean_ones_left_alone():
    # Gaussian noise of 0.3 of the spacing (1/30) on z: the estimate is about the noise put in,
    # and the smoothed run's surface is nearer the true paraboloid than the run without it.
    rng = np.random.default_rng(9)
    clean = cloud(30, 8)
    noisy = clean + np.column_stack([np.zeros((900, 2)), 0.01 * rng.standard_normal(900)])
    smoothed = ddt.reconstruct(noisy)
    plain = ddt.reconstruct(noisy, denoise="none")
    d = smoothed["report"]["denoising"]
    assert d["method"] == "auto" and d["smoothed"] and d["probes"] == 900
    assert 0.8 * 0.01 < d["noise_estimate"] < 1.05 * 0.01
    assert d["noise_to_spacing"] > d["threshold"] == 0.1
    assert plain["report"]["denoising"] == {"method": "none", "smoothed": False}

    def off_truth(r):
        v = r["surface"]["vertices"]
        return np.sqrt(np.mean((v[:, 2] - paraboloid(v[:, :2])) ** 2))
    assert off_truth(smoothed) < 0.8 * off_truth(plain)
    kept = ddt.reconstruct(clean)
    assert not kept["report"]["denoising"]["smoothed"]
    assert np.array_equal(kept["surface"]["vertices"],
                          ddt.reconstruct(clean, denoise="none")["surface"]["vertices"])


def with_nan(points, row):
    points[row, 1] = np.nan
    return points


def sphere(n):
    g = np.random.default_rng(5).normal(size=(n, 3))
    return g / np.linalg.norm(g, axis=1)[:, None]


@pytest.mark.parametrize("points, options, message", [
    (sphere(400), {}, "meshless parameterization failed"),
    (np.vstack([cloud(10, 6), cloud(10, 6)[3]]), {}, "point 100 is an exact duplicate of point 3"),
    (with_nan(cloud(10, 6), 4), {}, "a coordinate of point 4 is nan"),
    (cloud(10, 6)[:2], {}, "at least 3 points"),
    (cloud(10, 6)[:, :2], {}, "shape (n, 3)"),
    (cloud(10, 6), {"flips": "delaunay"}, "mean-curvature, gaussian-curvature"),
    (cloud(10, 6), {"border": "circle", "remesh": "grid"}, "cover the unit square"),
    (cloud(10, 6), {"surface": "clough-tocher", "smoothing": 1.0}, "B-spline fit only"),
    (cloud(10, 6), {"smoothing": 1.0, "relative_smoothing": 1.0}, "not both"),
    (cloud(10, 6), {"power": 0.5}, "inverse-distance"),
    (cloud(10, 6), {"neighbours": 2}, "neighbours"),
    (cloud(10, 6), {"denoise": "median"}, "unknown denoise 'median'"),
    (cloud(10, 6), {"denoise_neighbours": 5}, "pre-pass must be between 6 and 200"),
    (cloud(10, 6), {"neighbours": -1}, "non-negative integer"),
])
def test_bad_input_raises_value_error_naming_the_problem(points, options, message):
    with pytest.raises(ValueError) as error:
        ddt.reconstruct(points, **options)
    assert message in str(error.value)


def test_the_input_is_only_read():
    points = cloud(12, 7)
    copy = points.copy()
    points.setflags(write=False)
    ddt.reconstruct(points)
    assert np.array_equal(points, copy)


def test_concurrent_calls_give_the_sequential_results():
    clouds = [cloud(14, seed) for seed in range(4)]
    sequential = [ddt.reconstruct(c)["surface"]["vertices"] for c in clouds]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        threaded = list(pool.map(lambda c: ddt.reconstruct(c)["surface"]["vertices"], clouds))
    for a, b in zip(sequential, threaded):
        assert np.array_equal(a, b)
