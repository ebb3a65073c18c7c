#!/usr/bin/python3
"""lut-export --format veristand-profile: NI VeriStand's Profile Interpolation custom device's
CSV (NIVeriStandAdd-Ons/Profile-Interpolation-Custom-Device, its Example_Table.csv and
Example_Table_With_Limits.csv: Profile Name, Position (<unit>), Load (<unit>)[, Lower Limit
(<unit>), Upper Limit (<unit>)], a profile's points together and increasing).

Against hand-written files: a flat 20-bar table written as a profile (set-point load), the
same as a force profile (the force p * A of the bench's annulus, computed here from its
catalog), and a force profile with limits from a hand-written three-point band file (the
limits halfway between band points are the bands' means). Then a real duty cycle's profile
against the tsv table of the same duty cycle (the same positions and set-points per valve),
--check on good and broken profiles, and the usage errors.

Usage: test_veristand_profile.py --bin-dir DIR --source-dir SRC
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

failures = []


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + str(detail)))
    if not ok:
        failures.append(name)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    o = parser.parse_args()
    lut = os.path.join(o.bin_dir, "lut-export")
    src = o.source_dir
    bench = os.path.join(src, "share/bench/paper-platform.json")
    env = dict(os.environ, LC_ALL="C")
    work = tempfile.mkdtemp(prefix="veristand_profile_")

    def run(args, stdin=b""):
        return subprocess.run([lut] + args, input=stdin, capture_output=True, env=env, timeout=60)

    flat = ["--constant-pressure", "20", "--points", "5", "--from", "-80", "--to", "80", "--bench", bench,
            "--format", "veristand-profile"]
    # 1. The set-point profile, written by hand: both valves at 20 bar over the grid (the table's
    # decimals: 1e-6 mm, 1e-4 bar).
    expected = "Profile Name,Position (mm),Load (bar)\n"
    for name in ("Valve A (rod toward +u)", "Valve B (rod toward -u)"):
        for u in ("-80.000000", "-40.000000", "0.000000", "40.000000", "80.000000"):
            expected += "%s,%s,20.0000\n" % (name, u)
    r = run(flat)
    check("set-point profile equals the hand-written one", r.returncode == 0 and r.stdout.decode() == expected,
          r.stderr.decode() + r.stdout.decode()[:300])

    # 2. The force profile: F = p * A, A the load cylinder's annulus pi/4 (bore^2 - rod^2).
    cylinder = json.load(open(bench))["load_cylinder"]
    area = math.pi / 4 * (cylinder["bore_m"] ** 2 - cylinder["rod_m"] ** 2)
    force = "%.3f" % (20e5 * area)
    r = run(flat + ["--load", "force"])
    lines = r.stdout.decode().splitlines()
    check("force profile: header", lines[:1] == ["Profile Name,Position (mm),Load (N)"], lines[:1])
    check("force profile: every load is p * A = %s N" % force,
          len(lines) == 11 and all(l.split(",")[2] == force for l in lines[1:]), lines[1:3])

    # 3. Limits from a hand-written band file: at u = -40 and +40, halfway between band points,
    # the limits are the means of the neighbouring band values.
    bands = os.path.join(work, "bands.csv")
    with open(bands, "w") as f:
        f.write("u_mm,pos_p5_N,pos_p50_N,pos_p95_N,neg_p5_N,neg_p50_N,neg_p95_N\n"
                "-80,1000,1100,1200,2000,2100,2200\n"
                "0,3000,3100,3200,4000,4100,4200\n"
                "80,5000,5100,5200,6000,6100,6200\n")
    r = run(flat + ["--load", "force", "--limits", bands])
    expected = "Profile Name,Position (mm),Load (N),Lower Limit (N),Upper Limit (N)\n"
    limits = {"A": [(1000, 1200), (2000, 2200), (3000, 3200), (4000, 4200), (5000, 5200)],
              "B": [(2000, 2200), (3000, 3200), (4000, 4200), (5000, 5200), (6000, 6200)]}
    for valve, name in (("A", "Valve A (rod toward +u)"), ("B", "Valve B (rod toward -u)")):
        for u, (lo, hi) in zip(("-80.000000", "-40.000000", "0.000000", "40.000000", "80.000000"), limits[valve]):
            expected += "%s,%s,%s,%d.000,%d.000\n" % (name, u, force, lo, hi)
    check("limits: the hand-written bands interpolated onto the table", r.returncode == 0 and r.stdout.decode() == expected,
          r.stderr.decode() + r.stdout.decode()[:400])
    profile = os.path.join(work, "limits.csv")
    r = run(flat + ["--load", "force", "--limits", bands, "-o", profile])
    c = run(["--check", profile])
    check("--check accepts the profile with limits", r.returncode == 0 and c.returncode == 0 and b"with limits" in c.stdout,
          c.stdout + c.stderr)

    # 4. A real duty cycle: the profile's positions and loads are the tsv table's u_mm and each
    # valve's set-point column.
    gen = subprocess.run([os.path.join(o.bin_dir, "dutycycle-gen"), "--soil", "fertile-loam", "--maneuver",
                          "lock-to-lock", "--return"], capture_output=True, env=env, timeout=60)
    check("dutycycle-gen", gen.returncode == 0, gen.stderr.decode())
    tsv = run(["--bench", bench, "--points", "41"], gen.stdout).stdout.decode().splitlines()
    columns = tsv[0].split("\t")
    rows = [dict(zip(columns, l.split("\t"))) for l in tsv[1:]]
    prof = run(["--bench", bench, "--points", "41", "--format", "veristand-profile"], gen.stdout).stdout.decode()
    plines = prof.splitlines()[1:]
    want = ["Valve A (rod toward +u),%s,%s" % (r["u_mm"], r["p_A_bar"]) for r in rows] + \
           ["Valve B (rod toward -u),%s,%s" % (r["u_mm"], r["p_B_bar"]) for r in rows]
    check("duty cycle: the profile holds the tsv table's positions and set-points per valve",
          plines == want and len(rows) == 41, (plines[:2], want[:2]))
    check("duty cycle: the two valves' set-points differ (the check can fail)",
          [r["p_A_bar"] for r in rows] != [r["p_B_bar"] for r in rows])
    real = os.path.join(work, "real.csv")
    with open(real, "w") as f:
        f.write(prof)
    c = run(["--check", real])
    check("--check accepts the duty cycle's profile", c.returncode == 0 and b"2 profiles x 41 points" in c.stdout,
          c.stdout + c.stderr)
    # The NI example's layout (hand-written after the repository's Example_Table.csv, our names).
    example = os.path.join(work, "example.csv")
    with open(example, "w") as f:
        f.write("Profile Name,Position (mm),Load (bar)\nValve A (rod toward +u),0,0\nValve A (rod toward +u),5,50\n"
                "Valve A (rod toward +u),10,100\nValve B (rod toward -u),0,0\nValve B (rod toward -u),5,500\n"
                "Valve B (rod toward -u),10,1000\n")
    c = run(["--check", example])
    check("--check accepts a hand-written example", c.returncode == 0, c.stdout + c.stderr)

    # 5. Broken profiles: exit 65 and the line named.
    good = open(profile).read().splitlines()
    broken = {
        "decreasing position": (good[:2] + [good[3], good[2]] + good[4:], ":4:"),
        "lower above upper": (good[:2] + [",".join(good[2].split(",")[:3] + ["9999.000", "1.000"])] + good[3:], ":3:"),
        "a third profile": (good + ["Profile #3,0,0,0,0"], ":12:"),
        "units differ": ([good[0].replace("Lower Limit (N)", "Lower Limit (bar)")] + good[1:], ":1:"),
        "a profile resumes": (good[:3] + [good[7]] + good[3:7] + good[8:], ":5:"),
        "negative load": (good[:2] + [",".join(good[2].split(",")[:2] + ["-1.000"] + good[2].split(",")[3:])] + good[3:],
                          ":3:"),
    }
    for name, (lines, where) in broken.items():
        path = os.path.join(work, "broken.csv")
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
        c = run(["--check", path])
        check("--check refuses %s (exit 65, %s)" % (name, where), c.returncode == 65 and where in c.stderr.decode(),
              "exit %d: %s" % (c.returncode, c.stderr.decode().strip()))

    # 6. Usage: limits need a force load; --load and --limits only with this format.
    for args, what in ((flat + ["--limits", bands], "--limits with a set-point load"),
                       (flat[:-2] + ["--load", "force"], "--load with the tsv format"),
                       (flat + ["--load", "force", "--limits", bands, "--index", "wheel-angle"], "--limits off the rod")):
        r = run(args)
        check("usage error: %s (exit 64)" % what, r.returncode == 64 and r.stdout == b"", r.stderr.decode())
    r = run(flat + ["--load", "force", "--limits", os.path.join(work, "no-such-bands.csv"), "-o",
                    os.path.join(work, "none.csv")])
    check("a missing band file: exit 66, nothing written",
          r.returncode == 66 and not os.path.exists(os.path.join(work, "none.csv")), r.stderr.decode())

    subprocess.run(["rm", "-rf", work])
    print("%d failed" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
