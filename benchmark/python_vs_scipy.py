#!/usr/bin/env python3
"""The Python module against SciPy, in one process: ddt.CloughTocher2DInterpolator and
scipy.interpolate.CloughTocher2DInterpolator on the same random points and Franke's function
(the same defaults: Delaunay triangulation, Nielson's minimum-curvature gradients).

For each size: construction time, evaluation of random queries in the unit square (one batch),
and the data-dependent variant (triangulation="ddt"); medians of the repetitions, with SciPy's
median as the baseline of the ratio. Also prints how far the two are apart (the elements differ:
see doc/studies.md), so that a speed-up is never bought with a different answer unnoticed.

Usage: PYTHONPATH=build/python /usr/bin/python3 benchmark/python_vs_scipy.py
           [--sizes 10000 100000 1000000] [--queries 100000] [--repetitions 5] [--out FILE.md]
"""
import argparse
import os
import statistics
import time

import numpy as np
import scipy
from scipy.interpolate import CloughTocher2DInterpolator as ScipyCT

import ddt


def franke(p):
    x, y = p[:, 0], p[:, 1]
    return (0.75 * np.exp(-((9 * x - 2) ** 2 + (9 * y - 2) ** 2) / 4)
            + 0.75 * np.exp(-(9 * x + 1) ** 2 / 49 - (9 * y + 1) / 10)
            + 0.5 * np.exp(-((9 * x - 7) ** 2 + (9 * y - 3) ** 2) / 4)
            - 0.2 * np.exp(-(9 * x - 4) ** 2 - (9 * y - 7) ** 2))


def median_seconds(work, repetitions):
    times, result = [], None
    for _ in range(repetitions):
        start = time.perf_counter()
        result = work()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def measure(n, k, repetitions, seed=20261222):
    rng = np.random.default_rng(seed)
    points, queries = rng.random((n, 2)), rng.random((k, 2))
    values = franke(points)
    row = {"n": n}
    row["scipy_build"], s = median_seconds(lambda: ScipyCT(points, values), repetitions)
    row["ours_build"], f = median_seconds(lambda: ddt.CloughTocher2DInterpolator(points, values),
                                          repetitions)
    row["ddt_build"], g = median_seconds(
        lambda: ddt.CloughTocher2DInterpolator(points, values, triangulation="ddt"), repetitions)
    row["scipy_eval"], sv = median_seconds(lambda: s(queries), repetitions)
    row["ours_eval"], fv = median_seconds(lambda: f(queries), repetitions)
    inside = ~np.isnan(sv)
    row["same_outside"] = bool(np.array_equal(np.isnan(fv), ~inside))
    row["max_diff"] = float(np.max(np.abs(fv[inside] - sv[inside])))
    row["swaps"] = g.statistics["swaps"]
    return row


def table(rows, k, repetitions):
    lines = [
        f"SciPy {scipy.__version__}, NumPy {np.__version__}, {os.cpu_count()} cores; Franke's "
        f"function on n uniform random points; {k} random queries in one batch; medians of "
        f"{repetitions} runs in one process.",
        "",
        "| n | SciPy build (s) | ddt build (s) | speed-up | ddt with DDT (s) | swaps | "
        "SciPy queries/s | ddt queries/s | speed-up | same NaNs | max diff |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['n']} | {r['scipy_build']:.3g} | {r['ours_build']:.3g} | "
            f"{r['scipy_build'] / r['ours_build']:.1f}x | {r['ddt_build']:.3g} | {r['swaps']} | "
            f"{k / r['scipy_eval']:.3g} | {k / r['ours_eval']:.3g} | "
            f"{r['scipy_eval'] / r['ours_eval']:.1f}x | {r['same_outside']} | "
            f"{r['max_diff']:.2g} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10000, 100000, 1000000])
    parser.add_argument("--queries", type=int, default=100000)
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--out", help="also write the table to this Markdown file")
    args = parser.parse_args()
    rows = [measure(n, args.queries, args.repetitions) for n in args.sizes]
    text = table(rows, args.queries, args.repetitions)
    print(text)
    if args.out:
        with open(args.out, "w") as out:
            out.write(text)


if __name__ == "__main__":
    main()
