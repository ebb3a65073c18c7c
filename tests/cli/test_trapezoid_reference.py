#!/usr/bin/python3
"""axle-kin's trapezoid rows against an independent high-precision reference (share/doc/model.md
section 13), column by column.

Usage: test_trapezoid_reference.py --bin-dir DIR --source-dir SRC

The reference reads the tractor and bench catalogs' JSON itself (and the asymmetric test fixtures
tests/kinematics/asymmetric-*.json, which are not catalog entries) (not the library's loader) and
shares no formula with the closed form: it finds every angle as a root of a distance equation
with mpmath at 40 digits (the cylinder's pins |D(gamma) - C| = L, the track rod
|A_R - A_L| = t, the twins' mean travel), the derivatives and the force by central differences
in 40 digits (virtual work, F = sum M dgamma/du), the steering-wheel angle from the chambers'
volumes, and the pressures from the fed volume's difference quotient. For each trapezoid
tractor it runs the sweep (9 rows between the stops, u evenly between the reference's own stops)
and compares every column: u within 6e-10 m, angles within 1e-8 deg, rates within 1e-8 relative,
lengths within 2e-9 m, force and pressures within 1e-8 relative + half a unit of the printed
last decimal (the tool prints 9 decimals, 6 for the force and pressures: its rounding is the
larger part of these bounds).
Prints "ok ..." / "FAIL ..." lines, then "N passed, M failed"; exits 1 on failure.
"""
import argparse
import json
import os
import subprocess
import sys

try:
    import mpmath as mp
except ImportError:  # pragma: no cover
    print("FAIL setup: python3-mpmath is not installed")
    print("0 passed, 1 failed")
    sys.exit(1)

mp.mp.dps = 40


def vec(p):
    return mp.matrix([mp.mpf(repr(p[0])), mp.mpf(repr(p[1]))])


def turned(kingpin, point, gamma):
    """A knuckle's point turned clockwise (seen from above) by gamma about its kingpin."""
    d = point - kingpin
    return kingpin + mp.matrix([d[0] * mp.cos(gamma) + d[1] * mp.sin(gamma),
                                -d[0] * mp.sin(gamma) + d[1] * mp.cos(gamma)])


