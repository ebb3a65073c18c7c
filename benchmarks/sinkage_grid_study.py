#!/usr/bin/python3
"""The sinkage field's grid study (model.md §14, "Numerics"): each resolution's accuracy next to
its cost.

Usage: benchmarks/sinkage_grid_study.py [--build build] [--no-cost]

For each resolution (cells across the tyre width b x lattice intervals per cell; the default is
24 x 4: 2 cm cells, 5 mm intervals, one balance per 5 mm of tread travel), over the benchmark runs
(sinkage_runs.hpp: fertile loam and moist heavy clay, T6.180 at 27.8 kN, K_e = 2e8 Pa/m; a pivot
about the contact centre and a locked pivot 0.30 m aside, 30 deg at 5 deg/s, and a roll at 2 m/s
over 2 m; samples of 5 ms):
  * the largest relative difference of s and the largest difference of R relative to the run's
    largest |R| from the finest grid, 96 x 4 (48 x 4 against 48 x 8 shows the lattice's own
    convergence: 2e-4 in s);
  * the K_e -> infinity limit: fertile loam rolled 3.7 m at 1 m/s (2 cm samples) against the
    one-sided arc with this k (as the test suite's case);
  * the cost: CPU time per 1 ms sample on moist heavy clay (BM_SinkageGrid), the locked pivot and
    the roll.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_sinkage  # noqa: E402

REFERENCE = (96, 4)
RESOLUTIONS = [(12, 2), (12, 4), (16, 4), (24, 2), (24, 4), (24, 8), (48, 4), (48, 8)]


def trace(build, cells, subdivisions, path, margin_scale=1.0):
    with open(path, "w") as out:
        subprocess.run([os.path.join(build, "benchmarks", "dutycycle_sinkage_trace"), "--cells", str(cells),
                        "--subdivisions", str(subdivisions), "--margin-scale", str(margin_scale), "--dt-ms", "5"],
                       stdout=out, check=True)


def arc(build, cells, subdivisions):
    """(s error, R error) of the K_e -> infinity roll against the one-sided arc, relative."""
    f = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_sinkage_trace"), "--arc", "--cells", str(cells),
                        "--subdivisions", str(subdivisions)], capture_output=True, text=True, check=True).stdout.split()
    s, R, s_arc, R_arc = map(float, f[1:5])
    return s / s_arc - 1.0, R / R_arc - 1.0


def costs(build):
    """{(cells, subdivisions): {run: us per sample}} from BM_SinkageGrid (moist heavy clay, 1 ms)."""
    out = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_benchmarks"), "--benchmark_format=json",
                          "--benchmark_filter=BM_SinkageGrid", "--benchmark_min_time=0.01",
                          "--benchmark_repetitions=2"], capture_output=True, text=True, check=True).stdout
    result = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        parts = b["label"].split("/")  # soil/run/dt/cellsxsubdivisions (the run's name may hold a '/')
        grid = tuple(int(v) for v in parts[-1].split("x"))
        run = "/".join(parts[1:-2])
        us = b["time_per_sample"] * 1e6
        entry = result.setdefault(grid, {})
        entry[run] = min(us, entry.get(run, float("inf")))
    return result


def accuracy(build, tmp, grids, margin=False):
    """{grid: (max ds/s over pivots, max dR over pivots, max ds/s rolls, max dR rolls)} against REFERENCE."""
    reference_path = os.path.join(tmp, "reference.txt")
    if not os.path.exists(reference_path):
        trace(build, *REFERENCE, reference_path)
    reference = compare_sinkage.read(reference_path)
    out = {}
    for grid in grids:
        path = os.path.join(tmp, "%dx%d%s.txt" % (grid[0], grid[1], "m" if margin else ""))
        trace(build, grid[0], grid[1], path, 2.0 if margin else 1.0)
        result = compare_sinkage.compare(reference, compare_sinkage.read(path))
        pivots = [v for k, v in result.items() if k[1].startswith("pivot")]
        rolls = [v for k, v in result.items() if k[1].startswith("roll")]
        out[grid] = (max(v[0] for v in pivots), max(v[2] for v in pivots), max(v[0] for v in rolls),
                     max(v[2] for v in rolls))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(os.path.dirname(__file__), "..", "build"))
    parser.add_argument("--no-cost", action="store_true", help="accuracy only (no benchmark run)")
    options = parser.parse_args()
    build = os.path.abspath(options.build)
    cost = {} if options.no_cost else costs(build)
    print("sinkage field grid study: against %dx%d, samples of 5 ms; cost per 1 ms sample on moist heavy clay"
          % REFERENCE)
    print("%-12s %-26s %-26s %-22s %s" % ("grid", "pivots: max ds/s, dR/|R|", "roll: max ds/s, dR/|R|",
                                         "K_e->inf arc: s, R", "us per sample: pivot 0.30 m / roll"))
    with tempfile.TemporaryDirectory() as tmp:
        table = accuracy(build, tmp, RESOLUTIONS)
        table_margin = accuracy(build, tmp, [(24, 4)], margin=True)
        for grid in RESOLUTIONS + [None]:
            label = "%dx%d" % grid if grid else "24x4 margin x2"
            a = table[grid] if grid else table_margin[(24, 4)]
            s_arc, R_arc = arc(build, *(grid or (24, 4)))
            c = cost.get(grid, {}) if grid else {}
            print("%-12s %-26s %-26s %-22s %s" % (
                label + (" (default)" if grid == (24, 4) else ""), "%.2e, %.2e" % (a[0], a[1]),
                "%.2e, %.2e" % (a[2], a[3]), "%+.1e, %+.1e" % (s_arc, R_arc),
                "%.1f / %.1f" % (c["pivot-0.30m"], c["roll-2m/s"]) if c else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
