#!/usr/bin/python3
"""Compares the numbers of two runs of the tools: how far did a change move them?

  compare_outputs.py tables OLD_DIR NEW_DIR
      every file of two table catalogs (make -C share/tables OUT=...): text files token by token
      (the text between the numbers must be the same), binary files byte by byte, then as
      little-endian float64 where their lengths agree;
  compare_outputs.py filter OLD_BIN NEW_BIN [--rows 100000] [--model paper] [--wheel rolling]
      soil-sinkage's filter mode on random rows (n, k_c, k_phi, c, phi and W varying per row)
      through both builds; each row whose output differs is run again through both as a single
      case in JSON (full double precision), which shows the unrounded difference behind it.
  compare_outputs.py transient OLD_BIN NEW_BIN [--tractor t4-75-4rm]
      dutycycle-gen --model transient through both builds on every soil of the catalog, each
      a pivot (lock-to-lock standing, free and locked wheel) and a headland turn at 2 m/s, in
      both conventions (paper, scm), at 1 kHz: the transient step's outputs over whole runs.

Prints, per column (CSV/TSV) or per file, the largest relative difference, and how many
numbers differ in their printed last digit only (a flip: the tools print fixed decimals, so two
values a few ulp apart round differently when they straddle a rounding boundary; such a
difference is one unit of the last decimal, which can exceed 1e-12 relative while the values
themselves do not). Exit 1 if any difference is larger than --tolerance (default 1e-12) and not
a last-digit flip, or if the text between the numbers differs.
"""
import argparse
import json
import os
import random
import re
import struct
import subprocess
import sys
import tempfile

NUMBER = re.compile(rb"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")
SHA = re.compile(rb"[0-9a-f]{64}")


def decimals(token):
    """Digits after the point of a fixed-notation token; None if it has an exponent."""
    if b"e" in token or b"E" in token:
        return None
    return len(token.split(b".")[1]) if b"." in token else 0


class Stats:
    def __init__(self):
        self.worst = {}  # key -> (relative difference, old, new)
        self.flips = {}
        self.count = {}
        self.changed = {}

    def add(self, key, old_token, new_token):
        self.count[key] = self.count.get(key, 0) + 1
        if old_token == new_token:
            self.worst.setdefault(key, (0.0, old_token, new_token))
            return False
        self.changed[key] = self.changed.get(key, 0) + 1
        old, new = float(old_token), float(new_token)
        scale = max(abs(old), abs(new))
        rel = abs(new - old) / scale if scale else 0.0
        places = decimals(old_token)
        flip = places is not None and places == decimals(new_token) and abs(
            int(old_token.replace(b".", b"")) - int(new_token.replace(b".", b""))) == 1
        if flip:
            self.flips[key] = self.flips.get(key, 0) + 1
        if rel > self.worst.get(key, (0.0,))[0]:
            self.worst[key] = (rel, old_token, new_token)
        return flip

    def report(self, tolerance):
        bad = False
        for key in self.count:
            rel, old, new = self.worst.get(key, (0.0, b"", b""))
            flips = self.flips.get(key, 0)
            over = rel > tolerance and not flips
            bad = bad or over
            changed = self.changed.get(key, 0)
            line = "  %-44s %7d numbers, %6d changed, max rel. diff %.2e" % (key[:44], self.count[key], changed, rel)
            if rel:
                line += " (%s -> %s)" % (old.decode(), new.decode())
            if flips:
                line += ", %d last-digit flips" % flips
            print(line + ("  OVER TOLERANCE" if over else ""))
        return not bad


def compare_text(key_prefix, old, new, stats, columns=True):
    """Token-wise comparison; per column for delimited tables. False if the text differs."""
    old_lines, new_lines = old.split(b"\n"), new.split(b"\n")
    if len(old_lines) != len(new_lines):
        print("  %s: %d lines before, %d now" % (key_prefix, len(old_lines), len(new_lines)))
        return False
    header = None
    for a, b in zip(old_lines, new_lines):
        # Catalog hashes (64 hex digits) change with any byte of a catalog: not a number here.
        a_sub, b_sub = SHA.sub(b"H", a), SHA.sub(b"H", b)
        if NUMBER.sub(b"#", a_sub) != NUMBER.sub(b"#", b_sub):
            print("  %s: text differs:\n    %r\n    %r" % (key_prefix, a[:200], b[:200]))
            return False
        if header is None and not a.startswith(b"#") and re.search(rb"[A-Za-z]", a):
            header = re.split(rb"[,\t]", a)
        cells_a, cells_b = re.split(rb"[,\t]", a_sub), re.split(rb"[,\t]", b_sub)
        delimited = columns and len(cells_a) > 1 and len(cells_a) == len(cells_b)
        for index, (ca, cb) in enumerate(zip(cells_a, cells_b) if delimited else [(a_sub, b_sub)]):
            name = key_prefix
            if delimited:
                column = header[index].decode(errors="replace") if header and index < len(header) else str(index)
                name = "%s [%s]" % (key_prefix, column)
            for ta, tb in zip(NUMBER.findall(ca), NUMBER.findall(cb)):
                stats.add(name, ta, tb)
    return True


