"""The peers (SciPy, matplotlib) on degenerate data: what they raise, drop, or get wrong.

For one peer and one data set (a `degenerate_data.Case`, or any (x, y, f, ...) tuple),
`run_peer_case` builds the interpolant in a child process (multiprocessing, forked from a fork
server), so that a crash or a hang is recorded as a signal or a timeout instead of ending the
study, and measures:

- the exception, if any (type and message) and the stage that raised it;
- how many input sites no triangle references (Qhull may leave points out without a word);
- how many triangles have orientation <= 0, decided exactly (fractions.Fraction on the doubles;
  both SciPy and matplotlib return counterclockwise triangles, so any such triangle is invalid);
- NaN/inf (or masked) values at the sites and at the query set below;
- the largest |s - f| at the sites (an interpolant reproduces its data: a large value means a site
  was dropped or a duplicate merged) and how many sites are off by more than SITE_TOLERANCE;
- the largest and the RMS error against the true function at the query set;
- how many entries of the caller's value array the peer overwrote (matplotlib 3.6 renumbers the
  values in place when the triangulation leaves nodes out; errors are measured against a copy);
- warnings raised, and the construction seconds.

Two query sets, neither built with Qhull, so they do not depend on the peer under test:
'midpoints', the midpoint of each site and its nearest distinct site (a nearest-neighbour edge is
always a Delaunay edge; k-d tree), and 'grid', a 65 x 65 grid over the bounding box. Of both only
the points strictly inside the convex hull of the sites are kept (exact test: midpoints of hull
edges, rounded, may fall outside), so every NaN there is a defect.

Peers: scipy-ct (CloughTocher2DInterpolator, defaults), scipy-ct-rescale (rescale=True),
scipy-linear (LinearNDInterpolator), mpl-min_E and mpl-geom (Triangulation + CubicTriInterpolator).
`build_peer` and `run_in_child` are shared with performance_peers.py.
"""
import multiprocessing
import signal
import time
import warnings
from typing import Callable, NamedTuple

import numpy as np

from exact_orientation import inside_convex_polygon, orientation_signs

try:  # imported here so that the construction times do not include the import
    import scipy.interpolate as scipy_interpolate
    from scipy.spatial import cKDTree
except ImportError as missing:
    scipy_interpolate = cKDTree = missing
try:
    import matplotlib.tri as matplotlib_tri
except ImportError as missing:
    matplotlib_tri = missing

PEERS = ("scipy-ct", "scipy-ct-rescale", "scipy-linear", "mpl-min_E", "mpl-geom")
SITE_TOLERANCE = 1e-6  # |s - f| above this at a site counts as a wrong value (data are O(1))
MESSAGE_LENGTH = 160
QUERY_SETS = ("midpoints", "grid")
GRID_SIDE = 65
CHILD_EXIT_WAIT_S = 30.0  # after answering, a child gets this long to exit before it is killed


class Peer(NamedTuple):
    evaluate: Callable  # evaluate(q) for q of shape (m, 2) -> float array, NaN where undefined
    triangles: np.ndarray  # (k, 3) vertex indices into the input sites


def _require(module):
    """Raise the ImportError kept in place of a peer's module that is absent."""
    if isinstance(module, ImportError):
        raise module


def build_peer(peer, x, y, f):
    """Construct `peer` on the sites (x, y) with values f: the timed 'construction' step."""
    if peer.startswith("scipy-"):
        _require(scipy_interpolate)
        kind = (scipy_interpolate.LinearNDInterpolator if peer == "scipy-linear"
                else scipy_interpolate.CloughTocher2DInterpolator)
        interpolant = kind(np.column_stack([x, y]), f, rescale=(peer == "scipy-ct-rescale"))
        return Peer(interpolant, interpolant.tri.simplices)
    if peer.startswith("mpl-"):
        _require(matplotlib_tri)
        triangulation = matplotlib_tri.Triangulation(x, y)
        kind = peer[len("mpl-"):]
        interpolant = matplotlib_tri.CubicTriInterpolator(triangulation, f, kind=kind)

        def evaluate(q):
            return np.ma.filled(interpolant(q[:, 0], q[:, 1]).astype(float), np.nan)
        return Peer(evaluate, triangulation.triangles)
    raise ValueError(f"unknown peer {peer!r}; known: {', '.join(PEERS)}")


# --- child processes -----------------------------------------------------------------------------

def _child_main(connection, function, args):
    try:
        connection.send(("ok", function(*args)))
    except BaseException as error:  # report anything, the parent decides
        connection.send(("exception", describe_exception(error)))
    finally:
        connection.close()


