# Copyright (c) 2026 The Data_dependent_triangulation authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""C1 Clough-Tocher interpolation on Delaunay and data-dependent triangulations.

A drop-in for ``scipy.interpolate.CloughTocher2DInterpolator`` (same calling conventions), with
a choice of gradient estimators, data-dependent triangulations built by exactly decided edge
swaps, derivatives, Hessians and the thin-plate energy of the spline::

    import numpy as np, ddt
    rng = np.random.default_rng(1)
    points = rng.random((1000, 2))
    values = np.sin(4 * points[:, 0]) * points[:, 1]
    f = ddt.CloughTocher2DInterpolator(points, values, triangulation="ddt")
    f(0.5, 0.5), f.gradient([[0.5, 0.5]]), f.energy, f.statistics["swaps"]

All work runs in C++ without the GIL (the planar interpolator's on all cores; queries on a
surface one at a time); the caller's arrays are copied, never modified. Bad input raises
ValueError with a message that names the problem and the rows.

``reconstruct(points)`` turns a point cloud sampled on a disk-like surface into a triangulation
of the samples, a regular remesh and a smooth B-spline or Clough-Tocher surface, as the
``ddt reconstruct`` program does.
"""

import numpy as np

from . import _ddt

__all__ = ["CloughTocher2DInterpolator", "SurfaceInterpolator", "data_dependent_triangulation",
           "reconstruct", "InputError"]

__version__ = _ddt.__version__

#: Raised for bad points, values, gradients, triangles or settings; a subclass of ValueError.
InputError = _ddt.InputError


def _points_array(points):
    """(n, 2) float64 from an (n, 2) array-like or a tuple (x, y) of 1-D arrays."""
    if isinstance(points, tuple) and len(points) == 2:
        points = np.column_stack([np.asarray(c, dtype=np.float64).ravel() for c in points])
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2:
        raise ValueError(f"points must have shape (n, 2), got {points.shape}")
    return points


def _query_array(args):
    """SciPy's conventions: one (..., 2) array, a tuple (x, y), or x and y; broadcast."""
    if len(args) == 1 and isinstance(args[0], tuple):
        args = args[0]
    if len(args) == 2:
        x, y = np.broadcast_arrays(np.asarray(args[0], dtype=np.float64),
                                   np.asarray(args[1], dtype=np.float64))
        xi = np.stack([x, y], axis=-1)
    elif len(args) == 1:
        xi = np.asarray(args[0], dtype=np.float64)
        if xi.ndim == 0 or xi.shape[-1] != 2:
            raise ValueError(f"query points must have shape (..., 2), got {xi.shape}")
    else:
        raise ValueError(f"give the query points as one (..., 2) array or as x and y, "
                         f"not {len(args)} arrays")
    return xi.shape[:-1], np.ascontiguousarray(xi.reshape(-1, 2))


