#!/usr/bin/env python3
"""The studies of the package, in one command: Delaunay against data-dependent triangulations on
the Renka-Brown accuracy suite (ACM TOMS Algorithm 792), energy and fairness, robustness on
degenerate data, and performance, each with the peers run side by side in the same run.

    python3 benchmark/run_studies.py [--quick] [--out DIR] [--study-exe PATH] [--ddt PATH]

Writes every table as Markdown and CSV and every figure as PNG into --out (default
benchmark/results/; with --quick, build/study-quick/), plus studies.md, the index: date, machine,
versions, what was run and the outcome of the checks. The C++ side is `ddt_study` (built with the
benchmarks, -DDDT_BUILD_BENCHMARKS=ON) and `ddt`; the Python peers (SciPy, matplotlib) are run by
the modules in benchmark/studies/, which say what they measure and how.

Checks (exit status 1 if one fails, so that the quick mode is a smoke test that can fail): our
rows give a finite value at every query; on every data set the energy DDT's spline energy is at
most the Delaunay one (same exact gradients, or estimated ones re-estimated with the round of
lowest energy kept); with Epick and Epeck no degenerate case crashes,
hangs, yields an invalid triangulation or a non-finite value; every ddt_study call succeeds.
Peers are never checked, only reported.
"""
import argparse
import csv
import datetime
import importlib.util
import json
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "studies"))

MISSING = [m for m in ("numpy", "scipy", "matplotlib") if importlib.util.find_spec(m) is None]
if MISSING:  # the driver itself needs them; say so, never fake a result
    print(f"run_studies: skipped: {', '.join(MISSING)} not installed (Debian: python3-numpy, "
          "python3-scipy, python3-matplotlib)")
    sys.exit(77)

import numpy as np  # noqa: E402

import accuracy_peers  # noqa: E402  (each peer module reports its own missing peers)
import degenerate_data  # noqa: E402
import energy_figure  # noqa: E402
import fairness_study  # noqa: E402
import performance_peers  # noqa: E402
import renka_brown as rb  # noqa: E402
import robustness_peers  # noqa: E402

KERNELS = ("simple_cartesian", "epick", "epeck")
EXACT_KERNELS = ("epick", "epeck")
GRADIENTS = ("exact", "local", "global-energy", "global-curvature")
CASE_TIMEOUT_S = 300
# A peer whose construction took longer than this at one size is not run at the next, ten times
# larger, size (matplotlib's min_E: 12 s at 1e5 nodes, 783 s at 1e6 on the 2-core machine).
PEER_BUDGET_S = 10
PERFORMANCE_NODE_SEED, PERFORMANCE_QUERY_SEED = 11, 12  # those of performance_peers


# --- output ------------------------------------------------------------------------------------

def cell(value):
    if value is None:
        return "-"
    if isinstance(value, float):
        return "nan" if value != value else f"{value:.4g}"
    return str(value)