def describe_exception(error):
    """'Type: first line of the message', shortened for a CSV cell."""
    lines = str(error).strip().splitlines()
    return f"{type(error).__name__}: {lines[0] if lines else ''}"[:MESSAGE_LENGTH]


def _child_context():
    """A fork server with the peers imported once: each child is forked from it (cheap), never
    from the caller, whose threads (BLAS) would make a plain fork unsafe."""
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["numpy", "scipy.spatial", "scipy.interpolate",
                                    "matplotlib.tri", __name__])
    return context


def run_in_child(function, args, timeout_s):
    """Run function(*args) in a child process; returns (status, value).

    status is 'ok' (value = the result), 'exception' (value = its description), 'timeout',
    'signal SIGxxx' or 'exit N' (value = None). `function` must be a module-level function.
    """
    context = _child_context()
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(target=_child_main, args=(sender, function, args))
    process.start()
    sender.close()
    status, value = "timeout", None
    if receiver.poll(timeout_s):
        try:
            status, value = receiver.recv()
        except EOFError:  # the child died before answering
            status = None
    process.join(0 if status == "timeout" else CHILD_EXIT_WAIT_S)
    if process.is_alive():
        process.kill()
        process.join()
    if status is None:
        code = process.exitcode
        status = f"signal {signal.Signals(-code).name}" if code < 0 else f"exit {code}"
    return status, value


# --- what is measured ----------------------------------------------------------------------------

def nonpositive_triangles(x, y, triangles):
    """Number of triangles whose orientation, computed exactly, is <= 0."""
    sites = np.column_stack([x, y])
    a, b, c = (sites[triangles[:, k]] for k in range(3))
    return int(np.count_nonzero(orientation_signs(a, b, c) <= 0)) if len(triangles) else 0


def convex_hull(sites):
    """Vertices of the convex hull, counterclockwise, without collinear ones (Andrew's monotone
    chain with exact orientations)."""
    ordered = np.unique(sites, axis=0)  # sorted by x, then y
    if len(ordered) < 3:
        return ordered

    def chain(points):
        kept = []
        for p in points:
            while len(kept) >= 2 and orientation_signs(
                    kept[-2][None], kept[-1][None], p[None])[0] <= 0:
                kept.pop()
            kept.append(p)
        return kept[:-1]
    return np.array(chain(ordered) + chain(ordered[::-1]))


def nearest_neighbour_midpoints(sites):
    """Midpoint of every distinct site and its nearest distinct site (a Delaunay edge)."""
    _require(cKDTree)
    unique_sites = np.unique(sites, axis=0)
    index = cKDTree(unique_sites).query(unique_sites, k=2)[1]
    return 0.5 * (unique_sites + unique_sites[index[:, 1]])


def bounding_box_grid(sites, points_per_side=GRID_SIDE):
    """A regular grid over the bounding box of the sites."""
    low, high = sites.min(axis=0), sites.max(axis=0)
    gx, gy = np.meshgrid(np.linspace(low[0], high[0], points_per_side),
                         np.linspace(low[1], high[1], points_per_side))
    return np.column_stack([gx.ravel(), gy.ravel()])


def hull_query_sets(x, y):
    """The query sets, name -> (m, 2) points strictly inside the convex hull of the sites (exact
    test): 'midpoints' of nearest-neighbour edges and a 'grid' over the bounding box."""
    sites = np.column_stack([x, y])
    if len(np.unique(sites, axis=0)) < 3:
        return {name: np.empty((0, 2)) for name in QUERY_SETS}
    hull = convex_hull(sites)
    candidates = {"midpoints": nearest_neighbour_midpoints(sites), "grid": bounding_box_grid(sites)}
    return {name: points[inside_convex_polygon(hull, points, strictly=True)] for name, points in candidates.items()}


def unique_site_mask(x, y):
    """Mask of the sites whose coordinates occur only once."""
    inverse, counts = np.unique(np.column_stack([x, y]), axis=0, return_inverse=True,
                                return_counts=True)[1:]
    return counts[inverse.ravel()] == 1


def _error_summary(values, truth, prefix):
    """NaN/inf count, max and RMS error of `values` against `truth`, for the finite values."""
    finite = np.isfinite(values)
    error = np.abs(values[finite] - truth[finite])
    return {
        f"nonfinite_{prefix}": int(np.count_nonzero(~finite)),
        f"max_error_{prefix}": float(error.max()) if error.size else "",
        f"rms_error_{prefix}": float(np.sqrt(np.mean(error ** 2))) if error.size else "",
    }


