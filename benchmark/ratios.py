#!/usr/bin/env python3
"""Ratios from a Google Benchmark JSON file: every benchmark against baselines of the same run.

Each benchmark's time per item (1 / items_per_second, median over its repetitions) is compared,
at the same size (the first argument of the benchmark's name), with the time per item of each
baseline: `--baseline delaunay` gives "x Delaunay per item" = ours / Delaunay's (for a query:
how many Delaunay insertions one query costs), and `--speedup walk` gives "speed-up vs walk" =
walk's / ours. Writes a markdown table with the date, the machine and the command line.

Usage: ratios.py RESULT.json --baseline NAME [--speedup NAME ...] [--speedup-rows REGEX]
                 [--title T] [--out FILE.md]
(--speedup-rows: the benchmarks that get the speed-up columns, those whose items are the same kind
as the speed-up baseline's, e.g. queries.)
"""
import argparse
import datetime
import json
import os
import platform
import re
import statistics
import sys


def per_item_seconds(runs):
    """name -> (size, median seconds per item) over the repetitions of each benchmark."""
    samples = {}
    for b in runs:
        if b.get("run_type") == "aggregate" or "items_per_second" not in b:
            continue
        samples.setdefault(b["run_name"], []).append(1.0 / b["items_per_second"])
    result = {}
    for name, times in samples.items():
        parts = name.split("/")
        size = int(parts[1]) if len(parts) > 1 and parts[1].isdigit() else 0
        result[name] = (parts[0], size, statistics.median(times), len(times))
    return result


def machine():
    model = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if "model name" in line)
    except (OSError, StopIteration):
        pass
    return f"{model}, {os.cpu_count()} cores"


def shown_command():
    """The command line, files by their names only (no path of this machine in the results)."""
    def shown(a):
        return os.path.basename(a) if os.sep in a and os.path.exists(os.path.dirname(a) or ".") else a
    return " ".join(shown(a) if " " not in a else f"'{a}'" for a in sys.argv)


def load_average(data):
    load = data["context"].get("load_avg")
    return f"{load[0]:.2f}" if load else "not recorded"


def fmt(x):
    return f"{x:.3g}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json")
    parser.add_argument("--baseline", required=True)
    parser.add_argument("--speedup", action="append", default=[])
    parser.add_argument("--speedup-rows", default=".*")
    parser.add_argument("--title", default="benchmark")
    parser.add_argument("--out")
    args = parser.parse_args()
    with open(args.json) as f:
        data = json.load(f)
    rows = per_item_seconds(data["benchmarks"])
    by_size = {}
    for kind, size, t, k in rows.values():
        by_size.setdefault(size, {})[kind] = t
    lines = [f"# {args.title}", "",
             f"Measured {datetime.date.today().isoformat()} on {machine()} "
             f"(load average at the start: {load_average(data)}); "
             f"command: `{shown_command()}`. "
             "Times are medians of the repetitions, per item (node, query or face).", ""]
    header = ["benchmark", "size", "repetitions", "µs per item", f"x {args.baseline} per item"]
    header += [f"speed-up vs {s}" for s in args.speedup]
    lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for name, (kind, size, t, k) in sorted(rows.items(), key=lambda r: (r[1][1], r[0])):
        base = by_size.get(size, {})
        cells = [name, str(size), str(k), fmt(t * 1e6),
                 fmt(t / base[args.baseline]) if args.baseline in base else ""]
        same_items = re.match(args.speedup_rows, name) is not None
        cells += [fmt(base[s] / t) if s in base and same_items else "" for s in args.speedup]
        lines.append("| " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
