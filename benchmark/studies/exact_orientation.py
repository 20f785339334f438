"""Exact orientation tests on double coordinates, shared by the harness (which grid points lie
inside the hull) and the robustness study (inverted triangles, points strictly inside the hull).

A floating-point filter (Shewchuk's static bound for the 2D orientation determinant, no underflow
assumed) decides most signs; the uncertain ones are recomputed with fractions.Fraction on the
doubles, which is exact.
"""
import fractions

import numpy as np

ORIENTATION_ERROR_BOUND = 3.3306690738754716e-16  # Shewchuk's ccwerrboundA, (3 + 16 eps) eps


def orientation_signs(a, b, c):
    """Exact sign (+1 counter-clockwise, 0 collinear, -1 clockwise) of the triangles (a, b, c),
    each an (m, 2) array (or broadcastable to one)."""
    a, b, c = np.broadcast_arrays(*(np.asarray(p, dtype=float) for p in (a, b, c)))
    left = (a[:, 0] - c[:, 0]) * (b[:, 1] - c[:, 1])
    right = (a[:, 1] - c[:, 1]) * (b[:, 0] - c[:, 0])
    determinant = left - right
    signs = np.sign(determinant).astype(int)
    uncertain = np.abs(determinant) <= ORIENTATION_ERROR_BOUND * (np.abs(left) + np.abs(right))
    for i in np.flatnonzero(uncertain):
        (ax, ay), (bx, by), (cx, cy) = (map(fractions.Fraction, p[i]) for p in (a, b, c))
        exact = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx)
        signs[i] = (exact > 0) - (exact < 0)
    return signs


def inside_convex_polygon(polygon, points, strictly):
    """Mask of the points (m, 2) inside the convex polygon (counter-clockwise vertices): on its
    boundary counts as inside unless `strictly`."""
    points = np.asarray(points, dtype=float)
    inside = np.full(len(points), len(polygon) >= 3)
    for start, end in zip(polygon, np.roll(polygon, -1, axis=0)):
        candidates = np.flatnonzero(inside)
        signs = orientation_signs(start[None], end[None], points[candidates])
        inside[candidates] = signs > 0 if strictly else signs >= 0
    return inside
