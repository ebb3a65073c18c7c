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

Then the ways a bench engineer scripting the tools could misuse them (bench_misuse): logs in
milliseconds or too long for the sample limit (refused before a byte is written), tab- and
semicolon-separated logs (the comma log's rows), options a mode does not use, an empty stream,
numbers outside the one grammar, devices and oversized files as catalogs, a catalog on the stdin
a log is read from, non-regular outputs and their sidecars, interrupted writes (signals, a
killed table/sidecar replacement), --strict on a table with limited points, the /dev/full
message, typed --help, the default catalogs and replay.py's exit codes.
"""
import argparse
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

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
    bench_misuse(run, check, one_error, tool, tmp, src)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


def rows_of(stdout):
    """The CSV rows of a tool's output, without the '#' provenance lines."""
    return [line for line in stdout.decode().splitlines() if not line.startswith("#")]


def provenance_of(stdout):
    for line in stdout.decode().splitlines():
        if line.startswith("# provenance: "):
            return json.loads(line[len("# provenance: "):])
    return None


def bench_misuse(run, check, one_error, tool, tmp, src):
    gen, lut = tool("dutycycle-gen"), tool("lut-export")
    empty_out = lambda r, code, prefix: (one_error(r, code, prefix)[0] and r.stdout == b"",
                                         one_error(r, code, prefix)[1] + " stdout %r" % r.stdout[:100])

    # Logs as they come. A log in milliseconds (the 11 rows over "1000 s") is refused,
    # naming --time-unit; --time-unit ms converts it (1 s at 1 kHz: 1001 rows and the header),
    # --time-unit s confirms it (at 1 Hz: 1001 rows).
    ms_log = b"t_s,wheel_angle_deg\n" + b"".join(b"%d,%d\n" % (100 * k, -600 + 120 * k) for k in range(11))
    r = run([gen, "--maneuver", "file"], ms_log)
    check("a log in milliseconds is refused (65), naming --time-unit ms, nothing written",
          *empty_out(r, 65, "dutycycle-gen") if b"--time-unit ms" in r.stderr else (False, r.stderr[:300]))
    r = run([gen, "--maneuver", "file", "--time-unit", "ms"], ms_log)
    check("--time-unit ms converts: 1001 rows over 1 s at 1 kHz",
          r.returncode == 0 and len(rows_of(r.stdout)) == 1002 and rows_of(r.stdout)[-1].startswith("1.000000,600."),
          "exit %d rows %d %r" % (r.returncode, len(rows_of(r.stdout)), r.stderr[:200]))
    r = run([gen, "--maneuver", "file", "--time-unit", "s", "--sample-rate-hz", "1"], ms_log)
    check("--time-unit s confirms seconds: 1001 rows at 1 Hz",
          r.returncode == 0 and len(rows_of(r.stdout)) == 1002, "exit %d %r" % (r.returncode, r.stderr[:200]))
    # The 12.6 GB log: refused before a byte is written, naming the samples it would make.
    for label, log, extra in (("0,0 / 100000.5,1", b"t_s,wheel_angle_deg\n0,0\n100000.5,1\n", []),
                              ("0,0 / 100000,1 in seconds", b"t_s,wheel_angle_deg\n0,0\n100000,1\n",
                               ["--time-unit", "s"])):
        r = run([gen, "--maneuver", "file"] + extra, log)
        ok, detail = empty_out(r, 65, "dutycycle-gen")
        check("a log beyond 1e8 samples (%s) is refused before a byte is written" % label,
              ok and b"samples" in r.stderr and (b"100000501" in r.stderr or b"100000001" in r.stderr), detail)
    # Tab (LabVIEW's default) and semicolon with decimal commas: the comma log's rows.
    comma = b"t_s,wheel_angle_deg\n0,-600\n0.25,-450.5\n0.5,-300\n1,120.25\n"
    tab = comma.replace(b",", b"\t")
    semicolon = comma.replace(b",", b";").replace(b".", b",").replace(b"\n", b"\r\n")
    reference = run([gen, "--maneuver", "file"], comma)
    for label, log, name in (("tab", tab, "tab"), ("semicolon with decimal commas", semicolon,
                                                    "semicolon-decimal-comma")):
        r = run([gen, "--maneuver", "file"], log)
        p = provenance_of(r.stdout) or {}
        check("a %s log gives the comma log's rows, its format in the provenance" % label,
              r.returncode == 0 and rows_of(r.stdout) == rows_of(reference.stdout) and len(rows_of(r.stdout)) > 900
              and p.get("parameters", {}).get("maneuver", {}).get("log_format") == name,
              "exit %d %r" % (r.returncode, r.stderr[:200]))
        stream_log = (tab if label == "tab" else semicolon)
        r = run([gen, "--stream"], stream_log)
        ref = run([gen, "--stream"], comma)
        check("a %s stream gives the comma stream's rows" % label,
              r.returncode == 0 and rows_of(r.stdout) == rows_of(ref.stdout), r.stderr[:200])
    check("the comma log's provenance has no log_format (its bytes as before)",
          "log_format" not in (provenance_of(reference.stdout) or {}).get("parameters", {}).get("maneuver", {"x": 1}),
          "")
    for label, log in (("'|'", b"t_s|wheel_angle_deg\n0|1\n1|2\n"), ("spaces", b"t_s wheel_angle_deg\n0 1\n1 2\n"),
                       ("tabs and semicolons", b"t_s\twheel_angle_deg;v\n0\t1;0\n")):
        r = run([gen, "--maneuver", "file"], log)
        ok, detail = empty_out(r, 65, "dutycycle-gen")
        check("a header separated by %s is refused naming what it found" % label,
              ok and b"expected columns separated by commas, by tabs, or by semicolons" in r.stderr, detail)
    fifo = os.path.join(tmp, "log.fifo")
    os.mkfifo(fifo)
    writer = threading.Thread(target=lambda: open(fifo, "wb").write(tab))
    writer.start()
    r = run([gen, "--maneuver", "file", "--input", fifo])
    writer.join(timeout=30)
    check("a log from a FIFO (read once, held for both passes) gives the file's rows",
          r.returncode == 0 and rows_of(r.stdout) == rows_of(reference.stdout), r.stderr[:200])
    os.remove(fifo)
    r = run([gen, "--maneuver", "file"], b"t_s;wheel_angle_deg\n0;1.5\n1;2\n")
    check("a point in a decimal-comma log is refused (65)", *empty_out(r, 65, "dutycycle-gen"))

    # Nothing written before the input is known good.
    for label, args, stdin, code in (
            ("--stream with an empty stdin", [gen, "--stream"], b"", 65),
            ("--stream with a bad first row", [gen, "--stream"], b"t_s,wheel_angle_deg\n0,x\n", 65),
            ("a file log with v_m_per_s under the paper preset",
             [gen, "--maneuver", "file"], b"t_s,wheel_angle_deg,v_m_per_s\n0,0,0\n0.5,1,0\n1,2,1\n", 64),
            ("a file log whose last row is bad", [gen, "--maneuver", "file"],
             b"t_s,wheel_angle_deg\n0,0\n0.5,1\n1,x\n", 65),
            ("soil-sinkage --from with a bad first row", [tool("soil-sinkage"), "--from", "-"],
             b"wheel_load_N,n\n8000,nan\n", 65),
            ("axle-kin --from with a bad first row", [tool("axle-kin"), "--from", "u_m"], b"u_m\n1\n", 65)):
        check(label + ": the error and an empty stdout", *empty_out(run(args, stdin), code, os.path.basename(args[0])))

    # One rule for options: what the mode does not use is refused (64), listing what it takes.
    log_file = os.path.join(tmp, "log.csv")
    open(log_file, "wb").write(comma)
    for args, mode in ((["--maneuver", "headland", "--return"], "--maneuver headland"),
                       (["--maneuver", "lock-to-lock", "--hold-s", "5"], "--maneuver lock-to-lock"),
                       (["--maneuver", "sine", "--from-lock", "right"], "--maneuver sine"),
                       (["--stream", "--input", log_file], "--stream"),
                       (["--maneuver", "ramp-hold", "--input", log_file], "--maneuver ramp-hold"),
                       (["--input", log_file], "--maneuver lock-to-lock"),
                       (["--stream", "--sample-rate-hz", "100"], "--stream"),
                       (["--maneuver", "sine", "--time-unit", "ms"], "--maneuver sine")):
        r = run([gen] + args)
        ok, detail = one_error(r, 64, "dutycycle-gen")
        check("dutycycle-gen %s is refused (64), naming what %s takes" % (" ".join(args), mode),
              ok and ("does not apply to %s, which takes" % mode).encode() in r.stderr and r.stdout == b"", detail)
    # The same rule for the options only a preset takes: --conventions is the transient preset's.
    for args, mode in ((["--conventions", "scm"], "--model paper"),
                       (["--model", "extended", "--conventions", "paper"], "--model extended")):
        r = run([gen] + args)
        ok, detail = one_error(r, 64, "dutycycle-gen")
        check("dutycycle-gen %s is refused (64), naming %s" % (" ".join(args), mode),
              ok and ("--conventions does not apply to %s, which takes" % mode).encode() in r.stderr
              and r.stdout == b"", detail)
    r = run([gen, "--soil", "fertile-loam", "--model", "transient", "--conventions", "chrono"])
    ok, detail = one_error(r, 64, "dutycycle-gen")
    check("dutycycle-gen --conventions chrono is refused (64), naming the values (the options table's message)",
          ok and b'--conventions chrono: expected "paper" or "scm"' in r.stderr and r.stdout == b"", detail)
    r = run([tool("dutycycle-rt"), "--model", "transient", "--conventions", "chrono", "--duration-s", "0.01"])
    ok, detail = one_error(r, 64, "dutycycle-rt")
    check("dutycycle-rt --conventions chrono is refused (64), naming the values",
          ok and b'--conventions chrono: expected "paper" or "scm"' in r.stderr, detail)
    r = run([tool("dutycycle-rt"), "--model", "extended", "--conventions", "scm", "--duration-s", "0.01"])
    ok, detail = one_error(r, 64, "dutycycle-rt")
    check("dutycycle-rt --conventions with --model extended is refused (64)",
          ok and b"--conventions applies to --model transient only" in r.stderr, detail)

    # The soil's K_e (model.md section 14): missing on a deformable soil (the transient preset
    # needs it, the static presets do not), out of range, or on a rigid surface.
    loam = json.load(open(os.path.join(src, "soils", "fertile-loam.json")))
    asphalt = json.load(open(os.path.join(src, "soils", "asphalt.json")))
    no_ke = {k: v for k, v in loam.items() if not k.startswith("elastic_unloading")}
    variants = {"no-ke": no_ke, "negative-ke": dict(loam, elastic_unloading_modulus_Pa_per_m=-2e8),
                "rigid-ke": dict(asphalt, elastic_unloading_modulus_Pa_per_m=2e8,
                                 elastic_unloading_representative=True, elastic_unloading_source="x")}
    paths = {}
    for name, value in variants.items():
        paths[name] = os.path.join(tmp, name + ".json")
        json.dump(value, open(paths[name], "w"), indent=2)
    for label, args, code, message in (
            ("a deformable soil without K_e under --model transient", [gen, "--soil", paths["no-ke"], "--model",
                                                                       "transient"], 65,
             paths["no-ke"] + ": /elastic_unloading_modulus_Pa_per_m: missing; the transient preset needs a "
             "deformable soil's elastic unloading modulus K_e"),
            ("the same soil in the co-simulation server", [tool("dutycycle-rt"), "--soil", paths["no-ke"], "--model",
                                                           "transient", "--duration-s", "0.01"], 65,
             paths["no-ke"] + ": /elastic_unloading_modulus_Pa_per_m: missing"),
            ("a negative K_e", [gen, "--soil", paths["negative-ke"], "--model", "transient"], 65,
             paths["negative-ke"] + ": /elastic_unloading_modulus_Pa_per_m: value -200000000"),
            ("a negative K_e, static preset too", [gen, "--soil", paths["negative-ke"]], 65,
             "/elastic_unloading_modulus_Pa_per_m: value -200000000"),
            ("a rigid surface with K_e", [gen, "--soil", paths["rigid-ke"], "--model", "transient"], 65,
             paths["rigid-ke"] + ": /elastic_unloading_modulus_Pa_per_m: a rigid surface does not sink")):
        r = run(args)
        ok, detail = empty_out(r, code, os.path.basename(args[0]))
        check("%s is refused (%d), the file and the key named" % (label, code), ok and message.encode() in r.stderr,
              detail)
    r = run([gen, "--soil", paths["no-ke"], "--model", "extended", "--sample-rate-hz", "50"])
    check("a deformable soil without K_e still serves the static presets", r.returncode == 0, r.stderr[:200])

    for args, mode in ((["--from", "u_m", "--points", "5"], "--from"), (["--plan-view", "--solver", "multibody"],
                                                                         "--plan-view"),
                       (["--compare", "--solver", "multibody"], "--compare")):
        r = run([tool("axle-kin")] + args, b"u_m\n0\n")
        check("axle-kin %s is refused (64), naming what %s takes" % (" ".join(args), mode),
              one_error(r, 64, "axle-kin")[0] and b"does not apply to " + mode.encode() in r.stderr, r.stderr[:200])

    # One number grammar, options and CSV fields alike.
    for text in ("+-10", "--10", "0x10", "inf", "nan", "1e", "."):
        r = run([gen, "--maneuver", "ramp-hold", "--target-deg", text])
        check("--target-deg %s is refused (64)" % text,
              one_error(r, 64, "dutycycle-gen")[0] and b"not a finite decimal number" in r.stderr, r.stderr[:200])
        r = run([gen, "--maneuver", "file"], b"t_s,wheel_angle_deg\n0,0\n1,%s\n" % text.encode())
        check("a CSV field %s is refused (65), nothing written" % text, *empty_out(r, 65, "dutycycle-gen"))
    r = run([gen, "--maneuver", "file"], b"t_s,wheel_angle_deg\n0,+10\n1,-1e1\n2,.5\n3,5.\n")
    check("a single sign, a point and an exponent are numbers", r.returncode == 0, r.stderr[:200])

    # Catalogs and option files: a device at once, 16 MiB at most, not the stdin a log comes on.
    r = run([gen, "--soil", "/dev/zero"])
    check("--soil /dev/zero is refused (66) at once", *empty_out(r, 66, "dutycycle-gen"))
    big = os.path.join(tmp, "big-soil.json")
    with open(big, "wb") as f:
        f.write(b" " * (17 << 20))
    for args in ([gen, "--soil", big], [tool("soil-sinkage"), "--soil", big], [lut, "--bench", big, "--points", "3"]):
        r = run(args, b"")
        ok, detail = one_error(r, 66, os.path.basename(args[0]))
        check("%s: a 17 MiB catalog is refused (66), the limit stated" % os.path.basename(args[0]),
              ok and b"16 MiB" in r.stderr and r.stdout == b"", detail)
    os.remove(big)
    r = run([gen, "--maneuver", "file", "--soil", "/dev/stdin"], comma)
    check("--soil /dev/stdin with the log on stdin is refused (64)", *empty_out(r, 64, "dutycycle-gen"))
    r = run([gen, "--stream", "--tractor", "/dev/stdin"], comma)
    check("--tractor /dev/stdin with the stream on stdin is refused (64)", *empty_out(r, 64, "dutycycle-gen"))
    for args, stdin in (([tool("soil-sinkage"), "--from", "-", "--soil", "/dev/stdin"], b"wheel_load_N\n8000\n"),
                        ([tool("axle-kin"), "--from", "u_m", "--tractor", "/dev/stdin"], b"u_m\n0\n"),
                        ([lut, "--bench", "/dev/stdin"], b"t_s,u_m\n")):
        r = run(args, stdin)
        check("%s with a catalog on the stdin its input comes on is refused (64)" % " ".join(args[1:]),
              *empty_out(r, 64, os.path.basename(args[0])))
    # The provenance names each catalog's file.
    soil_copy = os.path.join(tmp, "my-soil.json")
    shutil.copy(os.path.join(src, "soils", "fertile-loam.json"), soil_copy)
    r = run([gen, "--soil", soil_copy, "--sample-rate-hz", "50"])
    inputs = {i["role"]: i for i in (provenance_of(r.stdout) or {"inputs": []})["inputs"]}
    check("the provenance records each catalog's resolved path",
          r.returncode == 0 and inputs.get("soil", {}).get("path") == soil_copy
          and inputs.get("tractor", {}).get("path") == os.path.join(src, "tractors", "t4-75-4rm.json")
          and inputs.get("bench", {}).get("path") == os.path.join(src, "share", "bench", "paper-platform.json"),
          repr(inputs)[:400])
    # The same default catalogs as soil-sinkage and dutycycle-rt.
    default = run([gen, "--sample-rate-hz", "50"])
    explicit = run([gen, "--soil", "fertile-loam", "--tractor", "t4-75-4rm", "--sample-rate-hz", "50"])
    check("dutycycle-gen's default soil is fertile loam, as soil-sinkage's",
          default.returncode == 0 and default.stdout == explicit.stdout, default.stderr[:200])

    # Outputs that are not regular files get no sidecar beside them.
    duty = run([gen, "--return", "--sample-rate-hz", "50"]).stdout
    r = run([lut, "-o", "/dev/null"], duty)
    check("lut-export -o /dev/null: exit 0, no /dev/null.json", r.returncode == 0 and not os.path.exists("/dev/null.json"),
          r.stderr[:200])
    fifo = os.path.join(tmp, "table.fifo")
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(open(fifo, "rb").read()))
    reader.start()
    sidecar = os.path.join(tmp, "elsewhere.json")
    r = run([lut, "-o", fifo, "--sidecar", sidecar], duty)
    reader.join(timeout=30)
    table = run([lut], duty).stdout
    check("a FIFO as -o gets the table, no sidecar beside it, --sidecar PATH writes it elsewhere",
          r.returncode == 0 and received == [table] and not os.path.exists(fifo + ".json")
          and json.load(open(sidecar))["table"]["sha256"] == hashlib.sha256(table).hexdigest(), r.stderr[:200])
    os.remove(fifo)
    r = run([lut, "-o", os.path.join(tmp, "t-none.tsv"), "--sidecar", "none"], duty)
    check("--sidecar none leaves it out", r.returncode == 0 and os.path.exists(os.path.join(tmp, "t-none.tsv"))
          and not os.path.exists(os.path.join(tmp, "t-none.tsv.json")), r.stderr[:200])
    r = run([lut, "--format", "json", "--sidecar", sidecar], duty)
    check("--sidecar with a json table is refused (64)", one_error(r, 64, "lut-export")[0], r.stderr[:200])

    # A check that gates: the trapezoid on the paper bench has pressure-limited points.
    trapezoid = run([gen, "--tractor", "t6-180-trapezoid", "--return", "--wheel-rate-deg-per-s", "360",
                     "--sample-rate-hz", "200"]).stdout
    limited = os.path.join(tmp, "limited.tsv")
    r = run([lut, "-o", limited, "--strict"], trapezoid)
    check("--strict refuses a table with limited points (79) and writes nothing",
          one_error(r, 79, "lut-export")[0] and not os.path.exists(limited), r.stderr[:300])
    r = run([lut, "-o", limited], trapezoid)
    summary = json.load(open(limited + ".json"))["summary"]
    counts = "passive-limited +u %d -u %d; pressure-limited A %d B %d" % (
        summary["passive_limited_pos"], summary["passive_limited_neg"], summary["pressure_limited_A"],
        summary["pressure_limited_B"])
    c = run([lut, "--check", limited])
    check("--check counts the limited points per direction, as the sidecar's summary",
          c.returncode == 0 and counts.encode() in c.stdout and summary["pressure_limited_B"] > 0, c.stdout[:300])
    c = run([lut, "--check", limited, "--strict"])
    check("--check --strict on that table is exit 79", one_error(c, 79, "lut-export")[0], c.stderr[:300])
    fine = os.path.join(tmp, "fine.tsv")
    run([lut, "-o", fine], duty)
    c = run([lut, "--check", fine, "--strict"])
    check("--check --strict passes a table without limited points",
          c.returncode == 0 and b"passive-limited +u 0 -u 0; pressure-limited A 0 B 0" in c.stdout, c.stderr[:200])
    r = run([lut, "--check", fine, "--bench", "paper-platform"])
    check("--check with --bench is refused (64): the bench comes from the sidecar",
          one_error(r, 64, "lut-export")[0] and b"which takes --check, --sidecar, --strict" in r.stderr, r.stderr[:200])

    # A killed table/sidecar replacement (SIGKILL between the renames: the new sidecar, the old
    # table, the new table's temporary) is told apart from a changed table.
    pair = os.path.join(tmp, "pair")
    os.makedirs(pair)
    old, new = os.path.join(pair, "t.tsv"), os.path.join(tmp, "new.tsv")
    run([lut, "-o", old, "--points", "63"], duty)
    run([lut, "-o", new, "--points", "65"], duty)
    shutil.copy(new + ".json", old + ".json")
    shutil.copy(new, os.path.join(pair, ".t.tsv.tmp.Ab12Cd"))
    c = run([lut, "--check", old])
    check("--check names an interrupted replacement: \"from different runs: re-run the generation\"",
          one_error(c, 65, "lut-export")[0] and b"table and sidecar are from different runs: re-run the generation"
          in c.stderr and b".t.tsv.tmp.Ab12Cd" in c.stderr, c.stderr[:300])
    os.remove(os.path.join(pair, ".t.tsv.tmp.Ab12Cd"))
    c = run([lut, "--check", old])
    check("... and a sidecar of another grid without the temporary",
          one_error(c, 65, "lut-export")[0] and b"from different runs" in c.stderr, c.stderr[:300])
    run([lut, "-o", old, "--points", "63"], duty)
    lines = open(old, "rb").read().split(b"\n")
    lines[5] = lines[5].replace(b"\t", b"\t1", 1)
    open(old, "wb").write(b"\n".join(lines))
    c = run([lut, "--check", old])
    check("a changed value is still \"changed after it was written\", not another run",
          one_error(c, 65, "lut-export")[0] and b"changed after it was written" in c.stderr, c.stderr[:300])

    # Interrupted writes: each caught signal unlinks the temporary in flight; a SIGKILL's is
    # removed, and named, by the next run of the same output.
    out = os.path.join(tmp, "signals")
    os.makedirs(out)
    target = os.path.join(out, "long.csv")
    long_run = [gen, "--maneuver", "sine", "--cycles", "4000", "--frequency-hz", "0.25", "-o", target]
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGQUIT, signal.SIGKILL):
        process = subprocess.Popen(long_run, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                   env=dict(os.environ, LC_ALL="C", DUTYCYCLE_DATA_DIR=src))
        deadline = time.monotonic() + 30  # a hang guard: the temporary appears within the first rows
        while not any(n.startswith(".long.csv.tmp.") for n in os.listdir(out)) and time.monotonic() < deadline:
            time.sleep(0.01)
        process.send_signal(sig)
        process.communicate(timeout=30)
        left = sorted(n for n in os.listdir(out) if n.startswith(".long.csv.tmp."))
        if sig == signal.SIGKILL:
            check("SIGKILL leaves its temporary", process.returncode == -sig and len(left) == 1, repr(left))
            r = run([gen, "--sample-rate-hz", "50", "-o", target])
            check("the next run of the same output removes it and names it",
                  r.returncode == 0 and left and left[0].encode() in r.stderr and b"note: removed" in r.stderr
                  and not any(n.startswith(".long.csv.tmp.") for n in os.listdir(out)), r.stderr[:300])
        else:
            check("%s mid-write leaves no temporary and no output" % signal.Signals(sig).name,
                  process.returncode == -sig and left == [] and not os.path.exists(target),
                  "exit %s left %r" % (process.returncode, left))

    # Small ones: the /dev/full message says why, --help types numbers, replay.py's exits.
    with open("/dev/full", "wb") as full:
        r = run([gen, "--sample-rate-hz", "50"], stdout=full)
    check("stdout on /dev/full says why", one_error(r, 74, "dutycycle-gen")[0]
          and b"cannot write to standard output: No space left on device" in r.stderr, r.stderr[:200])
    for name, options in (("lut-export", ["--points", "--tolerance-N", "--from", "--constant-pressure"]),
                          ("axle-kin", ["--points", "--hub-torque-Nm", "--kingpin-angle-deg"]),
                          ("dutycycle-gen", ["--hold-s", "--sample-rate-hz", "--speed-m-per-s"]),
                          ("soil-sinkage", ["--wheel-load", "--sinkage", "--inflation-bar"])):
        text = run([tool(name), "--help"]).stdout.decode()
        typed = all(re.search(re.escape(o) + r" (INT|FLOAT)\b", text) for o in options)
        check("%s --help types its numeric options (INT, FLOAT)" % name, typed,
              [l for l in text.splitlines() if any(o + " " in l for o in options)])
    replay = [sys.executable, os.path.join(src, "share", "cosim", "replay.py")]
    r = run(replay + ["--no-such-option"])
    check("replay.py: an unknown option is exit 64, as its docstring says", r.returncode == 64, r.stderr[:200])
    version = re.search(r"project\(dutycycle VERSION ([0-9.]+)", open(os.path.join(src, "CMakeLists.txt")).read())
    r = run(replay + ["--version"])
    check("replay.py --version prints the project's version",
          r.returncode == 0 and r.stdout.decode().strip() == "replay.py " + version.group(1), r.stdout)


if __name__ == "__main__":
    sys.exit(main())