def compare_binary(key, old, new, stats):
    if SHA.sub(b"H" * 64, old) == SHA.sub(b"H" * 64, new):  # equal up to catalog hashes
        stats.add(key, b"0", b"0")
        return True
    if len(old) != len(new) or len(old) % 8:
        print("  %s: binary files of different length" % key)
        return False
    # Compare as float64 where the bytes differ (TDMS raw data); anything else must be equal.
    for offset in range(0, len(old), 8):
        a, b = old[offset:offset + 8], new[offset:offset + 8]
        if a != b:
            x, y = struct.unpack("<d", a)[0], struct.unpack("<d", b)[0]
            stats.add(key, repr(x).encode(), repr(y).encode())
    return True


def tables(options):
    stats = Stats()
    ok = True
    for root, _, files in os.walk(options.old):
        for name in sorted(files):
            path = os.path.join(root, name)
            rel = os.path.relpath(path, options.old)
            other = os.path.join(options.new, rel)
            if not os.path.exists(other):
                print("  missing: " + rel)
                ok = False
                continue
            a, b = open(path, "rb").read(), open(other, "rb").read()
            if name.endswith(".tdms"):
                ok = compare_binary(rel, a, b, stats) and ok
            else:
                ok = compare_text(rel, a, b, stats, columns=not name.endswith(".svg")) and ok
    print("tables: %s against %s" % (options.new, options.old))
    return stats.report(options.tolerance) and ok


def filter_rows(options):
    rng = random.Random(options.seed)
    lines = ["wheel_load_N,n,k_c,k_phi,cohesion_Pa,friction_angle_deg"]
    for _ in range(options.rows):
        lines.append("%.3f,%.5f,%.4f,%.1f,%.2f,%.4f" % (
            rng.uniform(1000, 20000), rng.uniform(0.1, 1.3), 60 * rng.uniform(0.5, 1.5),
            5880000 * rng.uniform(0.5, 1.5), 3100 * rng.uniform(0.5, 1.5), 29.8 * rng.uniform(0.8, 1.2)))
    rows = "\n".join(lines) + "\n"
    args = ["--soil", "fertile-loam", "--tractor", options.tractor, "--model", options.model, "--from", "-"]
    if options.model == "extended":
        args[-2:-2] = ["--wheel", options.wheel]
    env = dict(os.environ, LC_ALL="C")
    outputs = []
    for binary in (options.old, options.new):
        outputs.append(subprocess.run([os.path.join(binary, "soil-sinkage")] + args, input=rows.encode(),
                                      capture_output=True, check=True, env=env).stdout)
    print("filter mode: %d rows, %s preset%s, tractor %s" % (
        options.rows, options.model, "/" + options.wheel if options.model == "extended" else "", options.tractor))
    stats = Stats()
    ok = compare_text("soil-sinkage --from", outputs[0], outputs[1], stats)
    ok = stats.report(options.tolerance) and ok
    explain_flips(options, lines, outputs, args, env)
    return ok


