#!/usr/bin/env python3
"""`ddt reconstruct` at scale against CGAL's Delaunay construction, measured in the same run.

For each size N (default 10^5 and 10^6) it writes N uniform random samples of the wavy height
field of reconstruct_study.py, then, --repeats times in turn: CGAL's Delaunay_triangulation_2
range construction of N random points (reconstruct_scale_delaunay.cpp, compiled by this script
unless --delaunay gives the binary), `ddt reconstruct` (defaults, --report) and, with
--previous-ddt, the previous build of the tool. Reports medians of the wall time and of the peak
resident memory (getrusage of the child), the ratio of each to the Delaunay time, and the stage
breakdown of the median run. Writes benchmark/results/reconstruct_scale.md (and .csv).

Usage: reconstruct_scale.py --ddt build/bin/ddt [--previous-ddt OLD] [--sizes 100000 1000000]
                            [--repeats 3] [--out DIR]
"""
import argparse
import csv
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reconstruct_study  # noqa: E402  (the wavy surface and its sampling)

STAGES = ["read", "components", "denoising", "meshless parameterization", "triangulation",
          "edge swaps", "mesh parameterization", "remeshing", "smooth surface", "distances"]


def run_measured(command):
    """Wall seconds and peak resident memory (MiB) of a child process."""
    start = time.monotonic()
    child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _, status, usage = os.wait4(child.pid, 0)
    seconds = time.monotonic() - start
    out, err = child.stdout.read(), child.stderr.read()
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError("%s failed: %s" % (" ".join(command), err.strip()))
    return seconds, usage.ru_maxrss / 1024.0, out


def delaunay_binary(scratch):
    source = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                          "reconstruct_scale_delaunay.cpp")
    binary = os.path.join(scratch, "reconstruct_scale_delaunay")
    subprocess.run(["g++", "-O3", "-DNDEBUG", "-std=c++17", "-frounding-math", source,
                    "-lgmp", "-lmpfr", "-o", binary], check=True)
    return binary


def machine_name():
    return "%s, %d cores, %s" % (platform.processor() or platform.machine(), os.cpu_count(),
                                 platform.platform())


def run_note(repeats):
    """How the numbers of a scale table were taken."""
    return ("Medians of %d runs (wall clock; peak resident memory from getrusage); the stage times "
            "are those of the median run. Run %s on %s (a shared machine: other jobs may run at "
            "the same time, so absolute times are noisy; compare the ratios)."
            % (repeats, datetime.date.today().isoformat(), machine_name()))


def write_scale_results(out, name, title, notes, header, rows):
    """Writes out/name.csv and out/name.md (a table under the title and notes); returns the path
    without extension."""
    os.makedirs(out, exist_ok=True)
    base = os.path.join(out, name)
    with open(base + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    with open(base + ".md", "w") as f:
        f.write("# " + title + "\n\n" + notes + "\n\n| " + " | ".join(header) + " |\n|"
                + "---|" * len(header) + "\n")
        for row in rows:
            f.write("| " + " | ".join(reconstruct_study.fmt(x) for x in row) + " |\n")
    return base


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ddt", required=True)
    parser.add_argument("--previous-ddt", help="an earlier build of ddt, run side by side")
    parser.add_argument("--delaunay", help="the reconstruct_scale_delaunay binary")
    parser.add_argument("--sizes", type=int, nargs="+", default=[100000, 1000000])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results"))
    args = parser.parse_args()
    scratch = tempfile.mkdtemp(prefix="reconstruct_scale_")
    delaunay = args.delaunay or delaunay_binary(scratch)
    tools = [("ddt reconstruct", args.ddt)]
    if args.previous_ddt:
        tools.append(("previous ddt reconstruct", args.previous_ddt))
    rows = []
    for n in args.sizes:
        rng = np.random.default_rng(1)
        s, t = reconstruct_study.sample_parameters("square", n, rng)
        cloud = os.path.join(scratch, "wavy_%d.xyz" % n)
        reconstruct_study.write_xyz(cloud, reconstruct_study.wavy(s, t))
        times = {"delaunay": []}
        runs = {name: [] for name, _ in tools}
        for _ in range(args.repeats):
            _, _, out = run_measured([delaunay, str(n)])
            times["delaunay"].append(float(out))
            for name, binary in tools:
                report = os.path.join(scratch, "report_%d.json" % n)
                seconds, memory, _ = run_measured(
                    [binary, "reconstruct", "--input", cloud, "--report", report, "--quiet"])
                with open(report) as f:
                    r = json.load(f)
                runs[name].append((seconds, memory, r))
        base = statistics.median(times["delaunay"])
        for name, _ in tools:
            ordered = sorted(runs[name], key=lambda x: x[0])
            seconds, _, report = ordered[len(ordered) // 2]
            memory = statistics.median(x[1] for x in runs[name])
            rows.append([n, name, base, seconds, seconds / base, memory, memory * 2 ** 20 / n]
                        + [report["seconds"].get(x) for x in STAGES]
                        + [report["rms_distance"], report["max_distance"]])
    header = ["samples", "program", "Delaunay (s)", "time (s)", "time / Delaunay",
              "peak memory (MiB)", "bytes per sample"] + ["%s (s)" % x for x in STAGES] \
        + ["rms distance", "max distance"]
    notes = ("Wavy height field of reconstruct_study.py, uniform random samples, `ddt reconstruct` "
             "defaults. Baseline: CGAL's Delaunay_triangulation_2 range construction of the same "
             "number of uniform random points, run in turn with the tool in the same run. "
             + run_note(args.repeats))
    base = write_scale_results(args.out, "reconstruct_scale",
                               "`ddt reconstruct` at scale against CGAL's Delaunay construction",
                               notes, header, rows)
    print(open(base + ".md").read())
    return 0


if __name__ == "__main__":
    sys.exit(main())