class CloughTocher2DInterpolator:
    """Piecewise cubic, C1 Clough-Tocher interpolant in 2D.

    Parameters
    ----------
    points : (n, 2) array-like, or a tuple (x, y) of 1-D arrays
        Data point coordinates; no two may be equal, not all may be collinear.
    values : (n, ...) array-like, float or complex
        Data values; every trailing shape is interpolated componentwise.
    gradients : (n, ..., 2) array-like, optional
        Gradients at the data points (then ``gradient_estimator`` is ``"given"``).
    gradient_estimator : {"global-curvature", "local", "global-energy"}, optional
        How to estimate missing gradients: ``"global-curvature"`` (the default) minimizes the
        curvature of the spline over the whole triangulation (Nielson 1983), as SciPy does, solved
        to convergence; ``"local"`` fits weighted quadratics to nearby points (Renka 1984);
        ``"global-energy"`` minimizes the thin-plate energy of the Clough-Tocher spline itself,
        with hull slivers (circle ratio below ``sliver_circle_ratio``) weighted down.
    sliver_circle_ratio : float, optional
        For ``gradient_estimator="global-energy"``: a triangle whose circle ratio (inradius over
        circumradius, 1/2 for an equilateral one) is below this enters the energy that chooses
        the gradients with the weight (ratio / sliver_circle_ratio)^3 (default 0.01; 0: every
        triangle with weight 1, the plain minimum-energy gradients, matplotlib's ``min_E``).
    triangulation : "delaunay", "ddt" or (t, 3) array of int
        The Delaunay triangulation; a data-dependent one (edge swaps from the Delaunay
        triangulation that lower ``criterion``, decided exactly; one value column only); or the
        given triangles (rows of ``points``, covering the convex hull).
    initial_triangles : (t, 3) array of int, optional
        For ``triangulation="ddt"``: start from these triangles instead of the Delaunay ones.
    criterion : {"energy", "delaunay", "abn", "jnd", "dlp", "sco"}
        For ``triangulation="ddt"``: the thin-plate energy of the spline (Sharma and Sha), or a
        cost of Dyn, Levin and Rippa (1990) on the piecewise linear interpolant.
    aggregation : {"l1", "l2", "minimax"}
        How the Dyn-Levin-Rippa edge costs are summed.
    max_swaps : int, optional
        At most this many swaps in all.
    reestimate : int
        Flip passes, re-estimating the gradients on the new triangulation between them; the
        pass of lowest energy is kept (``statistics["kept_round"]``, counted from 1).
    extrapolation : None or "linear"
        Outside the convex hull: ``fill_value`` (None), or the linear Taylor polynomial of the
        spline at the nearest boundary point.
    fill_value : float
        The value outside the convex hull (default NaN), also for gradients and Hessians.
    """

    def __init__(self, points, values, gradients=None, *, gradient_estimator=None,
                 sliver_circle_ratio=None, triangulation="delaunay", initial_triangles=None,
                 criterion="energy",
                 aggregation="l1", max_swaps=None, reestimate=1, extrapolation=None,
                 fill_value=np.nan):
        self.points = _points_array(points)
        values = np.asarray(values)
        if values.ndim == 0 or values.shape[0] != self.points.shape[0]:
            raise ValueError(f"values must have shape ({self.points.shape[0]}, ...), one row per "
                             f"point, got {values.shape}")
        self.values = values
        self.values_shape = values.shape[1:]
        self.is_complex = np.iscomplexobj(values)
        self.fill_value = fill_value
        columns = values.reshape(values.shape[0], -1)
        if self.is_complex:
            columns = np.column_stack([columns.real, columns.imag])
        columns = np.ascontiguousarray(columns, dtype=np.float64)
        settings = _ddt.FitSettings()
        if gradients is not None:
            gradients = self._gradient_columns(gradients)
        settings.gradient_estimator = (gradient_estimator if gradient_estimator is not None else
                                       "given" if gradients is not None else "global-curvature")
        if sliver_circle_ratio is not None:
            if settings.gradient_estimator != "global-energy":
                raise ValueError("sliver_circle_ratio is for gradient_estimator='global-energy'")
            settings.sliver_circle_ratio = float(sliver_circle_ratio)
        given_triangles = initial_triangles
        if isinstance(triangulation, str):
            settings.triangulation = triangulation
        else:
            if initial_triangles is not None:
                raise ValueError("initial_triangles is for triangulation='ddt'; the triangles "
                                 "are given already")
            given_triangles, settings.triangulation = triangulation, "given"
        if given_triangles is not None:
            given_triangles = np.asarray(given_triangles)
            if given_triangles.dtype.kind not in "iu":
                raise ValueError(f"triangles must be integers (rows of points), got "
                                 f"{given_triangles.dtype}")
            given_triangles = np.ascontiguousarray(given_triangles, dtype=np.int64)
        settings.criterion = criterion
        settings.aggregation = aggregation
        settings.extrapolation = "none" if extrapolation is None else extrapolation
        settings.max_swaps = None if max_swaps is None else int(max_swaps)
        settings.reestimate = int(reestimate)
        self._fit = _ddt.PlanarFit(self.points, columns, gradients, settings, given_triangles)

    def _gradient_columns(self, gradients):
        gradients = np.asarray(gradients)
        expected = self.values.shape + (2,)
        if gradients.shape != expected:
            raise ValueError(f"gradients must have shape {expected} (values' shape and 2), "
                             f"got {gradients.shape}")
        g = gradients.reshape(gradients.shape[0], -1, 2)
        if self.is_complex or np.iscomplexobj(gradients):
            g = np.concatenate([g.real, g.imag], axis=1)
        return np.ascontiguousarray(g, dtype=np.float64)

    def _unpack(self, flat, shape, extra=()):
        """(k, columns, *extra) to shape + values_shape + extra, complex parts rejoined."""
        if self.is_complex:
            half = flat.shape[1] // 2
            flat = flat[:, :half] + 1j * flat[:, half:]
        return flat.reshape(shape + self.values_shape + extra)

    def __call__(self, *args):
        """Values at the query points: ``f(xi)`` with xi (..., 2), ``f(x, y)`` or ``f((x, y))``;
        the result has shape xi.shape[:-1] + values.shape[1:]."""
        shape, xi = _query_array(args)
        return self._unpack(self._fit.evaluate(xi, float(self.fill_value)), shape)

    def gradient(self, *args):
        """Gradients (..., *values.shape[1:], 2) at the query points."""
        shape, xi = _query_array(args)
        _, g, _ = self._fit.evaluate_jets(xi, float(self.fill_value))
        return self._unpack(g, shape, (2,))

    def hessian(self, *args):
        """Hessians (..., *values.shape[1:], 2, 2) at the query points (zero where extrapolated
        linearly)."""
        shape, xi = _query_array(args)
        _, _, h = self._fit.evaluate_jets(xi, float(self.fill_value))
        return self._unpack(h, shape, (2, 2))

    @property
    def triangles(self):
        """(t, 3) rows of ``points``, counter-clockwise."""
        return self._fit.triangles

    @property
    def vertex_gradients(self):
        """The gradients at the data points that the spline uses, (n, *values.shape[1:], 2)."""
        return self._unpack(self._fit.vertex_gradients, (self.points.shape[0],), (2,))

    @property
    def energy(self):
        """Thin-plate energy of the spline (of each value component; real and imaginary parts
        added for complex values)."""
        e = np.asarray(self._fit.energies)
        if self.is_complex:
            half = e.shape[0] // 2
            e = e[:half] + e[half:]
        return float(e[0]) if self.values_shape == () else e.reshape(self.values_shape)

    @property
    def gradient_status(self):
        """The estimator's status per value column ("ok", "not_converged", ...); empty for given
        gradients."""
        return list(self._fit.gradient_status)

    @property
    def statistics(self):
        """What the edge swaps did (``triangulation="ddt"``), else None."""
        return self._fit.statistics


