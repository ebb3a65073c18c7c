#!/usr/bin/python3
"""Compares the replies of two builds' dutycycle-rt to one well-behaved client, field by field:
a change to the server must leave them bit for bit the same (everything but compute_us, the
step's own time).

  compare_cosim_replies.py OLD_BIN NEW_BIN [--requests 6000]

Each preset (paper, extended, transient) gets the same requests through both: a sweep beyond
both locks, a duplicate sequence every 101st, a time that does not increase every 103rd, a rod
position every 211th. Prints the count of equal replies per preset; exit 1 if any differs.
(Loopback only; each server on a free port.)
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "rt"))
import cosim_support as cs  # noqa: E402

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def replies(bin_dir, extra, n):
    catalogs = ["--soil", os.path.join(SOURCE, "soils/fertile-loam.json"), "--tractor",
                os.path.join(SOURCE, "tractors/t4-75-4rm.json"), "--bench",
                os.path.join(SOURCE, "share/bench/paper-platform.json")]
    server = cs.Server(bin_dir, catalogs + ["--watchdog-ms", "10000"] + extra)
    out = []
    for i in range(n):
        sequence, t = i + 1, i * 1e-3
        angle = 800.0 * math.sin(2 * math.pi * i / 3000.0) + (50.0 if i % 7 == 0 else 0.0)
        if i % 101 == 0:
            data = cs.request(sequence - 1, t, angle)
        elif i % 103 == 0:
            data = cs.request(sequence, t - 0.5, angle)
        elif i % 211 == 0:
            data = cs.request(sequence, t, 0.02 * math.sin(i), rod=True)
        else:
            data = cs.request(sequence, t, angle)
        r = server.ask(data)
        out.append(None if r is None else (r["status"], r["sequence"], r["force"], r["p_A"], r["p_B"], r["u"]))
    server.stop()
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("old_bin")
    parser.add_argument("new_bin")
    parser.add_argument("--requests", type=int, default=6000)
    o = parser.parse_args()
    differ = 0
    for extra in ([], ["--model", "extended"], ["--model", "transient"]):
        a, b = replies(o.old_bin, extra, o.requests), replies(o.new_bin, extra, o.requests)
        same = sum(x == y and x is not None for x, y in zip(a, b))
        first = next(((i, x, y) for i, (x, y) in enumerate(zip(a, b)) if x != y), None)
        print("%-10s %d of %d replies bit for bit the same%s" % (extra[1] if extra else "paper", same, o.requests,
                                                              "" if first is None else "; first difference %r" % (first,)))
        differ += o.requests - same
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
