#!/usr/bin/python3
"""Compares two traces of the sinkage field (dutycycle_sinkage_trace's output: one line per sample,
"soil run dt_ms sample s_m R_N ...") run by run: the largest relative change of the sinkage s and
the largest change of the rolling resistance R relative to the run's largest |R| (as the tests
measure R against the Lagrangian reference), and the sample where each occurs.

Usage: benchmarks/compare_sinkage.py BEFORE AFTER
  e.g. before and after a speed-up (the same grid), or a resolution against a finer one (the grid
  study: the finer trace as BEFORE, the reference).
"""
import sys
from collections import OrderedDict


def read(path):
    runs = OrderedDict()
    for line in open(path):
        f = line.split()
        runs.setdefault((f[0], f[1], f[2]), []).append((int(f[3]), float(f[4]), float(f[5])))
    return runs


def compare(before, after):
    """Per run: (largest relative change of s, its sample, largest change of R / max |R|, its sample)."""
    out = OrderedDict()
    for key, a in before.items():
        b = after.get(key)
        if b is None or len(b) != len(a):
            raise SystemExit("%s: %s in one trace, %s in the other" % (" ".join(key), len(a), b and len(b)))
        scale = max(1.0, max(abs(R) for _, _, R in a))
        ds, dR = (0.0, 0), (0.0, 0)
        for (i, s0, R0), (_, s1, R1) in zip(a, b):
            ds = max(ds, (abs(s1 / s0 - 1.0), i))
            dR = max(dR, (abs(R1 - R0) / scale, i))
        out[key] = (ds[0], ds[1], dR[0], dR[1], scale)
    return out


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    result = compare(read(sys.argv[1]), read(sys.argv[2]))
    print("%-18s %-12s %5s  %-22s %-22s" % ("soil", "run", "dt ms", "max |ds|/s (sample)", "max |dR|/max|R| (sample)"))
    for (soil, run, dt), (ds, i, dR, j, scale) in result.items():
        print("%-18s %-12s %5s  %.2e (%5d)          %.2e (%5d)   max|R| %.0f N" % (soil, run, dt, ds, i, dR, j, scale))
    print("largest: s %.2e, R %.2e of max |R|" % (max(v[0] for v in result.values()), max(v[2] for v in result.values())))


if __name__ == "__main__":
    main()
