#!/usr/bin/python3
"""The sinkage field's grid study (model.md §14, "Numerics"): how far each refinement moves the
field at the bench's 1 kHz, each resolution next to its cost.

Usage: benchmarks/sinkage_grid_study.py [--build build] [--dt-ms 1] [--no-cost]

A resolution is memory cells across the tyre width b x lattice intervals per cell / lattice rows
across b (the default 48x2/24: 1 cm cells, 5 mm intervals, 2 cm rows). Over the benchmark runs
(sinkage_runs.hpp: fertile loam and moist heavy clay, T6.180 at 27.8 kN, K_e = 2e8 Pa/m; a pivot
about the contact centre C and a locked pivot about K 0.30 m aside, 30 deg at 5 deg/s, and a roll
at 2 m/s over 2 m), each pair (coarse, refined) prints the largest relative difference of the
sinkage s over the run's samples and the largest difference of the rolling resistance R relative
to the run's largest |R| (benchmarks/compare_sinkage.py), for the pivots and the roll; then the
K_e -> infinity limit (fertile loam rolled 3.7 m at 1 m/s against the one-sided arc, as the test
suite's case) and the CPU time per 1 ms sample on moist heavy clay (BM_SinkageGrid).

What it showed (model.md §14): the memory's cell carries the error (second order: 24 -> 48 cells
1.0 % of the clay pivot's s at 1 kHz, 48 -> 96 0.4 %), the lattice's intervals and rows hardly;
the memory is Lagrangian (no re-map at all in the pivots about C, one whole-cell shift in the clay
pivot about K), so the sample rate is not the cause (24 cells: 0.7 % at 20 ms, 1.0 % at 1 ms).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_sinkage  # noqa: E402

DEFAULT = (48, 2, 24)
# (label, coarse, refined); a resolution is (cells across, intervals per cell, lattice rows)
PAIRS = [
    ("memory and intervals x2", DEFAULT, (96, 2, 24)),
    ("memory x2", DEFAULT, (96, 1, 24)),
    ("lattice intervals x2", DEFAULT, (48, 4, 24)),
    ("lattice rows x2", DEFAULT, (48, 2, 48)),
    ("margin x2", DEFAULT, DEFAULT + ("margin",)),
    ("before: 24x4/24 -> 48x4/48", (24, 4, 24), (48, 4, 48)),
]
COSTS = [(24, 4, 24), (48, 2, 24), (48, 4, 48), (96, 2, 24)]


def label(res):
    return "%dx%d/%d%s" % (res[0], res[1], res[2], " margin x2" if len(res) > 3 else "")


def trace(build, res, dt_ms, tmp):
    path = os.path.join(tmp, label(res).replace("/", "_").replace(" ", "_") + "_%d.txt" % dt_ms)
    if not os.path.exists(path):
        with open(path, "w") as out:
            subprocess.run([os.path.join(build, "benchmarks", "dutycycle_sinkage_trace"), "--cells", str(res[0]),
                            "--subdivisions", str(res[1]), "--rows", str(res[2]), "--margin-scale",
                            "2" if len(res) > 3 else "1", "--dt-ms", str(dt_ms)],
                           stdout=out, stderr=subprocess.DEVNULL, check=True)
    return compare_sinkage.read(path)


def arc(build, res):
    """(s error, R error) of the K_e -> infinity roll against the one-sided arc, relative."""
    f = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_sinkage_trace"), "--arc", "--cells", str(res[0]),
                        "--subdivisions", str(res[1]), "--rows", str(res[2])],
                       capture_output=True, text=True, check=True).stdout.split()
    s, R, s_arc, R_arc = map(float, f[1:5])
    return s / s_arc - 1.0, R / R_arc - 1.0


def costs(build):
    """{resolution: {run: us per sample}} from BM_SinkageGrid (moist heavy clay, 1 ms)."""
    out = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_benchmarks"), "--benchmark_format=json",
                          "--benchmark_filter=BM_SinkageGrid", "--benchmark_min_time=0.01",
                          "--benchmark_repetitions=2"], capture_output=True, text=True, check=True).stdout
    result = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        parts = b["label"].split("/")  # soil/run/dt/CxS/R (the run's name may hold a '/')
        res = tuple(int(v) for v in parts[-2].split("x")) + (int(parts[-1]),)
        run = "/".join(parts[1:-3])
        us = b["time_per_sample"] * 1e6
        entry = result.setdefault(res, {})
        entry[run] = min(us, entry.get(run, float("inf")))
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(os.path.dirname(__file__), "..", "build"))
    parser.add_argument("--dt-ms", type=int, default=1, help="sample period (default 1 ms, the bench's)")
    parser.add_argument("--no-cost", action="store_true", help="accuracy only (no benchmark run)")
    options = parser.parse_args()
    build = os.path.abspath(options.build)
    print("sinkage field grid study: samples of %d ms; largest differences over each run's samples" % options.dt_ms)
    print("%-28s %-24s %-14s %-14s %-14s %-14s" % ("refinement", "coarse -> refined", "pivot C: ds/s",
                                                   "pivot K: ds/s", "pivot K: dR", "roll: ds/s, dR"))
    with tempfile.TemporaryDirectory() as tmp:
        for name, coarse, fine in PAIRS:
            result = compare_sinkage.compare(trace(build, fine, options.dt_ms, tmp),
                                             trace(build, coarse, options.dt_ms, tmp))

            def worst(run, column):
                return max(v[column] for k, v in result.items() if k[1] == run)
            print("%-28s %-24s %-14s %-14s %-14s %s" % (
                name, label(coarse) + " -> " + label(fine), "%.2e" % worst("pivot", 0), "%.2e" % worst("pivot-0.30m", 0),
                "%.2e" % worst("pivot-0.30m", 2), "%.2e, %.2e" % (worst("roll-2m/s", 0), worst("roll-2m/s", 2))))
    cost = {} if options.no_cost else costs(build)
    print()
    print("%-12s %-24s %s" % ("resolution", "K_e->inf arc: s, R", "us per 1 ms sample, clay: pivot K / roll"))
    for res in COSTS:
        s_arc, R_arc = arc(build, res)
        c = cost.get(res, {})
        print("%-12s %-24s %s" % (label(res) + (" (default)" if res == DEFAULT else ""), "%+.1e, %+.1e" % (s_arc, R_arc),
                                  "%.1f / %.1f" % (c["pivot-0.30m"], c["roll-2m/s"]) if c else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