def explain_flips(options, lines, outputs, args, env):
    """Each row whose printed numbers differ, run again through both builds as a single case
    (a soil catalog with the row's parameters, JSON output at full double precision): the
    relative difference of the unrounded values behind a last-digit flip, and which one."""
    old_rows, new_rows = outputs[0].decode().splitlines(), outputs[1].decode().splitlines()
    header = lines[0].split(",")
    catalog = json.load(open(os.path.join(os.environ.get("DUTYCYCLE_DATA_DIR", "."), "soils", "fertile-loam.json")))
    with tempfile.TemporaryDirectory() as tmp:
        for index, (a, b) in enumerate(zip(old_rows[1:], new_rows[1:])):
            if a == b:
                continue
            values = dict(zip(header, map(float, lines[index + 1].split(","))))
            soil = dict(catalog, id="row-%d" % (index + 1))
            for key in ("n", "k_c", "k_phi", "cohesion_Pa", "friction_angle_deg"):
                soil[key] = values[key]
            path = os.path.join(tmp, "soil.json")
            json.dump(soil, open(path, "w"))
            single = ["--soil", path] + args[2:-2] + ["--wheel-load", repr(values["wheel_load_N"])]
            docs = [json.loads(subprocess.run([os.path.join(binary, "soil-sinkage")] + single, capture_output=True,
                                              check=True, env=env).stdout) for binary in (options.old, options.new)]
            worst, where = max((abs(x - y) / max(abs(x), abs(y), 1e-300), key)
                               for key, x, y in numbers(docs[0], docs[1]))
            print("  row %d: printed %s -> %s; unrounded values differ by at most %.1e (%s)" % (
                index + 1, [c for c, d in zip(a.split(","), b.split(",")) if c != d],
                [d for c, d in zip(a.split(","), b.split(",")) if c != d], worst, where))


TRANSIENT_RUNS = [("pivot", []), ("pivot-locked", ["--wheel", "locked"]),
                  ("headland-2m_s", ["--maneuver", "headland", "--speed-m-per-s", "2"])]


def transient(options):
    # Both builds read the same catalogs (the provenance names their paths): this checkout's by default.
    source = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = dict(os.environ, LC_ALL="C", DUTYCYCLE_DATA_DIR=os.environ.get("DUTYCYCLE_DATA_DIR", source))
    soils = sorted(name[:-5] for name in os.listdir(os.path.join(env.get("DUTYCYCLE_DATA_DIR", "."), "soils"))
                   if name.endswith(".json"))
    stats = Stats()
    ok = True
    for soil in soils:
        for conventions in ("paper", "scm"):
            for label, extra in TRANSIENT_RUNS:
                if conventions == "scm" and "--wheel" in extra:
                    continue  # the scm conventions' comparison runs are of a free wheel
                args = ["--model", "transient", "--soil", soil, "--tractor", options.tractor,
                        "--conventions", conventions] + extra
                outputs = [subprocess.run([os.path.join(binary, "dutycycle-gen")] + args, capture_output=True,
                                          check=True, env=env).stdout for binary in (options.old, options.new)]
                run = "%s/%s/%s" % (soil, conventions, label)
                print("  %-44s %s" % (run, "identical" if outputs[0] == outputs[1] else "differs"))
                # per column over all runs (the provenance's numbers under "#")
                ok = compare_text("all runs", outputs[0], outputs[1], stats) and ok
    print("transient: %s against %s" % (options.new, options.old))
    return stats.report(options.tolerance) and ok


def numbers(a, b, path=""):
    """(path, x, y) for the numbers at the same place of two JSON documents, provenance left out."""
    if isinstance(a, dict):
        for key in a:
            if key != "provenance":
                yield from numbers(a[key], b[key], path + "/" + key)
    elif isinstance(a, list):
        for x, y in zip(a, b):
            yield from numbers(x, y, path + "[]")
    elif isinstance(a, (int, float)) and not isinstance(a, bool):
        yield path, float(a), float(b)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="mode", required=True)
    t = sub.add_parser("tables")
    t.add_argument("old")
    t.add_argument("new")
    f = sub.add_parser("filter")
    f.add_argument("old", help="directory holding the old soil-sinkage")
    f.add_argument("new", help="directory holding the new soil-sinkage")
    f.add_argument("--rows", type=int, default=100000)
    f.add_argument("--model", default="paper", choices=["paper", "extended"])
    f.add_argument("--wheel", default="rolling", choices=["rolling", "locked"])
    f.add_argument("--tractor", default="t4-75-4rm")
    f.add_argument("--seed", type=int, default=12)
    r = sub.add_parser("transient")
    r.add_argument("old", help="directory holding the old dutycycle-gen")
    r.add_argument("new", help="directory holding the new dutycycle-gen")
    r.add_argument("--tractor", default="t4-75-4rm")
    for p in (t, f, r):
        p.add_argument("--tolerance", type=float, default=1e-12)
    options = parser.parse_args()
    mode = {"tables": tables, "filter": filter_rows, "transient": transient}[options.mode]
    return 0 if mode(options) else 1


if __name__ == "__main__":
    sys.exit(main())
