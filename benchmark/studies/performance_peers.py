"""Construction time and query throughput of the peers (SciPy, matplotlib), issue 4 item 5.

Nodes: N uniform random points of the unit square with Franke's F1 (`random_nodes`, the same
generator as the robustness study's control case). Queries: M uniform random points of
[0.05, 0.95]^2, so that with N >= 1000 they lie inside the convex hull of the nodes (NaN results
are counted, not hidden), in two orders: as drawn ('random') and sorted along a Hilbert curve
('sorted'), which lets point location walk from the previous answer. `query_sets` and the CSV
writers give our C++ study the same files.

`time_peer` measures, for one peer:
- construction seconds: the constructor, i.e. triangulation + gradient estimation (SciPy's
  CloughTocher2DInterpolator / LinearNDInterpolator; matplotlib's Triangulation +
  CubicTriInterpolator, whose constructor also builds its trapezoid-map point locator);
- warm-up seconds: one query right after construction (lazy set-up, e.g. SciPy's barycentric
  transforms, is paid there and not counted in the throughput);
- queries per second for the random and the sorted set, and the RMS error against F1;
- the 1-minute load average when the run started (timings on a shared machine vary with it).
Each value is the best of `repeats` runs. `time_peer_sizes` runs one child process per N (see
robustness_peers.run_in_child) and stops at the first N whose construction exceeded the budget:
the larger N get a row saying so, never a number.
"""
import os
import time
import warnings

import numpy as np

import degenerate_data
import robustness_peers

PEERS = ("scipy-ct", "scipy-linear", "mpl-geom", "mpl-min_E")
QUERY_BOX = (0.05, 0.95)
HILBERT_ORDER = 16  # 2^16 cells per side
COLUMNS = ("peer", "nodes", "queries", "repeats", "status", "construct_seconds", "warmup_seconds",
           "queries_per_second_random", "queries_per_second_sorted", "nonfinite_random",
           "rms_error_random", "load_average", "warnings", "first_warning", "note")


def random_nodes(n, seed):
    """n uniform random nodes of the unit square with F1 values and gradients (a Case)."""
    return degenerate_data.random_square(n, seed)


def hilbert_index(x, y, order=HILBERT_ORDER):
    """Index along the Hilbert curve of 2^order x 2^order cells over the bounding box of (x, y).

    The classic bit-by-bit conversion (e.g. Wikipedia, 'Hilbert curve'), vectorised with numpy.
    """
    side = 1 << order

    def cells(t):
        low, high = float(np.min(t)), float(np.max(t))
        scaled = (np.asarray(t, dtype=float) - low) / ((high - low) or 1.0)
        return np.minimum((scaled * side).astype(np.int64), side - 1)
    cx, cy = cells(x), cells(y)
    index = np.zeros(cx.shape, dtype=np.int64)
    step = side // 2
    while step > 0:
        rx = (cx & step) > 0
        ry = (cy & step) > 0
        index += step * step * ((3 * rx) ^ ry)
        flip = ~ry & rx  # the quadrant is mirrored, then (for every ~ry) transposed
        cx = np.where(flip, side - 1 - cx, cx)
        cy = np.where(flip, side - 1 - cy, cy)
        cx, cy = np.where(ry, cx, cy), np.where(ry, cy, cx)
        step //= 2
    return index


def query_sets(m, seed):
    """(random, sorted): the same m query points, (m, 2) each, as drawn and in Hilbert order."""
    low, high = QUERY_BOX
    random_order = np.random.default_rng(seed).uniform(low, high, (m, 2))
    order = np.argsort(hilbert_index(random_order[:, 0], random_order[:, 1]), kind="stable")
    return random_order, random_order[order]


def write_queries_csv(path, queries, values=None):
    """Write queries as CSV with header x,y (or x,y,f with the given values), %.17g."""
    columns, header = [queries[:, 0], queries[:, 1]], "x,y"
    if values is not None:
        columns.append(values)
        header += ",f"
    np.savetxt(path, np.column_stack(columns), fmt="%.17g", delimiter=",", header=header,
               comments="")


def write_nodes_csv(path, nodes):
    """Write nodes as CSV with header x,y,f,fx,fy (what ddt_study --nodes reads)."""
    degenerate_data.write_case_csv(path, nodes)


def _best_seconds(action, repeats):
    """Smallest wall-clock time of `repeats` calls of action(); returns (seconds, last result)."""
    best, result = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        result = action()
        best = min(best, time.perf_counter() - start)
    return best, result


