#!/usr/bin/python3
"""dutycycle-gen --stream answers each input line before the next one is written.

Usage: test_dutycycle_stream.py --bin-dir DIR --source-dir SRC

Writes one t_s,wheel_angle_deg line at a time into the real executable's stdin pipe and
waits (select, 5 s at most) for its output row before writing the next: a tool that buffered
its output, or waited for more input, would time out here. Then checks the rows against the
same samples sent in one piece, and that a bad line ends the stream with exit 65.
"""
import argparse
import os
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from line_reader import read_line  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    options = parser.parse_args()
    tool = os.path.join(options.bin_dir, "dutycycle-gen")
    args = [tool, "--soil", os.path.join(options.source_dir, "soils/fertile-loam.json"),
            "--tractor", os.path.join(options.source_dir, "tractors/t4-75-4rm.json"),
            "--bench", os.path.join(options.source_dir, "share/bench/paper-platform.json"), "--stream"]
    env = dict(os.environ, LC_ALL="C")
    samples = ["0.000,0.0", "0.001,0.5", "0.002,1.5", "0.003,2.0", "0.004,1.0", "0.005,0.0"]
    passed = failed = 0

    def check(name, ok, detail=""):
        nonlocal passed, failed
        if ok:
            passed += 1
            print("ok", name)
        else:
            failed += 1
            print("FAIL", name, detail)

    process = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, env=env, bufsize=0)
    process.stdin.write(b"t_s,wheel_angle_deg\n")
    rows = []
    for index, sample in enumerate(samples):
        process.stdin.write((sample + "\n").encode())
        if index == 0:  # the provenance and the header come with the first valid row, not before
            header = None
            for _ in range(3):  # two '#' provenance lines, then the CSV header
                header = read_line(process.stdout)
                if header is None or not header.startswith("#"):
                    break
            check("header arrives with the first sample's row", header is not None and header.startswith("t_s,"),
                  repr(header))
        row = read_line(process.stdout)
        check("row for %s arrives before the next line is written" % sample, row is not None)
        if row is None:
            break
        rows.append(row)
        check("row for %s is for that sample" % sample, row.split(",")[0] == "%.6f" % float(sample.split(",")[0]),
              row)
    process.stdin.close()
    rest = process.stdout.read().decode()
    code = process.wait(timeout=10)
    check("stream ends cleanly at end of input", code == 0 and rest == "", "exit %s, rest %r" % (code, rest))

    whole = subprocess.run(args, input=("t_s,wheel_angle_deg\n" + "\n".join(samples) + "\n").encode(),
                           capture_output=True, env=env, timeout=10)
    whole_rows = [l + "\n" for l in whole.stdout.decode().splitlines() if not l.startswith(("#", "t_s"))]
    check("the same rows as the samples sent in one piece", whole_rows == rows)
    # The rod moves +u, then −u: valve A, then B; at rest (first sample) none.
    valves = [r.split(",")[12] for r in rows]
    check("valves follow the direction of motion", valves == ["-", "A", "A", "A", "B", "B"], valves)

    bad = subprocess.run(args, input=b"t_s,wheel_angle_deg\n0,0\n0.001,1\n0.001,2\n", capture_output=True,
                         env=env, timeout=10)
    err = bad.stderr.decode()
    check("a repeated time ends the stream with exit 65 naming the line",
          bad.returncode == 65 and "<stdin>:4:" in err and err.count("\n") == 1, "%d %r" % (bad.returncode, err))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