def data_dependent_triangulation(points, values, gradients=None, *, criterion="energy",
                                 gradient_estimator=None, triangles=None, aggregation="l1",
                                 max_swaps=None, reestimate=1):
    """A data-dependent triangulation of scattered data (one value per point).

    Starts from the Delaunay triangulation, or from ``triangles`` ((t, 3) rows of ``points``
    covering the convex hull), and swaps edges while ``criterion`` drops; every decision is exact.
    Returns a dict: ``triangles`` (t, 3), ``gradients`` (n, 2) at the end, ``energy`` (thin-plate
    energy of the final spline) and ``statistics`` (swaps, evaluations, energies per round, ...).
    """
    values = np.asarray(values)
    if values.ndim != 1:
        raise ValueError(f"values must have shape (n,), one value per point, got {values.shape}")
    f = CloughTocher2DInterpolator(points, values, gradients, gradient_estimator=gradient_estimator,
                                   triangulation="ddt", initial_triangles=triangles,
                                   criterion=criterion,
                                   aggregation=aggregation, max_swaps=max_swaps,
                                   reestimate=reestimate)
    return {"triangles": f.triangles, "gradients": f.vertex_gradients, "energy": f.energy,
            "statistics": f.statistics}


class SurfaceInterpolator:
    """C1 Clough-Tocher spline on a triangle mesh in R^3 (Sharma and Sha: each triangle carries
    the element in its own plane, no projection).

    Parameters
    ----------
    points : (n, 3) array-like
        The vertices; no two equal.
    triangles : (t, 3) array of int
        Rows of ``points``: a manifold, consistently oriented mesh of proper triangles that uses
        every point.
    values : (n, ...) array-like, optional
        Data at the vertices, interpolated componentwise. Without values the surface itself is
        interpolated: its coordinates, with the projectors I - n n^T of the vertex normals as
        gradients, make a C1 surface through the points.
    gradients : (n, ..., 3) array-like, optional
        Gradients of the values at the vertices; without them they are fitted in the tangent
        planes (quadratic fits over the vertices' 2-rings).

    Queries are evaluated at their closest point of the mesh; calls on one object are serialised.
    """

    def __init__(self, points, triangles, values=None, gradients=None):
        self.points = np.asarray(points, dtype=np.float64)
        if self.points.ndim != 2 or self.points.shape[1] != 3:
            raise ValueError(f"points must have shape (n, 3), got {self.points.shape}")
        triangles = np.asarray(triangles)
        if triangles.ndim != 2 or triangles.shape[1] != 3 or triangles.dtype.kind not in "iu":
            raise ValueError(f"triangles must be integers of shape (t, 3), got "
                             f"{triangles.dtype} {triangles.shape}")
        n = self.points.shape[0]
        self.values_shape = None
        columns = None
        if values is not None:
            values = np.asarray(values, dtype=np.float64)
            if values.ndim == 0 or values.shape[0] != n:
                raise ValueError(f"values must have shape ({n}, ...), got {values.shape}")
            self.values_shape = values.shape[1:]
            columns = np.ascontiguousarray(values.reshape(n, -1))
            if gradients is not None:
                gradients = np.asarray(gradients, dtype=np.float64)
                if gradients.shape != values.shape + (3,):
                    raise ValueError(f"gradients must have shape {values.shape + (3,)}, got "
                                     f"{gradients.shape}")
                gradients = np.ascontiguousarray(gradients.reshape(n, -1, 3))
        elif gradients is not None:
            raise ValueError("gradients without values: the surface itself takes its gradients "
                             "from the vertex normals")
        self._fit = _ddt.SurfaceFit(np.ascontiguousarray(self.points),
                                    np.ascontiguousarray(triangles, dtype=np.int64), columns,
                                    gradients)

    def _shape(self):
        return (3,) if self.values_shape is None else self.values_shape

    def __call__(self, xi):
        """The spline at the closest point of the mesh to each query (..., 3): values
        (..., *values.shape[1:]), or points of the smooth surface (..., 3) without values."""
        return self.evaluate(xi)[0]

    def evaluate(self, xi):
        """(values, distances): as ``__call__``, and each query's distance to the mesh."""
        xi = np.asarray(xi, dtype=np.float64)
        if xi.ndim == 0 or xi.shape[-1] != 3:
            raise ValueError(f"query points must have shape (..., 3), got {xi.shape}")
        values, squared = self._fit.evaluate(np.ascontiguousarray(xi.reshape(-1, 3)))
        return (values.reshape(xi.shape[:-1] + self._shape()),
                np.sqrt(squared).reshape(xi.shape[:-1]))

    @property
    def energy(self):
        """Thin-plate energy (of each value component; of the surface: the sum over the three
        coordinates)."""
        e = np.asarray(self._fit.energies)
        if self.values_shape is None:
            return float(e[0])
        return float(e[0]) if self.values_shape == () else e.reshape(self.values_shape)

    def sample(self, subdivisions=8):
        """The spline sampled with each triangle split into subdivisions^2: (points (V, 3),
        triangles (F, 3), values (V, ...) or None for the surface itself)."""
        points, triangles, values = self._fit.sample(int(subdivisions))
        if values is not None:
            values = values.reshape((len(points),) + self.values_shape)
        return points, triangles, values

    @property
    def vertex_gradients(self):
        """The gradients used at the vertices, (n, *values.shape[1:], 3); None for the surface."""
        if self.values_shape is None:
            return None
        g = self._fit.vertex_gradients
        return g.reshape((self.points.shape[0],) + self.values_shape + (3,))

    @property
    def gradient_status(self):
        """The tangent-plane fits' status per value column; empty for given gradients."""
        return list(self._fit.gradient_status)


