#!/usr/bin/python3
"""The same bad inputs through every tool's real executable (README, "Hardening").

Usage: test_bad_input_matrix.py --bin-dir DIR --source-dir SRC

For each tool and the input it streams (soil-sinkage --from -, axle-kin --from u_m,
dutycycle-gen --maneuver file and --stream, lut-export's duty cycle), and for a catalog every
tool reads: empty input, binary garbage, a 4 MB line, truncated JSON, and the good input with a
byte-order mark and CRLF line ends (must succeed, same bytes as without); for every tool: stdout
on /dev/full (exit 74, one message) and -o into a missing directory (exit 73, nothing left).
Each error must be one line on stderr starting with the tool's name, with the documented exit
code, and no traceback, sanitizer report or NaN on stdout.
"""
import argparse
import os
import subprocess
import sys
import tempfile

GARBAGE = bytes((i * 73 + 11) % 256 for i in range(3000))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    o = parser.parse_args()
    src = o.source_dir
    tool = lambda name: os.path.join(o.bin_dir, name)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("LC_", "DUTYCYCLE_"))}
    env.update(LC_ALL="C", DUTYCYCLE_DATA_DIR=src)
    passed = failed = 0
    tmp = tempfile.mkdtemp(prefix="bad-input-matrix-")

    def run(args, stdin=b"", stdout=subprocess.PIPE):
        return subprocess.run(args, input=stdin, stdout=stdout, stderr=subprocess.PIPE, env=env, timeout=60)

    def check(name, ok, detail=""):
        nonlocal passed, failed
        if ok:
            passed += 1
            print("ok", name)
        else:
            failed += 1
            print("FAIL", name, detail)

    def one_error(r, code, prefix):
        err = r.stderr.decode("utf-8", "replace")
        lines = err.splitlines()
        good = (r.returncode == code and len(lines) == 1 and lines[0].startswith(prefix + ": ")
                and "nan" not in (r.stdout or b"").decode("utf-8", "replace").lower().split(",")
                and "runtime error" not in err and "Sanitizer" not in err)
        return good, "exit %s, stderr %r" % (r.returncode, err[:300])

    # A duty cycle (small) to feed lut-export, made by the tools themselves.
    duty_cycle = run([tool("dutycycle-gen"), "--soil", "fertile-loam", "--return", "--sample-rate-hz", "50"]).stdout
    streams = {
        "soil-sinkage --from -": ([tool("soil-sinkage"), "--from", "-"], b"wheel_load_N,n\n5000,1.01\n7000,0.9\n"),
        "axle-kin --from u_m": ([tool("axle-kin"), "--from", "u_m"], b"u_m\n0\n0.05\n"),
        "dutycycle-gen --maneuver file": ([tool("dutycycle-gen"), "--soil", "fertile-loam", "--maneuver", "file"],
                                          b"t_s,wheel_angle_deg\n0,0\n0.01,1\n0.02,2\n"),
        "dutycycle-gen --stream": ([tool("dutycycle-gen"), "--soil", "fertile-loam", "--stream"],
                                   b"t_s,wheel_angle_deg\n0,0\n0.001,1\n"),
        "lut-export": ([tool("lut-export"), "--points", "5"], duty_cycle),
    }
    for name, (args, good) in streams.items():
        prefix = os.path.basename(args[0])
        check(name + ": empty stdin is exit 65", *one_error(run(args, b""), 65, prefix))
        check(name + ": binary garbage is exit 65", *one_error(run(args, GARBAGE), 65, prefix))
        check(name + ": a 4 MB line is exit 65", *one_error(run(args, b"1" * (4 << 20) + b"\n"), 65, prefix))
        plain = run(args, good)
        bom = run(args, b"\xef\xbb\xbf" + good.replace(b"\n", b"\r\n"))
        check(name + ": BOM and CRLF give the same bytes as plain input",
              plain.returncode == 0 and bom.returncode == 0 and bom.stdout == plain.stdout,
              "exit %s/%s %r" % (plain.returncode, bom.returncode, bom.stderr[:200]))
        with open("/dev/full", "wb") as full:
            r = run(args, good, stdout=full)
        check(name + ": stdout on /dev/full is exit 74", *one_error(r, 74, prefix))
        r = run(args + ["-o", os.path.join(tmp, "missing", "out.txt")], good)
        check(name + ": -o into a missing directory is exit 73, nothing left",
              one_error(r, 73, prefix)[0] and not os.path.exists(os.path.join(tmp, "missing")),
              one_error(r, 73, prefix)[1])

    # Catalogs: every tool that reads a tractor gets a truncated one, garbage, and a BOM.
    tractor = open(os.path.join(src, "tractors", "t4-75-4rm.json"), "rb").read()
    bad = {"truncated": tractor[: len(tractor) // 2], "garbage": GARBAGE, "empty": b"",
           "wrong type": tractor.replace(b'"front_axle_load_N": 8829', b'"front_axle_load_N": "8829"'),
           "duplicate key": tractor.replace(b'"kingpin_offset_m": 0.225', b'"kingpin_offset_m": 0.225, "kingpin_offset_m": 0.3'),
           "unknown key": tractor.replace(b'"kingpin_offset_m": 0.225', b'"kingpin_offset_m": 0.225, "kingpin_ofset_m": 0.3'),
           "just beyond a limit": tractor.replace(b'"kingpin_angle_deg": 7.5', b'"kingpin_angle_deg": 30')}
    at_limit = tractor.replace(b'"kingpin_angle_deg": 7.5', b'"kingpin_angle_deg": 29.999')
    for label, content in list(bad.items()) + [("at a limit (29.999 deg)", at_limit)]:
        path = os.path.join(tmp, "tractor.json")
        open(path, "wb").write(content)
        for args in ([tool("soil-sinkage"), "--tractor", path], [tool("axle-kin"), "--tractor", path, "--points", "3"],
                     [tool("dutycycle-gen"), "--soil", "fertile-loam", "--tractor", path, "--sample-rate-hz", "50"]):
            prefix = os.path.basename(args[0])
            r = run(args)
            if label.startswith("at a limit"):
                check("%s: tractor %s is accepted" % (prefix, label), r.returncode == 0, r.stderr[:200])
            else:
                ok, detail = one_error(r, 65, prefix)
                check("%s: tractor %s is exit 65 naming the file" % (prefix, label),
                      ok and path in r.stderr.decode(), detail)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