def dist(a, b):
    return mp.sqrt((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2)


class Reference:
    def __init__(self, tractor, bench):
        k = tractor["steering_linkage"]
        self.type = k["type"]
        self.O = {"right": vec(k["kingpin_R_m"]), "left": vec(k["kingpin_L_m"])}
        self.A = {"right": vec(k["arm_R_m"]), "left": vec(k["arm_L_m"])}
        self.t = dist(self.A["right"], self.A["left"])
        self.lock = mp.radians(mp.mpf(repr(k["inner_lock_angle_deg"])))
        cylinders = k["cylinders"] if self.type == "twin-cylinder" else {k["cylinder"]["side"]: k["cylinder"]}
        self.cyl = []
        for side in ("right", "left"):
            if side in cylinders:
                c = cylinders[side]
                D, rod = mp.mpf(repr(c["bore_m"])), mp.mpf(repr(c["rod_m"]))
                self.cyl.append({"side": side, "C": vec(c["base_m"]), "D": vec(c["rod_end_m"]),
                                 "bore": mp.pi / 4 * D * D, "annulus": mp.pi / 4 * (D * D - rod * rod)})
        for c in self.cyl:
            c["L0"] = dist(c["D"], c["C"])
            c["sigma"] = 1 if self.length(c, mp.mpf("1e-20")) > c["L0"] else -1
        self.V = mp.mpf(repr(bench["steering_unit"]["displacement_m3_per_rev"])) / (2 * mp.pi)

    def length(self, c, gamma):
        return dist(turned(self.O[c["side"]], c["D"], gamma), c["C"])

    def gamma_L(self, gR):
        """The left hub angle the track rod allows, a root of |A_R - A_L| = t near gR."""
        AR = turned(self.O["right"], self.A["right"], gR)
        return mp.findroot(lambda g: dist(AR, turned(self.O["left"], self.A["left"], g)) - self.t, gR)

    def gamma_R_of_L(self, gL):
        AL = turned(self.O["left"], self.A["left"], gL)
        return mp.findroot(lambda g: dist(turned(self.O["right"], self.A["right"], g), AL) - self.t, gL)

    def u_of(self, gR):
        gL = self.gamma_L(gR)
        travel = [c["sigma"] * (self.length(c, gR if c["side"] == "right" else gL) - c["L0"]) for c in self.cyl]
        return sum(travel) / len(travel)

    def gamma_R(self, u):
        """The right hub angle at u: a root bracketed by the stops (u is monotone in gamma_R; a
        starting guess from a typical ratio would leave an asymmetric axle's range)."""
        lo, hi = self.gamma_R_of_L(-self.lock), self.lock
        g = mp.findroot(lambda g: self.u_of(g) - u, (lo, hi), solver="anderson")
        return mp.findroot(lambda g: self.u_of(g) - u, g)  # the secant's last digits

    def state(self, u):
        gR = self.gamma_R(u)
        gL = self.gamma_L(gR)
        return gR, gL, [self.length(c, gR if c["side"] == "right" else gL) for c in self.cyl]

    def fed(self, u, direction, h=mp.mpf("1e-12")):
        """The oil into the chambers that grow moving in `direction`, per metre of u."""
        L1, L0 = self.state(u + direction * h)[2], self.state(u)[2]
        volume = 0
        for c, a, b in zip(self.cyl, L1, L0):
            volume += abs(a - b) * (c["bore"] if a > b else c["annulus"])
        return volume / h

    def wheel_angle(self, u):
        side = 1 if u > 0 else -1
        Ls = self.state(u)[2]
        volume = 0
        for c, L in zip(self.cyl, Ls):
            grew = L > c["L0"]
            volume += abs(L - c["L0"]) * (c["bore"] if grew else c["annulus"])
        return side * volume / self.V

    def row(self, u, M):
        gR, gL, Ls = self.state(u)
        h = mp.mpf("1e-15")
        pR, pL, _ = self.state(u + h)
        mR, mL, _ = self.state(u - h)
        dR, dL = (pR - mR) / (2 * h), (pL - mL) / (2 * h)
        force = M * dR + M * dL
        line = 1 if force >= 0 else -1
        p = abs(force) / self.fed(u, line) / mp.mpf(1e5)
        return [u, mp.degrees(self.wheel_angle(u)), mp.degrees(gR), mp.degrees(gL), dR, dL] + Ls + \
            [force, p if line > 0 else 0, 0 if line > 0 else p]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    args = parser.parse_args()
    passed = failed = 0
    bench = json.load(open(os.path.join(args.source_dir, "share/bench/paper-platform.json")))
    # The catalog's trapezoids are mirror-symmetric (a left/right mix-up of their constants gives
    # the same bits); the test fixtures of tests/kinematics are not: different kingpin positions,
    # arm lengths, cylinders and pins left and right (trapezoid_geometries.hpp holds the same).
    paths = [os.path.join(args.source_dir, "tractors", t + ".json") for t in ("t6-180-trapezoid", "t6-180-twin-cylinder")]
    paths += [os.path.join(args.source_dir, "tests", "kinematics", f + ".json")
              for f in ("asymmetric-single-cylinder", "asymmetric-twin-cylinder")]
    for path in paths:
        tractor_id = os.path.splitext(os.path.basename(path))[0]
        ref = Reference(json.load(open(path)), bench)
        name = "%s: every column of the sweep equals the 40-digit reference" % tractor_id
        run = subprocess.run([os.path.join(args.bin_dir, "axle-kin"), "--tractor", path, "--points", "9",
                              "--hub-torque-Nm", "1000"], capture_output=True, text=True)
        lines = run.stdout.strip().split("\n")
        if run.returncode != 0 or len(lines) != 10 or any(x in run.stdout for x in ("nan", "inf")):
            failed += 1
            print("FAIL %s: axle-kin exit %d, %d lines: %s" % (name, run.returncode, len(lines), run.stderr.strip()))
            continue
        header = lines[0].split(",")
        problems = []
        # The stops: the inner wheel at the lock on each side.
        first, last = [mp.mpf(x) for x in lines[1].split(",")], [mp.mpf(x) for x in lines[-1].split(",")]
        if abs(last[2] - mp.degrees(ref.lock)) > 1e-8 or abs(first[3] + mp.degrees(ref.lock)) > 1e-8:
            problems.append("the end stops are not the locks: gamma_R %s at the right, gamma_L %s at the left"
                            % (last[2], first[3]))
        u_min, u_max = ref.u_of(ref.gamma_R_of_L(-ref.lock)), ref.u_of(ref.lock)
        # The rows' u, evenly between the reference's stops (the tool prints u to 1e-9 m, which
        # is too coarse to compare angles at 1e-8 deg where dgamma/du reaches 20 rad/m).
        for k, line in enumerate(lines[1:]):
            values = [mp.mpf(x) for x in line.split(",")]
            u = u_min + (u_max - u_min) * k / (len(lines) - 2)
            if abs(values[0] - u) > 6e-10:
                problems.append("row %d: u = %s, reference %s" % (k, values[0], mp.nstr(u, 15)))
            expected = ref.row(u, 1000)
            printed = line.split(",")
            for column, got, want, text in zip(header[1:], values[1:], expected[1:], printed[1:]):
                # Half a unit of the printed last decimal (6 for the force and pressures: 5e-7 is
                # 1.4e-8 of a 35 bar pressure, above the 1e-8 relative alone).
                half_unit = mp.mpf(5) * mp.mpf(10) ** (-1 - len(text.split(".")[1])) if "." in text else 0
                if column.endswith("_deg"):
                    bad = abs(got - want) > 1e-8
                elif column.endswith("_length_m"):
                    bad = abs(got - want) > 2e-9
                else:  # rates, force, pressures: relative (a zero pressure must be zero)
                    bad = abs(got - want) > 1e-8 * max(abs(want), mp.mpf(1e-300)) + half_unit + (1e-12 if want == 0 else 0)
                if bad:
                    problems.append("u = %s: %s = %s, reference %s" % (values[0], column, got, mp.nstr(want, 15)))
        if problems:
            failed += 1
            print("FAIL %s: %s" % (name, "; ".join(problems[:5])))
        else:
            passed += 1
            print("ok %s" % name)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
