#!/usr/bin/env python3
"""Construction with global-curvature gradients against SciPy, in one session (issue 12).

Runs bench_gradients' `construction_global_curvature` benchmark (Delaunay construction plus
minimum-curvature gradients: the legacy path, and today's path on 2 threads) and times SciPy's
CloughTocher2DInterpolator constructor (Qhull Delaunay plus estimate_gradients_2d_global) on the
same points (splitmix64, as in bench_gradients.cpp), then prints the medians and the ratios.

Usage: gradients_vs_scipy.py BENCH_GRADIENTS_BINARY [--repetitions 5]
(use the python3 that has SciPy, e.g. Debian's /usr/bin/python3).
"""
import argparse
import json
import statistics
import subprocess
import sys
import time

import numpy as np
from scipy.interpolate import CloughTocher2DInterpolator

N = 1000000  # the benchmark's size for construction_global_curvature


def splitmix64_uniform(count, seed):
    """The same doubles as Splitmix64::uniform() in bench_gradients.cpp."""
    with np.errstate(over="ignore"):
        k = np.arange(1, count + 1, dtype=np.uint64)
        z = np.uint64(seed) + k * np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        z ^= z >> np.uint64(31)
    return (z >> np.uint64(11)).astype(np.float64) * 2.0**-53


def franke(x, y):
    return (0.75 * np.exp(-((9 * x - 2) ** 2 + (9 * y - 2) ** 2) / 4)
            + 0.75 * np.exp(-(9 * x + 1) ** 2 / 49 - (9 * y + 1) / 10)
            + 0.5 * np.exp(-((9 * x - 7) ** 2 + (9 * y - 3) ** 2) / 4)
            - 0.2 * np.exp(-(9 * x - 4) ** 2 - (9 * y - 7) ** 2))


def ours(binary, repetitions):
    out = subprocess.run(
        [binary, "--benchmark_filter=construction_global_curvature",
         f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true",
         "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            return {k: b[k] for k in ("delaunay_ms", "legacy_ms", "two_threads_ms")}
    sys.exit("no median in the benchmark output")


def scipy_ms(repetitions):
    u = splitmix64_uniform(2 * N, 12)
    points = np.column_stack((u[0::2], u[1::2]))
    values = franke(points[:, 0], points[:, 1])
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        CloughTocher2DInterpolator(points, values)
        times.append(1000 * (time.perf_counter() - start))
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    o = ours(args.binary, args.repetitions)
    s = scipy_ms(args.repetitions)
    print(f"n = {N}, medians of {args.repetitions} repetitions, one session")
    print(f"CGAL Delaunay construction:                  {o['delaunay_ms']:9.0f} ms")
    print(f"ours, legacy (Delaunay + gradients):         {o['legacy_ms']:9.0f} ms")
    print(f"ours, today, 2 threads:                      {o['two_threads_ms']:9.0f} ms")
    print(f"SciPy CloughTocher2DInterpolator():          {s:9.0f} ms")
    print(f"SciPy / ours legacy: {s / o['legacy_ms']:.2f}x   "
          f"SciPy / ours today: {s / o['two_threads_ms']:.2f}x")


if __name__ == "__main__":
    main()