class Results:
    """The output folder: tables (Markdown + CSV), figures, and the index's entries."""

    def __init__(self, out):
        self.out = out
        os.makedirs(out, exist_ok=True)
        self.sections = []  # (title, text) for studies.md
        self.failed_checks = []

    def path(self, name):
        return os.path.join(self.out, name)

    def table(self, name, rows, caption, columns=None):
        """Writes NAME.csv (every column) and NAME.md (the given columns); returns the Markdown."""
        columns = columns or list(dict.fromkeys(k for r in rows for k in r))
        all_columns = list(dict.fromkeys([*columns, *(k for r in rows for k in r)]))
        with open(self.path(name + ".csv"), "w", newline="") as out:
            writer = csv.DictWriter(out, fieldnames=all_columns, extrasaction="ignore")
            writer.writeheader()
            for r in rows:
                writer.writerow({k: r.get(k, "") for k in all_columns})
        lines = [caption, "", "| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
        lines += ["| " + " | ".join(cell(r.get(c, "")) for c in columns) + " |" for r in rows]
        text = "\n".join(lines) + "\n"
        with open(self.path(name + ".md"), "w") as out:
            out.write(f"# {name}\n\n{text}")
        return text

    def check(self, condition, what):
        if not condition:
            self.failed_checks.append(what)
            print(f"CHECK FAILED: {what}", file=sys.stderr)


def run(command, what, results, timeout=None):
    """Runs a command of ours; a failure is a failed check (with its message), not an abort."""
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        results.check(False, f"{what}: no answer within {timeout} s")
        return None
    results.check(done.returncode == 0,
                  f"{what}: exit {done.returncode}: {done.stderr.strip()[:300]}")
    return done if done.returncode == 0 else None


def write_csv(path, header, columns):
    np.savetxt(path, np.column_stack(columns), delimiter=",", header=header, comments="",
               fmt="%.17g")


def number_or_text(text):
    try:
        return float(text)
    except ValueError:
        return text


def read_table(path):
    """Rows of a CSV file as dicts, numbers converted."""
    with open(path, newline="") as f:
        return [{k: number_or_text(v) for k, v in row.items()} for row in csv.DictReader(f)]


# --- 1. accuracy and energy (Renka-Brown harness) -----------------------------------------------

CORE_MARGIN = 0.05  # of the bounding-box diagonal


def core_face_mask(points, triangles):
    """Faces whose centroid lies at least CORE_MARGIN x the bounding-box diagonal inside the
    convex hull: a fixed region, away from the hull's slivers (which no swap can remove and which
    can hold nearly all of the energy), on which Delaunay and DDT energies can be compared."""
    centroids = points[triangles].mean(axis=1)
    polygon = rb.hull_polygon(points[:, 0], points[:, 1])
    foot = rb.nearest_boundary_points(polygon, centroids[:, 0], centroids[:, 1])
    margin = CORE_MARGIN * np.hypot(*np.ptp(points, axis=0))
    return np.linalg.norm(centroids - foot, axis=1) >= margin


def face_energies(prefix, row_name):
    data = np.genfromtxt(prefix + row_name.replace(" ", "_") + ".csv", delimiter=",",
                         names=True)
    triangles = np.c_[data["i"], data["j"], data["k"]].astype(int)
    return triangles, data["energy"]


def energy_summary(points, triangles, energy):
    """Total energy, the energy of the core faces, and the largest face's share of the total."""
    core = core_face_mask(points, triangles)
    return {"energy": float(energy.sum()), "core_energy": float(energy[core].sum()),
            "largest_face_share": float(energy.max() / energy.sum()) if energy.sum() > 0 else 0.0}


def accuracy_one(exe, work, set_name, function, x, y, queries, masks, results):
    """Ours and the peers on one (node set, function): records of errors and energies."""
    tf = rb.TEST_FUNCTIONS[function]
    gx, gy = rb.grid()
    qx, qy = queries
    truth = (tf.value(gx, gy), tf.value(qx, qy))
    f = tf.value(x, y)
    fx, fy = tf.gradient(x, y)
    tag = f"{set_name}_{function}"
    nodes, rows_csv, values_csv = (os.path.join(work, f"{tag}_{n}") for n in
                                   ("nodes.csv", "rows.csv", "values.csv"))
    prefix = os.path.join(work, f"{tag}_faces_")
    write_csv(nodes, "x,y,f,fx,fy", (x, y, f, fx, fy))
    queries_csv = os.path.join(work, f"{set_name}_q.csv")
    done = run([exe, "accuracy", "--nodes", nodes, "--queries", queries_csv,
                "--rows-out", rows_csv, "--values-out", values_csv, "--faces-out", prefix],
               f"ddt_study accuracy {tag}", results)
    records = []
    if done:
        values = read_table(values_csv)
        for row in read_table(rows_csv):
            s = np.array([v[row["row"]] for v in values], dtype=float)
            record = {"set": set_name, "function": function, "source": "ours", **row}
            record.update(metric_columns(s, truth, masks))
            if row["interpolant"] == "Clough-Tocher":
                record.update(energy_summary(np.c_[x, y], *face_energies(prefix, row["row"])))
            results.check(record["nonfinite_hull"] == 0 and record["nonfinite_grid"] == 0,
                          f"{tag} {row['row']}: {record['nonfinite_grid']} non-finite values")
            records.append(record)
    for peer in accuracy_peers.evaluate_peers(x, y, f, qx, qy):
        record = {"set": set_name, "function": function, "source": "peer",
                  "row": peer["row"], "interpolant": peer["interpolant"],
                  "triangulation": peer["triangulation"], "gradients": peer["gradients"],
                  "seconds": peer["seconds"],
                  "status": "; ".join(s for s in (peer["status"], peer["warnings"]) if s)}
        if peer["values"] is not None:
            record.update(metric_columns(peer["values"], truth, masks))
        records.append(record)
    return records


# Where the errors near the hull are taken: the grid points inside the hull within the band along
# its boundary, the others inside, and the outside grid points moved onto the boundary.
HULL_REGIONS = ("band", "interior", "boundary")


def metric_columns(s, truth, masks):
    """Errors on the grid and inside the hull (against the truth at the grid points), and at the
    evaluation points of each of HULL_REGIONS (against the truth there: the interpolant's own
    error, no extrapolation). truth: (at the grid points, at the evaluation points); masks:
    (inside, band), band = the evaluation points near the hull boundary (rb.hull_band)."""
    (truth, truth_here), (inside, band) = truth, masks
    grid, hull = rb.metrics(s, truth), rb.metrics(s, truth, inside)
    regions = {"band": inside & band, "interior": inside & ~band, "boundary": ~inside}
    return {"max_error": grid["max_error"], "mean_error": grid["mean_error"],
            "sse_ssm": grid["sse_ssm"], "nonfinite_grid": grid["nonfinite"],
            "max_error_hull": hull["max_error"], "mean_error_hull": hull["mean_error"],
            "sse_ssm_hull": hull["sse_ssm"], "nonfinite_hull": hull["nonfinite"],
            **{f"{k}_error_{where}": (rb.metrics(s, truth_here, mask)[f"{k}_error"]
                                      if mask.any() else "")
               for where, mask in regions.items() for k in ("max", "rms")}}


def peer_energy_records(set_name, function, x, y):
    tf = rb.TEST_FUNCTIONS[function]
    out = []
    for p in accuracy_peers.peer_energies(x, y, tf.value(x, y)):
        if p["energy"] is None:
            continue
        out.append({"set": set_name, "function": function, "row": p["row"],
                    **energy_summary(np.c_[x, y], np.asarray(p["triangles"]),
                                       np.asarray(p["triangle_energy"])),
                    "route": p["route"]})
    return out


def accuracy_study(exe, work, results, quick):
    sets = ["set1", "set2", "set5", "random1000"] + ([] if quick else ["random10000"])
    gx, gy = rb.grid()
    records, peer_energy = [], []
    for set_name in sets:
        x, y = rb.node_set(set_name)
        qx, qy, inside = rb.evaluation_points(x, y, gx, gy)
        masks = (inside, rb.hull_band(x, y, qx, qy))
        write_csv(os.path.join(work, f"{set_name}_q.csv"), "x,y", (qx, qy))
        for function in rb.TEST_FUNCTIONS:
            records += accuracy_one(exe, work, set_name, function, x, y, (qx, qy), masks,
                                    results)
            if len(x) <= 1000 and not quick:  # the independent energy quadrature is slow
                peer_energy += peer_energy_records(set_name, function, x, y)
        print(f"accuracy: {set_name} done", file=sys.stderr)
    write_accuracy_tables(records, sets, results)
    write_hull_band_table(records, [s for s in sets if s.startswith("random")], results)
    write_energy_tables(records, peer_energy, sets, results)
    energy_picture(work, results)
    return records


def average(records, key):
    v = [r[key] for r in records if key in r]
    return float(np.mean(v)) if v else float("nan")


def write_accuracy_tables(records, sets, results):
    names = list(dict.fromkeys(r["row"] for r in records))
    summary = []
    for name in names:
        line = {"method": name}
        for s in sets:
            mine = [r for r in records if r["row"] == name and r["set"] == s]
            line[f"{s}"] = average(mine, "sse_ssm")
            line[f"{s} hull"] = average(mine, "sse_ssm_hull")
        summary.append(line)
    caption = ("Average SSE/SSM over F1..F10 (Renka-Brown), on the 33x33 grid and restricted to "
               "the grid points inside the convex hull ('hull'). Ours: kernel Epick, "
               "triangulations from CGAL's Delaunay_triangulation_2 (DDTs start there); rows name "
               "the triangulation, criterion (Dyn-Levin-Rippa cost and aggregation, or the "
               "thin-plate energy) and gradients. Outside the hull: " + rb.EXTRAPOLATION_RULE + ".")
    results.sections.append(("Accuracy (Renka-Brown harness)",
                             results.table("accuracy_summary", summary, caption)))
    columns = ["row", "triangulation", "criterion", "aggregation", "gradients", *rb.TEST_FUNCTIONS,
               "average", "average hull"]
    for s in sets:
        rows = []
        for name in names:
            mine = [r for r in records if r["row"] == name and r["set"] == s]
            line = {k: mine[0].get(k, "") for k in columns[:5]}
            line.update({r["function"]: r.get("sse_ssm", float("nan")) for r in mine})
            line["average"] = average(mine, "sse_ssm")
            line["average hull"] = average(mine, "sse_ssm_hull")
            rows.append(line)
        n = len(rb.node_set(s)[0])
        results.table(f"accuracy_{s}", rows,
                      f"SSE/SSM per test function, node set {s} ({n} nodes), 33x33 grid; the "
                      "CSV of accuracy_all has max and mean errors too. Outside the hull: "
                      + rb.EXTRAPOLATION_RULE + ".", columns)
    results.table("accuracy_all", records, "Every (set, function, method): errors on the grid "
                  "and inside the hull, energies, swaps, status.")


def write_hull_band_table(records, sets, results):
    """Errors near the hull against the interior on the random node sets, and the orders of
    convergence between the sets (h ~ n^-1/2); issue 16's target is an error near the hull at
    most 3 times that of the interior."""
    names = [n for n in dict.fromkeys(r["row"] for r in records)
             if any(r["row"] == n and r.get("max_error_interior") for r in records)]
    sizes = {s: len(rb.node_set(s)[0]) for s in sets}
    rows = []
    for name in names:
        line = {"method": name}
        for s in sets:
            mine = [r for r in records if r["row"] == name and r["set"] == s]
            for where in ("band", "boundary"):
                ratios = [r[f"max_error_{where}"] / r["max_error_interior"] for r in mine
                          if r.get(f"max_error_{where}", "") != ""
                          and r.get("max_error_interior", 0) > 0]
                line[f"{s} {where}/interior"] = float(np.median(ratios)) if ratios else ""
            for where in HULL_REGIONS:  # geometric means: the functions' scales differ
                v = [r[f"rms_error_{where}"] for r in mine
                     if r.get(f"rms_error_{where}", "") != ""]
                line[f"{s} RMS {where}"] = (float(np.exp(np.mean(np.log(v))))
                                            if v and min(v) > 0 else "")
        if len(sets) == 2:
            a, b = sets
            step = np.log(np.sqrt(sizes[b] / sizes[a]))
            for where in HULL_REGIONS:
                ea, eb = line[f"{a} RMS {where}"], line[f"{b} RMS {where}"]
                line[f"order {where}"] = float(np.log(ea / eb) / step) if ea and eb else ""
        rows.append(line)
    columns = ["method", *(f"{s} {w}/interior" for s in sets for w in ("band", "boundary")),
               *((f"order {w}" for w in HULL_REGIONS) if len(sets) == 2 else ())]
    caption = ("Errors near the hull, |s - f| at the evaluation points: 'band', the grid points "
               f"inside the hull closer than {rb.HULL_BAND_WIDTH:g} x the bounding-box diagonal "
               "to its boundary; 'interior', the other grid points inside; 'boundary', the grid "
               "points outside moved onto the hull boundary (its edges, where the slivers are). "
               "Per set: the median over F1..F10 of max error in the region / max error in the "
               "interior; orders of convergence from the geometric means over F1..F10 of the RMS "
               "errors of the two sets, h ~ n^-1/2 (the CSV has the means).")
    results.sections.append(("Accuracy near the hull", results.table(
        "accuracy_hull_band", rows, caption, columns)))


def write_energy_tables(records, peer_energy, sets, results):
    rows = []
    for s in sets:
        for g in GRADIENTS:
            for function in rb.TEST_FUNCTIONS:
                pick = {r["row"]: r for r in records if r["set"] == s and
                        r["function"] == function and r.get("gradients") == g and "energy" in r}
                d, o = pick.get(f"CT Delaunay {g}"), pick.get(f"CT DDT-energy {g}")
                if not d or not o:
                    continue
                rows.append({"set": s, "function": function, "gradients": g,
                             "energy Delaunay": d["energy"], "energy DDT": o["energy"],
                             "reduction %": 100 * (1 - o["energy"] / d["energy"]),
                             "core Delaunay": d["core_energy"],
                             "core DDT": o["core_energy"],
                             "core reduction %":
                                 100 * (1 - o["core_energy"] / d["core_energy"]),
                             "largest face share Delaunay": d["largest_face_share"],
                             "swaps": o["swaps"], "rounds": o["rounds"],
                             "kept round": o["kept_round"]})
                # estimated gradients start from those of the Delaunay row and the pass of
                # lowest energy is kept, so the DDT never ends above the Delaunay energy either
                results.check(float(o["energy"]) <= float(d["energy"]) * (1 + 1e-12),
                              f"{s} {function}: DDT energy {o['energy']} above Delaunay "
                              f"{d['energy']} with {g} gradients")
    results.table("energy_all", rows, "Thin-plate energy of the CT spline on Delaunay and on the "
                  "energy DDT (from Delaunay; estimated gradients re-estimated, at most 3 flip "
                  "passes, the one of lowest energy kept). 'core' = the faces whose centroid is at "
                  f"least {CORE_MARGIN:g} x the bounding-box diagonal inside the hull.")
    summary = []
    for s in sets:
        for g in GRADIENTS:
            mine = [r for r in rows if r["set"] == s and r["gradients"] == g]
            if mine:
                summary.append({
                    "set": s, "gradients": g,
                    "median reduction %": float(np.median([r["reduction %"] for r in mine])),
                    "median core reduction %":
                        float(np.median([r["core reduction %"] for r in mine])),
                    "median largest face share (Delaunay)":
                        float(np.median([r["largest face share Delaunay"] for r in mine])),
                    "median swaps": float(np.median([r["swaps"] for r in mine]))})
    results.sections.append(("Energy: DDT over Delaunay", results.table(
        "energy_summary", summary, "Median over F1..F10 of the thin-plate energy reduction of the "
        "energy DDT over Delaunay (CT spline, same gradients). The total is often held by one hull "
        "sliver that no swap can remove; the core energy is that of the faces whose centroid is at "
        f"least {CORE_MARGIN:g} x the bounding-box diagonal inside the hull.")))
    if peer_energy:
        ours = {(r["set"], r["function"], r["row"]): r for r in records if "energy" in r}
        table = []
        for p in peer_energy:
            line = {"set": p["set"], "function": p["function"], "peer": p["row"],
                    "peer energy": p["energy"], "peer core": p["core_energy"],
                    "route": p["route"]}
            for g in ("global-curvature", "global-energy"):
                for t in ("Delaunay", "DDT-energy"):
                    o = ours.get((p["set"], p["function"], f"CT {t} {g}"))
                    if o:
                        line[f"ours CT {t} {g} core"] = o["core_energy"]
            table.append(line)
        results.table("energy_peers", table, "Thin-plate energy of the peers' cubic interpolants "
                      "(computed independently by quadrature of their exact Hessians, see "
                      "studies/accuracy_peers.py) next to ours with estimated gradients.")


def energy_picture(work, results):
    """Delaunay and the energy DDT of set 1 / F1 (exact gradients), faces coloured by energy."""
    x, y = rb.node_set("set1")
    prefix = os.path.join(work, "set1_F1_faces_")
    panels = []
    for title, row in (("Delaunay", "CT Delaunay exact"), ("energy DDT", "CT DDT-energy exact")):
        triangles, energy = face_energies(prefix, row)
        panels.append((f"{title}, set 1, F1, exact gradients", triangles, energy))
    energy_figure.plot_triangulations_by_energy(np.c_[x, y], panels,
                                                results.path("energy_delaunay_vs_ddt.png"))


# --- 2. fairness ---------------------------------------------------------------------------------

def fairness_section(ddt, work, results, quick):
    tables = fairness_study.run(ddt, os.path.join(work, "fairness"), results.out, quick)
    for name, (rows, caption) in tables.items():
        results.sections.append((name, results.table(name, rows, caption)))


# --- 3. robustness -------------------------------------------------------------------------------

ROBUSTNESS_COLUMNS = ["case", "kernel", "outcome", "sites", "vertices", "delaunay_bad_faces",
                      "delaunay_non_delaunay_edges", "swaps", "hit_swap_cap", "ddt_bad_faces",
                      "values_not_finite", "queries_without_value", "max_error_at_sites",
                      "energy_after",
                      "exception", "seconds"]


def robustness_ours(exe, path, case, kernel, cap, work):
    """One case with one kernel, in its own process: a crash or a hang is an outcome."""
    out = os.path.join(work, f"robust_{case}_{kernel}.json")
    command = [exe, "robustness", "--input", path, "--kernel", kernel, "--max-swaps", str(cap),
               "--out", out]
    row = {"case": case, "kernel": kernel}
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=CASE_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return {**row, "outcome": f"hang (killed after {CASE_TIMEOUT_S} s)"}
    if done.returncode < 0:
        return {**row, "outcome": f"crash (signal {-done.returncode})"}
    if done.returncode != 0:
        return {**row, "outcome": f"exit {done.returncode}", "exception": done.stderr.strip()}
    with open(out) as f:
        row.update(json.load(f))
    bad = (row.get("delaunay_bad_faces", 0) + row.get("ddt_bad_faces", 0) +
           row.get("values_not_finite", 0) + (0 if row.get("ddt_structure_valid", True) else 1))
    if row.get("exception", "none") != "none":
        row["outcome"] = "exception"
    elif row.get("dimension", 2) < 2:
        row["outcome"] = "no 2D triangulation (collinear sites), nothing to flip"
    else:
        row["outcome"] = "invalid or not finite" if bad else "ok"
    if row.get("vertices", row.get("sites")) != row.get("sites"):
        row["outcome"] += (f"; {row['sites'] - row['vertices']} duplicate sites merged by the "
                           "triangulation")
    return row


def robustness_study(exe, work, results, quick):
    cases = degenerate_data.cases(quick)
    ours, peers = [], []
    for case, data in cases.items():
        path = os.path.join(work, f"case_{case}.csv")
        degenerate_data.write_case_csv(path, data)
        for kernel in KERNELS:
            row = robustness_ours(exe, path, case, kernel, 100 * len(data.x), work)
            ours.append(row)
            if kernel in EXACT_KERNELS:
                results.check(row["outcome"].startswith(("ok", "no 2D triangulation")) and
                              not row.get("hit_swap_cap"),
                              f"robustness {case} {kernel}: {row['outcome']} "
                              f"{row.get('exception', '')}")
        for peer in robustness_peers.PEERS:
            peers.append(robustness_peers.run_peer_case(peer, data, CASE_TIMEOUT_S, case))
        print(f"robustness: {case} done", file=sys.stderr)
    descriptions = "; ".join(f"{c}: {d.description}" for c, d in cases.items())
    results.sections.append(("Robustness, ours", results.table(
        "robustness_ours", ours,
        "The energy flipper (exact gradients, swap cap 100 x sites) after CGAL's Delaunay "
        "triangulation, per case and kernel; each run in its own process with a "
        f"{CASE_TIMEOUT_S} s limit. Bad faces and non-Delaunay edges are decided exactly "
        "(Epick predicates on the coordinates), whatever the kernel. Cases: " + descriptions,
        ROBUSTNESS_COLUMNS)))
    results.sections.append(("Robustness, peers", results.table(
        "robustness_peers", peers,
        "The peers on the same cases (each in its own process); see "
        "studies/robustness_peers.py for the columns.", list(robustness_peers.SUMMARY_COLUMNS))))


# --- 4. performance ------------------------------------------------------------------------------

CT_DELAUNAY = ("delaunay_seconds", "gradients_global_curvature_seconds")
CT_DDT = CT_DELAUNAY + ("ddt_energy_seconds",)
OUR_METHODS = (  # (label, construction stages, query key)
    ("ours CT on Delaunay, walk", CT_DELAUNAY, "ct_delaunay"),
    ("ours CT on Delaunay, grid locator", CT_DELAUNAY + ("locator_seconds",), "ct_delaunay_jump"),
    ("ours CT on Delaunay, batch", CT_DELAUNAY, "ct_delaunay_batch"),
    ("ours CT on energy DDT, walk", CT_DDT, "ct_ddt"),
    ("ours CT on energy DDT, batch", CT_DDT, "ct_ddt_batch"),
    ("ours linear on Delaunay", ("delaunay_seconds",), "linear_delaunay"),
    ("CGAL Sibson C1", ("delaunay_seconds", "sibson_gradient_fitting_seconds"), "sibson"),
)


def repeats_at(n):
    """Best of 3 where a run is short; one run from 1e5 nodes on."""
    return 3 if n <= 10 ** 4 else 1


def performance_study(exe, work, results, quick):
    sizes = [10 ** 3, 10 ** 4] if quick else [10 ** 3, 10 ** 4, 10 ** 5, 10 ** 6]
    m = 10 ** 4 if quick else 10 ** 5
    rows = []
    q_random, q_sorted = performance_peers.query_sets(m, PERFORMANCE_QUERY_SEED)
    qr, qs = os.path.join(work, "perf_q_random.csv"), os.path.join(work, "perf_q_sorted.csv")
    performance_peers.write_queries_csv(qr, q_random)
    performance_peers.write_queries_csv(qs, q_sorted)
    for n in sizes:
        nodes = os.path.join(work, f"perf_nodes_{n}.csv")
        performance_peers.write_nodes_csv(nodes, performance_peers.random_nodes(
            n, PERFORMANCE_NODE_SEED))
        out = os.path.join(work, f"perf_{n}.json")
        repeats = repeats_at(n)
        if run([exe, "performance", "--nodes", nodes, "--queries-random", qr, "--queries-sorted",
                qs, "--out", out, "--repeats", str(repeats)], f"ddt_study performance {n}",
               results, timeout=3600):
            with open(out) as f:
                r = json.load(f)
            for label, stages, key in OUR_METHODS:
                if f"{key}_random_queries_per_second" not in r:
                    continue
                rows.append({"method": label, "nodes": n, "queries": m, "repeats": repeats,
                             "construct_seconds": sum(r[s] for s in stages),
                             "queries_per_second_random": r[f"{key}_random_queries_per_second"],
                             "queries_per_second_sorted": r[f"{key}_sorted_queries_per_second"],
                             "note": f"swaps {r['ddt_energy_swaps']}"
                             if key.startswith("ct_ddt") else ""})
        print(f"performance: ours at {n} done", file=sys.stderr)
    for peer in performance_peers.PEERS:
        for p in performance_peers.time_peer_sizes(peer, sizes, m=m, repeats=repeats_at,
                                                   budget_s=PEER_BUDGET_S,
                                                   node_seed=PERFORMANCE_NODE_SEED,
                                                   query_seed=PERFORMANCE_QUERY_SEED):
            rows.append({"method": peer, "nodes": p["nodes"], "queries": p["queries"],
                         "repeats": p["repeats"], "construct_seconds": p["construct_seconds"],
                         "queries_per_second_random": p["queries_per_second_random"],
                         "queries_per_second_sorted": p["queries_per_second_sorted"],
                         "note": "; ".join(str(p[k]) for k in ("status", "note", "first_warning")
                                           if p[k] and p[k] != "ok")})
        print(f"performance: {peer} done", file=sys.stderr)
    add_ratios(rows)
    add_growth(rows)
    results.sections.append(("Performance", results.table(
        "performance", rows,
        "Construction (triangulation + gradients [+ optimization]) and evaluation throughput on "
        f"n uniform random nodes (Franke F1) and {m} queries, random order or Hilbert-sorted, "
        "every method in the same run on the same files; best of 'repeats'. A peer whose "
        f"construction took over {PEER_BUDGET_S} s is not run at the next size. Ratios are "
        "against "
        "SciPy's CloughTocher2DInterpolator at the same n (construction: its time / ours; "
        "queries: ours / its); the growth exponent p fits time ~ n^p against the previous n. "
        "Our queries: 'walk' starts each point location at the previous query's face; 'grid "
        "locator' jumps with a Grid_point_locator_2 (its construction is counted), then walks; "
        "'batch' is one values() call on the whole set (Hilbert sort included, all cores).",
        ["method", "nodes", "construct_seconds", "construction growth exponent",
         "construction speed-up vs scipy-ct",
         "queries_per_second_random", "random query speed-up vs scipy-ct",
         "queries_per_second_sorted", "sorted query speed-up vs scipy-ct", "note"])))
    performance_plot(rows, results)


def add_ratios(rows):
    base = {r["nodes"]: r for r in rows if r["method"] == "scipy-ct" and
            r["construct_seconds"] not in ("", None)}
    for r in rows:
        b = base.get(r["nodes"])
        if not b or r["construct_seconds"] in ("", None):
            continue
        r["construction speed-up vs scipy-ct"] = b["construct_seconds"] / r["construct_seconds"]
        for k in ("random", "sorted"):
            r[f"{k} query speed-up vs scipy-ct"] = (r[f"queries_per_second_{k}"] /
                                                    b[f"queries_per_second_{k}"])


def add_growth(rows):
    """The exponent p of construction time ~ n^p between consecutive sizes of one method."""
    previous = {}
    for r in rows:
        t = r["construct_seconds"]
        if t in ("", None):
            continue
        p = previous.get(r["method"])
        if p:
            r["construction growth exponent"] = (np.log(t / p["construct_seconds"]) /
                                                 np.log(r["nodes"] / p["nodes"]))
        previous[r["method"]] = r


def performance_plot(rows, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    for method in dict.fromkeys(r["method"] for r in rows):
        mine = [r for r in rows if r["method"] == method and r["construct_seconds"] not in ("",)]
        if not mine:
            continue
        n = [r["nodes"] for r in mine]
        axes[0].loglog(n, [r["construct_seconds"] for r in mine], "o-", label=method)
        axes[1].loglog(n, [r["queries_per_second_random"] for r in mine], "o-", label=method)
    axes[0].set(xlabel="nodes n", ylabel="construction seconds", title="construction")
    axes[1].set(xlabel="nodes n", ylabel="queries per second (random order)",
                title="evaluation throughput")
    for a in axes:
        a.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    figure.savefig(results.path("performance.png"), dpi=130)
    plt.close(figure)


# --- the index -----------------------------------------------------------------------------------

def machine():
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if "model name" in line)
    except (OSError, StopIteration):
        pass
    import matplotlib
    import scipy
    cgal = "unknown"
    try:
        with open("/usr/include/CGAL/version.h") as f:
            cgal = next(line.split()[2] for line in f
                        if line.startswith("#define CGAL_VERSION "))
    except (OSError, StopIteration, IndexError):
        pass
    memory = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2 ** 30
    return (f"{model}, {os.cpu_count()} cores, {memory:.0f} GiB, {platform.platform()}; "
            f"CGAL {cgal}, "
            f"Python {platform.python_version()}, NumPy {np.__version__}, SciPy "
            f"{scipy.__version__}, matplotlib {matplotlib.__version__}")


def write_index(results, quick, seconds):
    with open(results.path("studies.md"), "w") as out:
        out.write("# Studies: Delaunay vs data-dependent triangulations, peers, robustness, "
                  "performance\n\n")
        out.write(f"Run {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC "
                  f"({'quick' if quick else 'full'} mode, {seconds:.0f} s) on {machine()}; "
                  f"load average at the end {os.getloadavg()[0]:.1f} (1 min) / "
                  f"{os.getloadavg()[2]:.1f} (15 min).\n"
                  "Regenerate with `python3 benchmark/run_studies.py"
                  f"{' --quick' if quick else ''}`.\n\n")
        out.write("Checks: " + ("all passed" if not results.failed_checks else
                                "FAILED:\n" + "\n".join(f"- {c}" for c in results.failed_checks))
                  + "\n\nAccuracy tables: accuracy_summary.md, accuracy_<set>.md, "
                  "accuracy_all.csv; figures: energy_delaunay_vs_ddt.png, performance.png, "
                  "fairness_wigley_triangulations.png.\n\n")
        for title, text in results.sections:
            out.write(f"## {title}\n\n{text}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="small sizes (smoke test, < 2 min)")
    parser.add_argument("--out", help="output folder")
    parser.add_argument("--study-exe", default=os.path.join(ROOT, "build", "bin", "ddt_study"))
    parser.add_argument("--ddt", default=os.path.join(ROOT, "build", "bin", "ddt"))
    parser.add_argument("--only", choices=("accuracy", "fairness", "robustness", "performance"),
                        help="run one study")
    args = parser.parse_args()
    for exe in (args.study_exe, args.ddt):
        if not os.access(exe, os.X_OK):
            sys.exit(f"run_studies: {exe} not found; build with -DDDT_BUILD_BENCHMARKS=ON")
    out = args.out or os.path.join(ROOT, *(("build", "study-quick") if args.quick
                                           else ("benchmark", "results")))
    results = Results(out)
    work = os.path.join(out, "work") if args.quick else os.path.join(HERE, "results", "tmp")
    os.makedirs(work, exist_ok=True)
    start = time.perf_counter()
    studies = {"accuracy": lambda: accuracy_study(args.study_exe, work, results, args.quick),
               "fairness": lambda: fairness_section(args.ddt, work, results, args.quick),
               "robustness": lambda: robustness_study(args.study_exe, work, results, args.quick),
               "performance": lambda: performance_study(args.study_exe, work, results,
                                                        args.quick)}
    for name, study in studies.items():
        if args.only in (None, name):
            t = time.perf_counter()
            study()
            print(f"{name}: {time.perf_counter() - t:.1f} s", file=sys.stderr)
    write_index(results, args.quick, time.perf_counter() - start)
    print(f"run_studies: results in {out}; "
          f"{len(results.failed_checks)} failed checks", file=sys.stderr)
    return 1 if results.failed_checks else 0


if __name__ == "__main__":
    sys.exit(main())