def time_peer(peer, x, y, f, q_random, q_sorted, repeats, truth_random=None):
    """Times of one peer on one node set; a flat dict with the keys of COLUMNS."""
    row = dict.fromkeys(COLUMNS, "")
    row.update(peer=peer, nodes=len(x), queries=len(q_random), repeats=repeats, status="ok",
               load_average=os.getloadavg()[0])  # the machine is shared: say how busy it was
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        given = [f.copy() for _ in range(repeats)]  # matplotlib may write into its values
        row["construct_seconds"], built = _best_seconds(
            lambda: robustness_peers.build_peer(peer, x, y, given.pop()), repeats)
        row["warmup_seconds"] = _best_seconds(lambda: built.evaluate(q_random[:1]), 1)[0]
        for name, queries in (("random", q_random), ("sorted", q_sorted)):
            seconds, values = _best_seconds(lambda: built.evaluate(queries), repeats)
            row[f"queries_per_second_{name}"] = len(queries) / seconds
        values = built.evaluate(q_random)
        finite = np.isfinite(values)
        row["nonfinite_random"] = int(np.count_nonzero(~finite))
        if truth_random is not None and finite.any():
            error = values[finite] - truth_random[finite]
            row["rms_error_random"] = float(np.sqrt(np.mean(error ** 2)))
    row["warnings"] = len(caught)
    if caught:
        row["first_warning"] = str(caught[0].message).splitlines()[0][:160]
    return row


def _time_peer_on_random_nodes(peer, n, node_seed, m, query_seed, repeats):
    """time_peer on random_nodes(n, node_seed) and query_sets(m, query_seed) (runs in a child)."""
    nodes = random_nodes(n, node_seed)
    q_random, q_sorted = query_sets(m, query_seed)
    truth = degenerate_data.franke(q_random[:, 0], q_random[:, 1])[0]
    return time_peer(peer, nodes.x, nodes.y, nodes.f, q_random, q_sorted, repeats, truth)


def _not_run_row(peer, n, m, repeats, note):
    row = dict.fromkeys(COLUMNS, "")
    row.update(peer=peer, nodes=n, queries=m, repeats=repeats, status="not run", note=note)
    return row


def time_peer_sizes(peer, sizes, m=10 ** 5, repeats=3, budget_s=60.0, timeout_s=1800.0,
                    node_seed=11, query_seed=12):
    """time_peer at every N of `sizes` (ascending), each in its own child process.

    After an N whose construction took more than budget_s, or that failed, the larger N are
    reported as not run, with the reason. `repeats` is a count, or a function of N giving one.
    """
    rows, reason = [], None
    count = repeats if callable(repeats) else (lambda n: repeats)
    for n in sizes:
        repeats = count(n)
        if reason:
            rows.append(_not_run_row(peer, n, m, repeats, reason))
            continue
        status, value = robustness_peers.run_in_child(
            _time_peer_on_random_nodes, (peer, n, node_seed, m, query_seed, repeats), timeout_s)
        if status != "ok":
            rows.append(_not_run_row(peer, n, m, repeats, ""))
            rows[-1].update(status=status, note=value or f"no answer within {timeout_s} s")
            reason = f"not run: previous size ended with {status}"
            continue
        rows.append(value)
        if value["construct_seconds"] > budget_s:
            reason = f"not run: previous size took {value['construct_seconds']:.1f} s"
    return rows


def _check_hilbert():
    """On a full 2^k grid the index is a bijection and consecutive cells are neighbours."""
    k = 4
    gx, gy = np.meshgrid(np.arange(1 << k), np.arange(1 << k))
    index = hilbert_index(gx.ravel(), gy.ravel(), order=k)
    assert sorted(index) == list(range(1 << (2 * k)))
    order = np.argsort(index)
    steps = np.abs(np.diff(gx.ravel()[order])) + np.abs(np.diff(gy.ravel()[order]))
    assert np.all(steps == 1)


if __name__ == "__main__":
    import argparse
    import csv

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1000,10000", help="comma-separated N")
    parser.add_argument("--queries", type=int, default=10 ** 4)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--budget", type=float, default=60.0)
    parser.add_argument("--peers", default=",".join(PEERS))
    parser.add_argument("--csv", help="write the rows to this CSV file")
    options = parser.parse_args()
    _check_hilbert()
    sizes = [int(float(s)) for s in options.sizes.split(",")]
    rows = [row for peer in options.peers.split(",")
            for row in time_peer_sizes(peer, sizes, options.queries, options.repeats,
                                       options.budget)]
    print(robustness_peers.markdown_table(rows, COLUMNS))
    if options.csv:
        with open(options.csv, "w", newline="") as out:
            writer = csv.DictWriter(out, COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
