#!/usr/bin/env python3
"""Compares two outputs of rt_step_trace (or runs the two commands that print them): the same
presets and samples, the same status bits, each double equal to REL relative (or both within
ABS of 0: a set-point that is 0 in one build is 0 in the other). Prints, per preset, how many
samples agree bit for bit and the largest relative difference.
Usage: compare_traces.py [--rel 1e-12] [--rel-for PRESET=REL ...] [--abs 1e-9] --run-a "CMD ARGS" --run-b "CMD ARGS"  (run, stdout read)
       compare_traces.py [--rel 1e-12] A.txt B.txt
Exit 0 when they agree, 1 otherwise."""
import argparse
import shlex
import subprocess
import sys


def read(source):
    if isinstance(source, list):
        result = subprocess.run(source, capture_output=True, text=True)
        if result.returncode != 0:
            raise SystemExit(f"compare_traces.py: {' '.join(source)}: exit {result.returncode}: {result.stderr.strip()}")
        return result.stdout.splitlines()
    with open(source, encoding="utf-8") as f:
        return f.read().splitlines()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rel", type=float, default=1e-12)
    parser.add_argument("--rel-for", action="append", default=[], metavar="PRESET=REL",
                        help="another relative tolerance for one preset (the reason goes where it is given)")
    parser.add_argument("--abs", type=float, default=1e-9, help="N or bar: what counts as 0")
    parser.add_argument("--run-a", help="a command line (words split as by a shell)")
    parser.add_argument("--run-b")
    parser.add_argument("files", nargs="*")
    args = parser.parse_args()
    if args.run_a:
        a, b = read(shlex.split(args.run_a)), read(shlex.split(args.run_b))
    else:
        a, b = read(args.files[0]), read(args.files[1])
    if len(a) != len(b) or not a:
        print(f"FAIL: {len(a)} against {len(b)} lines")
        return 1
    tolerance = {}
    for item in args.rel_for:
        preset, _, value = item.partition("=")
        try:
            tolerance[preset] = float(value)
        except ValueError:
            parser.error(f"--rel-for {item}: expected PRESET=REL")
    bad, stats = 0, {}
    for la, lb in zip(a, b):
        fa, fb = la.split(), lb.split()
        preset = fa[0]
        same, worst = stats.setdefault(preset, [0, 0.0])
        if fa[:2] != fb[:2] or fa[5] != fb[5]:
            bad += 1
            if bad <= 5:
                print(f"FAIL: {la!r} against {lb!r} (sample or status)")
            continue
        xa, xb = [float.fromhex(v) for v in fa[2:5]], [float.fromhex(v) for v in fb[2:5]]
        for x, y in zip(xa, xb):
            if x == y:
                continue
            rel = abs(x - y) / max(abs(x), abs(y))
            if not (abs(x) <= args.abs and abs(y) <= args.abs):
                worst = max(worst, rel)
                allowed = tolerance.get(preset, args.rel)
                if rel > allowed:
                    bad += 1
                    if bad <= 5:
                        print(f"FAIL: {la!r} against {lb!r}: relative difference {rel:.3g} > {allowed:g}")
        stats[preset] = [same + (fa[2:5] == fb[2:5]), worst]
    counts = {}
    for line in a:
        counts[line.split()[0]] = counts.get(line.split()[0], 0) + 1
    for preset, (same, worst) in stats.items():
        print(f"{preset}: {same} of {counts[preset]} samples bit for bit, largest relative difference {worst:.3g}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
