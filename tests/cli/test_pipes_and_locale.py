#!/usr/bin/python3
"""Every tool dies quietly of SIGPIPE, and writes the same bytes in a comma-decimal locale.

Usage: test_pipes_and_locale.py --bin-dir DIR --source-dir SRC [--build-locale]

SIGPIPE: `set -o pipefail; TOOL ... | head -c 1` must end with 141 (128 + SIGPIPE) and nothing
on the tool's stderr, for soil-sinkage, axle-kin, dutycycle-gen and lut-export, each with an
output far larger than a pipe's buffer (checked), so that the tool is still writing when head
has gone.

Locale: each tool runs under LC_ALL=C and under de_DE.UTF-8 (decimal comma) with the same
arguments and input, and the exit status, stdout, stderr and every file it writes (tables,
sidecars, TDMS) must be byte-identical. Success, filter and error paths are covered, including
numbers with decimals in options, in CSV and JSON input, and in messages. A comma locale is
required: if `locale -a` has no de_DE.UTF-8 the script builds one with
`localedef -i de_DE -f UTF-8 DIR/de_DE.UTF-8` into a temporary directory and points LOCPATH at
it (--build-locale does so even when one is installed, to exercise that path). It then checks
that the locale really has a decimal comma in a child process. If neither works the test fails
with the reason; it never skips.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from comma_locale import comma_locale, without_locale  # noqa: E402

TOOLS = ("soil-sinkage", "axle-kin", "dutycycle-gen", "lut-export")
PIPE_BUFFER = 64 * 1024  # Linux's default pipe capacity


clean_env = without_locale  # no locale or dutycycle variable, LC_ALL=C, plus the overrides given


class Tools:
    def __init__(self, bin_dir, src, tmp):
        self.path = {t: os.path.join(bin_dir, t) for t in TOOLS}
        self.src, self.tmp = src, tmp
        self.soil = lambda s: os.path.join(src, "soils", s + ".json")
        self.tractor = lambda t: os.path.join(src, "tractors", t + ".json")
        self.bench = os.path.join(src, "share", "bench", "paper-platform.json")

    def run(self, tool, args, stdin=b"", env=None):
        return subprocess.run([self.path[tool]] + args, input=stdin, capture_output=True,
                              env=env or clean_env(), cwd=self.tmp, timeout=300)

    def prepare(self, tool, args, name, stdin=b""):
        """Runs a tool in the C locale and keeps its stdout as an input file for the checks."""
        result = self.run(tool, args, stdin)
        if result.returncode != 0:
            raise RuntimeError("setup: %s %s: exit %d: %s" % (tool, " ".join(args), result.returncode,
                                                              result.stderr.decode(errors="replace")))
        path = os.path.join(self.tmp, name)
        with open(path, "wb") as f:
            f.write(result.stdout)
        return path


def sigpipe_cases(t, dc, rows):
    """(tool, args, stdin file): each writes far more than a pipe holds."""
    fl, t4 = t.soil("fertile-loam"), t.tractor("t4-75-4rm")
    return [
        ("soil-sinkage", ["--soil", fl, "--tractor", t4, "--from", "-"], rows),
        ("axle-kin", ["--tractor", t4, "--bench", t.bench, "--points", "20000"], None),
        ("dutycycle-gen", ["--soil", fl, "--tractor", t4, "--bench", t.bench, "--maneuver", "lock-to-lock",
                           "--return"], None),
        ("lut-export", ["--input", dc, "--bench", t.bench, "--points", "20000"], None),
    ]


def check_sigpipe(t, dc, rows, report):
    for tool, args, stdin in sigpipe_cases(t, dc, rows):
        name = "SIGPIPE: %s ... | head -c 1 under pipefail exits 141, silently" % tool
        whole = t.run(tool, args, open(stdin, "rb").read() if stdin else b"")
        if whole.returncode != 0 or len(whole.stdout) < 4 * PIPE_BUFFER:
            report(name, ["setup: the full run exits %d with %d bytes; it must succeed with more than %d"
                          % (whole.returncode, len(whole.stdout), 4 * PIPE_BUFFER)])
            continue
        script = 'set -o pipefail; "$@" < "$STDIN_FILE" | head -c 1 > /dev/null'
        env = clean_env({"STDIN_FILE": stdin or "/dev/null"})
        # restore_signals (the default) gives bash and the tool SIGPIPE's default action.
        result = subprocess.run(["bash", "-c", script, "bash", t.path[tool]] + args, capture_output=True,
                                env=env, cwd=t.tmp, timeout=300)
        problems = []
        if result.returncode != 141:
            problems.append("exit %d, expected 141 (128 + SIGPIPE)" % result.returncode)
        if result.stderr:
            problems.append("stderr %r, expected nothing" % result.stderr[:200])
        report(name, problems)


def locale_cases(t, dc, contact, table, calibration):
    """(tool, args, stdin bytes, files the run writes) for the locale comparison."""
    fl, clay, sandy, asphalt = (t.soil(s) for s in ("fertile-loam", "moist-heavy-clay", "standard-sandy-loam",
                                                   "asphalt"))
    t4, t6 = t.tractor("t4-75-4rm"), t.tractor("t6-180")
    ss = ["--tractor", t4]
    ak = ["--tractor", t4, "--bench", t.bench]
    dg = ["--tractor", t4, "--bench", t.bench]
    lut = ["--bench", t.bench]
    with open(dc, "rb") as f:
        dc_bytes = f.read()
    with open(contact, "rb") as f:
        contact_bytes = f.read()
    return [
        # soil-sinkage
        ("soil-sinkage", ss + ["--soil", fl], b"", []),
        ("soil-sinkage", ["--soil", clay, "--tractor", t6, "--format", "csv", "--model", "extended", "--wheel",
                          "locked"], b"", []),
        ("soil-sinkage", ss + ["--soil", fl, "--wheel-load", "4321.5", "--sinkage", "0.0625", "--model",
                               "extended"], b"", []),
        ("soil-sinkage", ss + ["--soil", sandy, "--from", "-"],
         b"wheel_load_N,n,k_c,friction_angle_deg\n8000.5,0.75,5270.25,28.5\n9000,0.7,1e3,29\n", []),
        ("soil-sinkage", ss + ["--soil", asphalt, "--wheel-load-fraction", "0.25", "--model", "extended"], b"", []),
        ("soil-sinkage", ss + ["--soil", fl, "--tyre", "flexible", "--inflation-bar", "1.25", "--format", "csv"],
         b"", []),
        ("soil-sinkage", ss + ["--soil", clay, "--from", "-", "--model", "extended"],
         b"inflation_pressure_Pa,wheel_load_N\n95000.5,4000.25\n160000,5000\n", []),
        ("soil-sinkage", ss + ["--soil", fl, "-o", "ss.json"], b"", ["ss.json"]),
        ("soil-sinkage", ss + ["--soil", fl, "--wheel-load", "1e9"], b"", []),  # an error with decimals
        ("soil-sinkage", ss + ["--soil", fl, "--wheel-load", "8829,5"], b"", []),  # a comma is no decimal point
        ("soil-sinkage", ss + ["--soil", fl, "--from", "-"], b"wheel_load_N\n5000,5\n", []),
        # axle-kin
        ("axle-kin", ak, b"", []),
        ("axle-kin", ak + ["--solver", "multibody", "--points", "7", "--hub-torque-Nm", "1234.5"], b"", []),
        ("axle-kin", ak + ["--compare", "--points", "9"], b"", []),
        ("axle-kin", ak + ["--solver", "multibody", "--kingpin-angle-deg", "0", "--points", "3"], b"", []),
        ("axle-kin", ak + ["--from", "u_m"], b"0.0125\n-0.05\n0.094\n", []),
        ("axle-kin", ak + ["--from", "wheel_angle_deg"], b"wheel_angle_deg\n100.5\n-250.25\n", []),
        ("axle-kin", ak + ["--from", "u_m"], dc_bytes, []),  # each row's own torques
        ("axle-kin", ak + ["--points", "5", "-o", "ak.csv"], b"", ["ak.csv"]),
        ("axle-kin", ak + ["--hub-torque-Nm", "1,5"], b"", []),
        ("axle-kin", ak + ["--from", "u_m"], b"0.01\n0.2\n", []),  # beyond the end stop
        # dutycycle-gen
        ("dutycycle-gen", dg + ["--soil", fl, "--maneuver", "lock-to-lock", "--return"], b"", []),
        ("dutycycle-gen", ["--soil", clay, "--tractor", t6, "--bench", t.bench, "--model", "extended", "--wheel",
                           "locked", "--maneuver", "sine", "--amplitude-deg", "123.5", "--frequency-hz", "0.5",
                           "--cycles", "1"], b"", []),
        ("dutycycle-gen", dg + ["--soil", fl, "--maneuver", "ramp-hold", "--target-deg", "200.5", "--hold-s",
                                "0.25", "--wheel-rate-deg-per-s", "90.5", "--omega-eps-deg-per-s", "0.75"],
         b"", []),
        ("dutycycle-gen", dg + ["--soil", fl, "--maneuver", "file", "--sample-rate-hz", "100"],
         b"t_s,wheel_angle_deg\n0,0\n0.5,90.25\n1.0,-45.5\n", []),
        ("dutycycle-gen", dg + ["--contact", "-", "--return"], contact_bytes, []),
        ("dutycycle-gen", dg + ["--soil", asphalt, "--inflation-bar", "1.5", "--maneuver", "sine", "--cycles", "0.5"],
         b"", []),
        ("dutycycle-gen", dg + ["--soil", fl, "--stream"], b"t_s,wheel_angle_deg\n0,0\n0.001,0.5\n0.002,1.25\n",
         []),
        ("dutycycle-gen", dg + ["--soil", fl, "--maneuver", "sine", "--cycles", "0.5", "-o", "dg.csv"], b"",
         ["dg.csv"]),
        ("dutycycle-gen", dg + ["--soil", fl, "--wheel-load", "1e9"], b"", []),
        ("dutycycle-gen", dg + ["--soil", fl, "--maneuver", "file"], b"t_s,wheel_angle_deg\n0,0\n0.5,1,5\n", []),
        # lut-export
        ("lut-export", lut + ["--input", dc], b"", []),
        ("lut-export", lut + ["--format", "csv", "-o", "t.csv"], dc_bytes, ["t.csv", "t.csv.json"]),
        ("lut-export", lut + ["--input", dc, "--format", "json"], b"", []),
        ("lut-export", lut + ["--input", dc, "--format", "tdms", "-o", "t.tdms"], b"", ["t.tdms"]),
        ("lut-export", lut + ["--input", dc, "--index", "hub-angle", "--tolerance-N", "0.5"], b"", []),
        ("lut-export", lut + ["--input", dc, "--index", "wheel-angle", "--points", "33", "--from", "-300.5",
                              "--to", "250.25"], b"", []),
        ("lut-export", lut + ["--input", dc, "--valve-calibration", calibration, "-o", "v.tsv"], b"",
         ["v.tsv", "v.tsv.json"]),
        ("lut-export", lut + ["--constant-pressure", "12.5", "--format", "tdms", "-o", "c.tdms"], b"", ["c.tdms"]),
        ("lut-export", ["--check", table], b"", []),
        ("lut-export", lut + ["--input", dc, "--points", "1,5"], b"", []),
    ]


def check_locale(t, dc, contact, table, calibration, comma_env, report):
    for tool, args, stdin, files in locale_cases(t, dc, contact, table, calibration):
        results = []
        for env in (clean_env(), clean_env(comma_env)):
            for f in files:
                if os.path.exists(os.path.join(t.tmp, f)):
                    os.remove(os.path.join(t.tmp, f))
            r = t.run(tool, args, stdin, env)
            written = {}
            for f in files:
                path = os.path.join(t.tmp, f)
                written[f] = open(path, "rb").read() if os.path.exists(path) else None
            results.append((r.returncode, r.stdout, r.stderr, written))
        problems = []
        (c_code, c_out, c_err, c_files), (d_code, d_out, d_err, d_files) = results
        if c_code != d_code:
            problems.append("exit %d under C, %d under the comma locale" % (c_code, d_code))
        if c_out != d_out:
            problems.append("stdout differs (%d and %d bytes; first difference at byte %d)"
                            % (len(c_out), len(d_out), first_difference(c_out, d_out)))
        if c_err != d_err:
            problems.append("stderr differs: %r / %r" % (c_err[:160], d_err[:160]))
        for f in files:
            if c_files[f] is None:
                problems.append("%s was not written (exit %d: %r)" % (f, c_code, c_err[:160]))
            elif c_files[f] != d_files[f]:
                problems.append("%s differs" % f)
        if files and c_code != 0:
            problems.append("the run that writes %s failed: %r" % (", ".join(files), c_err[:160]))
        report("locale: %s %s gives the same bytes" % (tool, short_args(args, t.src, t.tmp)), problems)


def first_difference(a, b):
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return i
    return min(len(a), len(b))


def short_args(args, src, tmp):
    text = " ".join(args).replace(src + "/", "").replace(tmp + "/", "")
    for common in (" --tractor tractors/t4-75-4rm.json", " --bench share/bench/paper-platform.json"):
        text = (" " + text).replace(common, "").strip()
    return text if len(text) < 110 else text[:107] + "..."


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--build-locale", action="store_true",
                        help="build de_DE.UTF-8 with localedef even when one is installed")
    options = parser.parse_args()
    passed = failed = 0

    def report(name, problems):
        nonlocal passed, failed
        if problems:
            failed += 1
            print("FAIL %s: %s" % (name, "; ".join(problems)))
        else:
            passed += 1
            print("ok %s" % name)
        sys.stdout.flush()

    tmp = tempfile.mkdtemp(prefix="dutycycle-pipes-locale-")
    try:
        src = os.path.abspath(options.source_dir)
        t = Tools(os.path.abspath(options.bin_dir), src, tmp)
        missing = [p for p in t.path.values() if not os.access(p, os.X_OK)]
        if missing:
            report("setup", ["not executable: %s" % ", ".join(missing)])
            return 1
        fl, t4 = t.soil("fertile-loam"), t.tractor("t4-75-4rm")
        # Inputs made once in the C locale.
        dc = t.prepare("dutycycle-gen", ["--soil", fl, "--tractor", t4, "--bench", t.bench, "--maneuver",
                                         "lock-to-lock", "--return"], "dc.csv")
        contact = t.prepare("soil-sinkage", ["--soil", fl, "--tractor", t4, "--model", "extended"], "contact.json")
        rows = os.path.join(tmp, "rows.csv")
        with open(rows, "w") as f:
            f.write("wheel_load_N\n" + "".join("%d\n" % (4000 + 2 * i) for i in range(3000)))
        table = os.path.join(tmp, "table.tsv")
        made = t.run("lut-export", ["--input", dc, "--bench", t.bench, "-o", table])
        if made.returncode != 0:
            raise RuntimeError("setup: lut-export -o table.tsv: %r" % made.stderr)
        calibration = os.path.join(tmp, "calibration.json")
        with open(calibration, "w") as f:
            branch = lambda points: [{"command": c, "pressure_Pa": p} for c, p in points]
            a = [(100.0, 0.0), (250.0, 6.0e6), (400.0, 1.5e7), (700.0, 2.4e7)]
            b = [(50.0, 0.0), (350.0, 1.0e7), (650.0, 2.2e7)]
            json.dump({"$schema": "valve-calibration.schema.json", "id": "synthetic-test-curve",
                       "source": "SYNTHETIC: invented by tests/cli/test_pipes_and_locale.py, not a measurement",
                       "notes": "test data only; never load this onto the bench", "command_unit": "mA",
                       "A": {"serial": "TEST-A", "rising": branch(a), "falling": branch(a)},
                       "B": {"serial": "TEST-B", "rising": branch(b), "falling": branch(b)}}, f, indent=2)

        check_sigpipe(t, dc, rows, report)
        try:
            comma_env, how = comma_locale(tmp, options.build_locale)
        except RuntimeError as e:
            report("locale: a comma-decimal locale to compare with", [str(e)])
        else:
            report("locale: a comma-decimal locale to compare with (%s)" % how, [])
            check_locale(t, dc, contact, table, calibration, comma_env, report)
    except (RuntimeError, OSError, subprocess.SubprocessError) as e:
        report("setup", [str(e)])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
