#!/usr/bin/env python3
"""`ddt optimize` (the full data-dependent triangulation) at scale against CGAL's Delaunay
construction, measured in the same run.

For each size N (default 10^6) it writes N uniform random nodes of the unit square with Franke's
F1, then, --repeats times in turn: CGAL's Delaunay_triangulation_2 range construction of N random
points (reconstruct_scale_delaunay.cpp, compiled by this script unless --delaunay gives the
binary) and `ddt optimize --gradients local --criterion energy --report` with each tool (this
build, and with --previous-ddt an earlier one), with --threads 2 and, with --threads-1, also with
one thread. Reports medians of the wall time and of the peak resident memory (getrusage of the
child), their ratios to the Delaunay time and to the number of nodes, and the stage times of the
median run; checks that every run of every tool wrote the same triangles. Writes
benchmark/results/optimize_scale.md (and .csv).

Usage: optimize_scale.py --ddt build/bin/ddt [--previous-ddt OLD] [--sizes 1000000]
                         [--repeats 5] [--threads-1] [--out DIR]
"""
import argparse
import filecmp
import json
import os
import statistics
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gradients_vs_scipy import franke  # noqa: E402
from reconstruct_scale import (delaunay_binary, run_measured, run_note,  # noqa: E402
                               write_scale_results)

STAGES = ["triangulation", "gradients", "optimization", "energy"]


def write_nodes(path, n):
    p = np.random.default_rng(5).random((n, 2))
    np.savetxt(path, np.column_stack([p, franke(p[:, 0], p[:, 1])]), delimiter=",",
               header="x,y,f", comments="", fmt="%.17g")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ddt", required=True)
    parser.add_argument("--previous-ddt", help="an earlier build of ddt, run side by side")
    parser.add_argument("--delaunay", help="the reconstruct_scale_delaunay binary")
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000000])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--threads-1", action="store_true", help="also run with --threads 1")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results"))
    args = parser.parse_args()
    scratch = tempfile.mkdtemp(prefix="optimize_scale_")
    delaunay = args.delaunay or delaunay_binary(scratch)
    tools = [("ddt optimize", args.ddt)]
    if args.previous_ddt:
        tools.append(("previous ddt optimize", args.previous_ddt))
    threads = [2, 1] if args.threads_1 else [2]
    variants = [(name, binary, t) for name, binary in tools for t in threads]
    rows = []
    for n in args.sizes:
        nodes = os.path.join(scratch, "franke_%d.csv" % n)
        write_nodes(nodes, n)
        baseline = []
        runs = {v: [] for v in variants}
        reference = None
        for _ in range(args.repeats):
            _, _, out = run_measured([delaunay, str(n)])
            baseline.append(float(out))
            for variant in variants:
                _, binary, t = variant
                report = os.path.join(scratch, "report.json")
                triangles = os.path.join(scratch, "triangles.txt")
                seconds, memory, _ = run_measured(
                    [binary, "optimize", "--input", nodes, "--gradients", "local", "--criterion",
                     "energy", "--threads", str(t), "--report", report, "--triangles-out",
                     triangles])
                if reference is None:
                    reference = os.path.join(scratch, "reference_triangles.txt")
                    os.replace(triangles, reference)
                elif not filecmp.cmp(triangles, reference, shallow=False):
                    raise RuntimeError("%s --threads %d wrote other triangles" % (binary, t))
                with open(report) as f:
                    runs[variant].append((seconds, memory, json.load(f)))
        base = statistics.median(baseline)
        for variant in variants:
            name, _, t = variant
            ordered = sorted(runs[variant], key=lambda x: x[0])
            seconds, _, report = ordered[len(ordered) // 2]
            memory = statistics.median(x[1] for x in runs[variant])
            rows.append([n, name, t, base, seconds, seconds / base, memory,
                         memory * 2 ** 20 / n]
                        + [report["seconds"].get(x) for x in STAGES]
                        + [report["swaps"], report["energy_after"]])
    header = ["nodes", "program", "threads", "Delaunay (s)", "time (s)", "time / Delaunay",
              "peak memory (MiB)", "bytes per node"] + ["%s (s)" % x for x in STAGES] \
        + ["swaps", "energy after"]
    notes = ("Uniform random nodes of the unit square with Franke's F1; `ddt optimize --gradients "
             "local --criterion energy` (whole command: reading, Delaunay triangulation, local "
             "gradients, energy flips, energies, report). Baseline: CGAL's "
             "Delaunay_triangulation_2 range construction of the same number of uniform random "
             "points, run in turn with the tools in the same run. Every run wrote the same "
             "triangles. " + run_note(args.repeats))
    base = write_scale_results(args.out, "optimize_scale",
                               "`ddt optimize` at scale against CGAL's Delaunay construction",
                               notes, header, rows)
    print(open(base + ".md").read())
    return 0


if __name__ == "__main__":
    sys.exit(main())