def _count(name, value):
    """A non-negative integer option; None means the library's default (0)."""
    if value is None:
        return 0
    if isinstance(value, bool) or int(value) != value or value < 0:
        raise ValueError(f"{name} must be a non-negative integer, got {value!r}")
    return int(value)


def reconstruct(points, *, denoise="auto", denoise_neighbours=24, neighbours=16,
                weights="shape-preserving", power=1.0, border="square",
                flips="mean-curvature", parameterization="mean-value", remesh=None,
                remesh_resolution=None, area_smoothing=0, surface="bspline-fit",
                control_points=None, smoothing=None, relative_smoothing=None,
                surface_samples=None):
    """A smooth surface from a point cloud sampled on a disk-like surface (Hormann's pipeline).

    The stages and the options are those of ``ddt reconstruct`` (see ``ddt reconstruct
    --help``): (0) with noisy samples, CGAL's jet smoothing of them (``denoise``: "auto", when
    local jet fits find noise of at least 0.1 of the sample spacing, "jet" always, "none";
    ``denoise_neighbours``), (1) a meshless parameterization of the samples (Floater-Reimers;
    ``neighbours``, ``weights``, ``power``, ``border``), (2) the Delaunay triangulation of the
    parameter points lifted to the samples, (3) edge swaps lowering a discrete curvature or the
    Clough-Tocher energy (``flips``: "mean-curvature", "gaussian-curvature",
    "absolute-curvature", "total-curvature", "energy", "none"), (4) a mesh parameterization
    through CGAL (``parameterization``: "mean-value", "tutte", "conformal", "authalic",
    "iterative-authalic", "lscm", "arap"), (5) a regular remesh in the parameter domain
    (``remesh``: "grid", "subdivision", "triangle"; ``remesh_resolution``,
    ``area_smoothing``), (6) a smooth surface (``surface``: "bspline-fit", "bspline-interpolation",
    "clough-tocher"; ``control_points``, ``smoothing`` or ``relative_smoothing``,
    ``surface_samples``). None means the program's default.

    A cloud of several separate pieces (the connected components of the graph of each sample's
    ``neighbours`` nearest samples) is reconstructed piece by piece, and the pieces' meshes are
    joined: the rows of ``"triangles"`` and ``"parameters"`` still refer to the rows of
    ``points``, the pieces' parameter domains lie side by side along u.

    Parameters
    ----------
    points : (n, 3) array-like
        The samples: finite, pairwise distinct, of disk-like surfaces (one border each).

    Returns
    -------
    dict
        ``"triangles"`` (t, 3): the optimized triangulation of the samples (rows of ``points``);
        ``"parameters"`` (n, 2): the mesh parameterization of each sample;
        ``"components"`` (n,): the piece of each sample (0 for the piece of the first sample,
        pieces numbered by their first sample);
        ``"remesh"`` and ``"surface"``: dicts of ``"vertices"`` (V, 3) and ``"faces"`` (F, 3) or
        (F, 4) (the grid remesh has quads), the pieces one after the other;
        ``"control_points"`` (nu, nv, 3) of the B-spline or None, a list of those for several
        pieces; ``"report"``: the numbers of each stage, named as in the program's JSON report
        (``rms_distance`` and ``max_distance`` of the samples to the sampled surface,
        ``components``, ...; for several pieces the distances and ``component_reports``, one
        report per piece with its ``samples`` and ``first_sample``).

    Raises
    ------
    ValueError
        Bad samples (NaN, duplicates, too few), unknown or incompatible options, or a stage that
        fails (a closed surface or one with holes: "meshless parameterization failed ...",
        after "component 2 of 3 (...): " when the cloud has several pieces).
    """
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"points must have shape (n, 3), got {points.shape}")
    settings = _ddt.ReconstructionSettings()
    settings.denoise = str(denoise)
    settings.denoise_neighbours = _count("denoise_neighbours", denoise_neighbours)
    settings.neighbours = _count("neighbours", neighbours)
    settings.weights = str(weights)
    settings.power = float(power)
    settings.border = str(border)
    settings.flips = str(flips)
    settings.parameterization = str(parameterization)
    settings.remesh = "" if remesh is None else str(remesh)
    settings.remesh_resolution = _count("remesh_resolution", remesh_resolution)
    settings.area_smoothing = _count("area_smoothing", area_smoothing)
    settings.surface = str(surface)
    settings.control_points = _count("control_points", control_points)
    settings.smoothing = None if smoothing is None else float(smoothing)
    settings.relative_smoothing = None if relative_smoothing is None else float(relative_smoothing)
    settings.surface_samples = _count("surface_samples", surface_samples)
    return _ddt.reconstruct(np.ascontiguousarray(points), settings)