def measure_peer(peer, x, y, f, queries):
    """The measurements of the module docstring, for one peer on one data set (runs in a child).

    queries: name -> (points, true values there).
    """
    row = {"stage": "construct"}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            given = f.copy()  # the peer's own copy: matplotlib may write into it
            start = time.perf_counter()
            built = build_peer(peer, x, y, given)
            row["seconds"] = time.perf_counter() - start
            row["values_overwritten"] = int(np.count_nonzero(given != f))
            row["triangles"] = len(built.triangles)
            row["sites_unreferenced"] = len(x) - np.unique(built.triangles).size
            row["triangles_nonpositive"] = nonpositive_triangles(x, y, built.triangles)
            row["stage"] = "evaluate"
            at_sites = built.evaluate(np.column_stack([x, y]))
            row.update(_error_summary(at_sites, f, "sites"))
            finite = np.isfinite(at_sites)
            site_error = np.where(finite, np.abs(at_sites - f), 0.0)
            row["sites_wrong"] = int(np.count_nonzero(site_error > SITE_TOLERANCE))
            single = unique_site_mask(x, y)
            row["max_error_single_sites"] = float(site_error[single].max()) if single.any() else ""
            for name, (points, truth) in queries.items():
                row.update(_error_summary(built.evaluate(points), truth, name))
            row["status"], row["stage"] = "ok", ""
        except Exception as error:
            row["status"], row["error"] = "exception", describe_exception(error)
    row["warnings"] = len(caught)
    if caught:
        row["first_warning"] = str(caught[0].message).splitlines()[0][:MESSAGE_LENGTH]
    return row


COLUMNS = ("case", "peer", "sites", "distinct_sites", "status", "stage", "error", "seconds",
           "triangles", "sites_unreferenced", "triangles_nonpositive", "values_overwritten",
           "nonfinite_sites", "max_error_sites", "rms_error_sites", "sites_wrong",
           "max_error_single_sites") + tuple(
    f"{what}_{name}" for name in QUERY_SETS
    for what in ("queries", "nonfinite", "max_error", "rms_error")) + ("warnings", "first_warning")


SUMMARY_COLUMNS = ("case", "peer", "status", "sites", "sites_unreferenced", "values_overwritten",
                   "triangles_nonpositive", "nonfinite_sites", "max_error_sites", "sites_wrong",
                   "max_error_single_sites", "queries_midpoints", "nonfinite_midpoints",
                   "max_error_midpoints", "rms_error_midpoints", "queries_grid", "nonfinite_grid",
                   "max_error_grid", "rms_error_grid", "warnings", "seconds", "error")


def run_peer_case(peer, data, timeout_s, case_name=""):
    """Measure `peer` on `data` ((x, y, f, ...), plus .exact(qx, qy) if it is a Case) in a child
    process; returns a flat dict with every key of COLUMNS ('' where not applicable).

    Without `data.exact` the query errors are left empty (only the NaN counts are measured).
    """
    x, y, f = (np.asarray(c, dtype=float) for c in data[:3])
    exact = getattr(data, "exact", None)
    queries = {name: (points, exact(points[:, 0], points[:, 1]) if exact
                      else np.full(len(points), np.nan))
               for name, points in hull_query_sets(x, y).items()}
    row = dict.fromkeys(COLUMNS, "")
    row.update(case=case_name, peer=peer, sites=len(x),
               distinct_sites=len(np.unique(np.column_stack([x, y]), axis=0)),
               **{f"queries_{name}": len(points) for name, (points, _) in queries.items()})
    status, value = run_in_child(measure_peer, (peer, x, y, f, queries), timeout_s)
    if status == "ok":
        row.update(value)
        if exact is None:
            row.update({f"{what}_{name}": "" for name in QUERY_SETS
                        for what in ("max_error", "rms_error")})
    else:
        timed_out = status == "timeout"
        row.update(status=status, error=f"no answer within {timeout_s} s" if timed_out
                   else value or "")
    return row


def run_study(cases, peers=PEERS, timeout_s=120.0):
    """Every peer on every case (an ordered dict name -> data): list of rows."""
    return [run_peer_case(peer, data, timeout_s, name)
            for name, data in cases.items() for peer in peers]


def _format(value):
    return f"{value:.3g}" if isinstance(value, float) else str(value)


def markdown_table(rows, columns):
    """A Markdown table of the given columns of the rows."""
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(_format(row[c]) for c in columns) + " |" for row in rows]
    return "\n".join(lines)


if __name__ == "__main__":
    import argparse
    import csv
    import degenerate_data

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--csv", help="write every column to this CSV file")
    parser.add_argument("--timeout", type=float, default=120.0)
    options = parser.parse_args()
    rows = run_study(degenerate_data.cases(options.quick), timeout_s=options.timeout)
    print(markdown_table(rows, SUMMARY_COLUMNS))
    if options.csv:
        with open(options.csv, "w", newline="") as out:
            writer = csv.DictWriter(out, COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
