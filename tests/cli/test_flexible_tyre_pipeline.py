#!/usr/bin/python3
"""The flexible tyre through the whole pipeline (share/doc/model.md section 11).

Usage: test_flexible_tyre_pipeline.py --bin-dir DIR --source-dir SRC

For every tractor x surface of the catalogs and both presets, at --inflation-bar 1.0 (the
T6.180's axle variants on asphalt and fertile loam only: their tyre and contact are the T6.180's):
  * soil-sinkage reports the tyre mode; its JSON piped into dutycycle-gen --contact - gives the
    same bytes as dutycycle-gen computing the contact itself with the same options;
  * the duty cycle's provenance carries the tyre model, the pressures and the mode, and so does
    lut-export's sidecar; lut-export --check accepts the table;
  * where the tyre did not flatten, every data row equals the rigid tyre's; where it did, the
    rows differ (the flat patch's torque);
and the options that define the contact are refused next to --contact, as is --inflation-bar
with --tyre rigid (exit 64). Last, the tables of share/doc/model.md section 11 (the jump at the
switch, the cross-checks on asphalt) are what share/tyre/flexible_tyre_tables.py prints with these
tools.

Prints "ok NAME" or "FAIL NAME: reason" per check, then "N passed, M failed"; exit 1 on a
failure. Takes a few seconds.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile


def run(ctx, tool, args, stdin=b"", cwd=None):
    env = {"PATH": "/usr/bin:/bin", "LC_ALL": "C", "DUTYCYCLE_DATA_DIR": ctx.source_dir}
    return subprocess.run([os.path.join(ctx.bin_dir, tool)] + args, input=stdin, capture_output=True,
                          env=env, cwd=cwd, timeout=60)


def provenance_of(duty_cycle):
    for line in duty_cycle.decode().splitlines():
        if line.startswith("# provenance: "):
            return json.loads(line[len("# provenance: "):])
    raise ValueError("no '# provenance:' line")


def data_rows(duty_cycle):
    return [line for line in duty_cycle.decode().splitlines() if not line.startswith("#")]


class Context:
    def __init__(self, bin_dir, source_dir):
        self.bin_dir = os.path.abspath(bin_dir)
        self.source_dir = os.path.abspath(source_dir)
        self.passed = self.failed = 0

    def check(self, name, problems):
        if problems:
            self.failed += 1
            print("FAIL %s: %s" % (name, "; ".join(problems)))
        else:
            self.passed += 1
            print("ok %s" % name)


def check_case(ctx, tmp, tractor, soil, preset):
    problems = []
    contact_args = ["--soil", soil, "--tractor", tractor, "--model", preset]
    # 100 Hz: what is checked (bytes, provenance, modes, a table that passes --check) does not
    # depend on the rate, and the sanitizer run pays for every sample.
    maneuver = ["--maneuver", "lock-to-lock", "--return", "--sample-rate-hz", "100"]
    ss = run(ctx, "soil-sinkage", contact_args + ["--inflation-bar", "1.0"])
    if ss.returncode != 0:
        return ["soil-sinkage exit %d: %s" % (ss.returncode, ss.stderr.decode().strip())], None
    report = json.loads(ss.stdout)
    mode = report["tyre_mode"]
    if report["model"]["tyre"] != "flexible" or report["ground_pressure_Pa"] != 130000:
        problems.append("soil-sinkage: model.tyre %r, ground pressure %r" % (report["model"]["tyre"],
                                                                          report["ground_pressure_Pa"]))
    if soil == "asphalt" and mode != "flexible":
        problems.append("on asphalt the flexible tyre always flattens, tyre_mode %r" % mode)
    piped = run(ctx, "dutycycle-gen", ["--contact", "-", "--tractor", tractor] + maneuver, stdin=ss.stdout)
    direct = run(ctx, "dutycycle-gen", contact_args + ["--inflation-bar", "1.0"] + maneuver)
    rigid = run(ctx, "dutycycle-gen", contact_args + maneuver)
    for label, proc in (("piped", piped), ("direct", direct), ("rigid", rigid)):
        if proc.returncode != 0:
            return problems + ["dutycycle-gen (%s) exit %d: %s" % (label, proc.returncode,
                                                                  proc.stderr.decode().strip())], mode
    if piped.stdout != direct.stdout:
        problems.append("--contact - and the direct form give different bytes")
    provenance = provenance_of(direct.stdout)
    contact = provenance["parameters"]["contact"]
    if (contact.get("tyre"), contact.get("inflation_pressure_Pa"), contact.get("carcass_stiffness_pressure_Pa")) != \
            ("flexible", 100000.0, 30000.0):
        problems.append("duty cycle provenance: contact parameters %r" % contact)
    tyre_contact = provenance["parameters"].get("tyre_contact", {})
    if tyre_contact.get("tyre_mode") != mode or tyre_contact.get("rigid_peak_pressure_Pa") != report["rigid_peak_pressure_Pa"]:
        problems.append("duty cycle provenance: tyre_contact %r, soil-sinkage says %r" % (tyre_contact, mode))
    if "tyre_contact" in provenance_of(rigid.stdout)["parameters"]:
        problems.append("the rigid tyre's duty cycle carries a tyre_contact")
    same_rows = data_rows(direct.stdout) == data_rows(rigid.stdout)
    if mode == "rigid" and not same_rows:
        problems.append("the tyre did not flatten, yet the rows differ from the rigid tyre's")
    if mode == "flexible" and same_rows:
        problems.append("the tyre flattened, yet the rows equal the rigid tyre's")
    table = os.path.join(tmp, "%s_%s_%s.tsv" % (tractor, soil, preset))
    dc = table + ".dc.csv"
    with open(dc, "wb") as f:
        f.write(direct.stdout)
    lut = run(ctx, "lut-export", ["--input", dc, "-o", table])
    if lut.returncode != 0:
        return problems + ["lut-export exit %d: %s" % (lut.returncode, lut.stderr.decode().strip())], mode
    with open(table + ".json") as f:
        sidecar = json.load(f)
    parameters = json.dumps(sidecar)
    if '"tyre_contact"' not in parameters or '"tyre": "flexible"' not in parameters:
        problems.append("lut-export's sidecar lacks the tyre model or mode")
    check = run(ctx, "lut-export", ["--check", table])
    if check.returncode != 0:
        problems.append("lut-export --check exit %d: %s" % (check.returncode, check.stderr.decode().strip()))
    return problems, mode


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    options = parser.parse_args()
    ctx = Context(options.bin_dir, options.source_dir)
    names = lambda folder: sorted(os.path.splitext(os.path.basename(p))[0]
                                  for p in glob.glob(os.path.join(ctx.source_dir, folder, "*.json")))
    modes = {}
    with tempfile.TemporaryDirectory() as tmp:
        for tractor in names("tractors"):
            # The T6.180's axle variants (model.md section 13) carry its tyre and load, so their
            # contact is the T6.180's: two surfaces (the tyre flattens on both at 1.0 bar with the
            # paper preset) cover their chain at half the time (the sanitizer run has this test).
            paper_tractor = tractor in ("t4-75-4rm", "t6-180")
            for soil in names("soils") if paper_tractor else ["asphalt", "fertile-loam"]:
                for preset in ("paper", "extended"):
                    problems, mode = check_case(ctx, tmp, tractor, soil, preset)
                    modes[(tractor, soil, preset)] = mode
                    ctx.check("%s x %s x %s at 1.0 bar (tyre_mode %s) through the pipeline"
                              % (tractor, soil, preset, mode), problems)
        # At 1.0 bar the paper preset's whole front load flattens the tyre on the loams.
        ctx.check("both modes occur among the catalog cases at 1.0 bar",
                  [] if {"rigid", "flexible"} <= set(modes.values()) else ["modes %r" % set(modes.values())])
        contact_file = os.path.join(tmp, "contact.json")
        with open(contact_file, "wb") as f:
            f.write(run(ctx, "soil-sinkage", []).stdout)
        for extra in (["--tyre", "flexible"], ["--inflation-bar", "1.0"]):
            proc = run(ctx, "dutycycle-gen", ["--contact", contact_file] + extra)
            ctx.check("dutycycle-gen --contact with %s is a usage error" % extra[0],
                      [] if proc.returncode == 64 and b"--tyre and --inflation-bar define the contact" in proc.stderr
                      else ["exit %d: %r" % (proc.returncode, proc.stderr)])
        proc = run(ctx, "dutycycle-gen", ["--soil", "fertile-loam", "--tyre", "rigid", "--inflation-bar", "1"])
        ctx.check("dutycycle-gen --inflation-bar with --tyre rigid is a usage error",
                  [] if proc.returncode == 64 and proc.stderr == b"dutycycle-gen: --inflation-bar implies --tyre "
                  b"flexible; it cannot be combined with --tyre rigid\n" else ["exit %d: %r" % (proc.returncode, proc.stderr)])
    with open(os.path.join(ctx.source_dir, "share", "doc", "model.md"), encoding="utf-8") as f:
        doc = f.read()
    for table in ("switch-jump", "parking-torque"):
        script = os.path.join(ctx.source_dir, "share", "tyre", "flexible_tyre_tables.py")
        proc = subprocess.run([sys.executable, script, table, "--bin", ctx.bin_dir, "--data", ctx.source_dir],
                              capture_output=True, timeout=120)
        marker = "flexible_tyre_tables.py " + table
        block = "<!-- %s -->\n%s<!-- end %s -->" % (marker, proc.stdout.decode(), marker)
        ctx.check("share/doc/model.md holds what share/tyre/flexible_tyre_tables.py %s prints" % table,
                  ["exit %d: %r" % (proc.returncode, proc.stderr)] if proc.returncode != 0 else
                  [] if block in doc else ["the table in model.md differs: rerun the script and paste its output"])
    print("%d passed, %d failed" % (ctx.passed, ctx.failed))
    return 1 if ctx.failed else 0


if __name__ == "__main__":
    sys.exit(main())
