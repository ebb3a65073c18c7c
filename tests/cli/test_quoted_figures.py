#!/usr/bin/python3
"""Figures share/doc/model.md quotes, held to evaluations that are not the project's own output.

Usage: test_quoted_figures.py --bin-dir DIR --source-dir SRC

  section 6   The T6.180 under its whole front load (27.8 kN): 2066 and 2045 N m of extended
              rolling shear on fertile loam and moist heavy clay, 1152 and 1587 N m with the
              printed lever (1607 on the clay with the paper bulldozing). Evaluated by the mpmath
              reference of tests/reference (30 digits, no code shared with the library), which
              must round to the quoted figures; soil-sinkage must equal the reference.
  section 11  The parking-torque brackets on asphalt, computed here from the catalogs alone:
              Gough's (mu/3) W^1.5/sqrt(p_g), the uniform circular patch (2/3) mu W a with
              a = sqrt(W/(pi p_g)), the sizing rule W_axle f sqrt(B^2/8 + E^2)/2 with f = 0.7,
              B = b, E = e + r tan(delta). Our flat patch's twist (soil-sinkage) is first held to
              a scipy dblquad of mu p_g |p| over the b x W/(b p_g) rectangle, then the ranges
              model.md states are asserted: above the circle by 9-52 % and Gough by 23-72 %,
              rising with the pressure; the locked scrub within +1..+2 % (T4.75.4RM) and
              -5..-2 % (T6.180) of the rule; the T4.75.4RM's twist -12 % from 0.8 to 2.4 bar
              against Gough's -36 %; at 1.6 bar 31 % under the rigid b x b imprint's twist and
              4-9 % under its locked scrub. A quoted percentage allows its rounding (half a unit).

Prints "ok NAME" or "FAIL NAME: reason" per check and "N passed, M failed"; exits 1 if anything
failed.
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "reference"))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "support"))
from check_runner import Failure, run_checks  # noqa: E402
from model import Reference  # noqa: E402
from scipy.integrate import dblquad  # noqa: E402

PRESSURES_BAR = (0.8, 1.2, 1.6, 2.0, 2.4)


def soil_sinkage(bin_dir, source_dir, args):
    env = {"PATH": "/usr/bin:/bin", "LC_ALL": "C", "DUTYCYCLE_DATA_DIR": source_dir}
    p = subprocess.run([os.path.join(bin_dir, "soil-sinkage")] + args, capture_output=True, text=True, env=env)
    if p.returncode != 0 or p.stderr:
        raise Failure("soil-sinkage %s: exit %d, %s" % (" ".join(args), p.returncode, p.stderr.strip()))
    return json.loads(p.stdout)


def within_quoted(value_percent, lo, hi):
    """A percentage model.md quotes as the range lo..hi (whole per cent): within half a unit."""
    return lo - 0.5 <= value_percent < hi + 0.5


class Checks:
    def __init__(self, bin_dir, source_dir):
        self.bin, self.src = bin_dir, source_dir
        self.ref = Reference(source_dir)

    def catalog(self, kind, name):
        return json.load(open(os.path.join(self.src, kind, name + ".json")))

    def check_section6(self):
        """The four section-6 figures, by the mpmath reference; the tool equal to it."""
        problems = []
        figures = []
        for soil, paper_quoted, paper_bulldozing_quoted, extended_quoted in (
                ("fertile-loam", 1152, 1153, 2066), ("moist-heavy-clay", 1587, 1607, 2045)):
            _, paper = self.ref.contact(soil, "t6-180", preset="paper", fraction=1.0)
            _, extended = self.ref.contact(soil, "t6-180", preset="extended", wheel="rolling", fraction=1.0)
            # model.md rounds to whole N m: the reference (error < 1e-13 relative) within 0.5.
            for name, value, quoted in (("paper shear", paper.shear, paper_quoted),
                                        ("paper shear + bulldozing", paper.shear + paper.bulldozing,
                                         paper_bulldozing_quoted),
                                        ("extended rolling shear", extended.shear, extended_quoted)):
                figures.append("%s %s %.1f" % (soil, name, value))
                if not abs(value - quoted) <= 0.5:
                    problems.append("%s %s: reference %.3f N m, model.md quotes %d" % (soil, name, value, quoted))
            for preset, args, want in (("paper", [], paper),
                                       ("extended", ["--model", "extended"], extended)):
                got = soil_sinkage(self.bin, self.src, ["--soil", soil, "--tractor", "t6-180",
                                                        "--wheel-load-fraction", "1"] + args)["torque"]
                # 1e-9: the library's quadrature against the reference's 30 digits (the
                # physics-columns test holds every term to the same).
                for key, value in (("shear_Nm", want.shear), ("bulldozing_Nm", want.bulldozing)):
                    if not abs(got[key] - value) <= 1e-9 * abs(value) + 1e-9:
                        problems.append("soil-sinkage %s %s %s = %.9f, reference %.9f" % (soil, preset, key, got[key], value))
        if problems:
            raise Failure("; ".join(problems))
        return ", ".join(figures)

    def parking(self, tractor):
        """Per pressure: (p_i, ours centre, ours locked, Gough, circle, rule), the brackets from
        the catalogs alone."""
        t = self.catalog("tractors", tractor)
        mu = self.catalog("soils", "asphalt")["friction_coefficient"]
        b, r = t["tyre"]["width_m"], t["tyre"]["radius_m"]
        W_axle = t["front_axle_load_N"]
        W = W_axle / 2  # the extended preset: half the front load on the wheel (model.md section 2)
        E = t["kingpin_offset_m"] + r * math.tan(math.radians(t["kingpin_angle_deg"]))
        rule = W_axle * 0.7 * math.sqrt(b * b / 8 + E * E) / 2
        rows = []
        for p_i in PRESSURES_BAR:
            p_g = p_i * 1e5 + t["tyre"]["carcass_stiffness_pressure_Pa"]
            common = ["--soil", "asphalt", "--tractor", tractor, "--model", "extended", "--inflation-bar", "%.1f" % p_i]
            centre = soil_sinkage(self.bin, self.src, common)["torque"]["shear_Nm"]
            locked = soil_sinkage(self.bin, self.src, common + ["--wheel", "locked"])["torque"]["shear_Nm"]
            # The flat patch's twist about its centre: mu p_g |p| over b x L_f, L_f = W/(b p_g)
            # (model.md section 11), by QUADPACK (the library uses the corner formula).
            L = W / (b * p_g)
            # Four times a quadrant, so that the kink of |p| at the centre is a corner of the domain.
            quad, err = dblquad(lambda y, x: math.hypot(x, y), 0, L / 2, 0, b / 2, epsabs=0, epsrel=1e-12)
            twist = 4 * mu * p_g * quad
            if not abs(centre - twist) <= 1e-9 * twist:
                raise Failure("%s at %.1f bar: soil-sinkage's twist %.9f, the quadrature %.9f" % (tractor, p_i, centre, twist))
            gough = mu / 3 * W ** 1.5 / math.sqrt(p_g)
            circle = 2 / 3 * mu * W * math.sqrt(W / (math.pi * p_g))
            rows.append((p_i, centre, locked, gough, circle, rule))
        return rows

    def check_brackets(self):
        problems, notes = [], []
        over_circle, over_gough = [], []
        for tractor, rule_range in (("t4-75-4rm", (1, 2)), ("t6-180", (-5, -2))):
            rows = self.parking(tractor)
            previous = None
            for p_i, centre, locked, gough, circle, rule in rows:
                oc, og = 100 * (centre / circle - 1), 100 * (centre / gough - 1)
                over_circle.append(oc)
                over_gough.append(og)
                # "more at high pressure"
                if previous is not None and not (oc > previous[0] and og > previous[1]):
                    problems.append("%s at %.1f bar: %.1f %% over the circle, %.1f %% over Gough: not more than at "
                                    "the pressure below" % (tractor, p_i, oc, og))
                previous = (oc, og)
                rr = 100 * (locked / rule - 1)
                notes.append("%s %.1f bar: circle %+.0f %%, Gough %+.0f %%, rule %+.1f %%" % (tractor, p_i, oc, og, rr))
                if not within_quoted(rr, *rule_range):
                    problems.append("%s at %.1f bar: the locked scrub %.1f N m is %+.2f %% from the sizing rule %.1f, "
                                    "model.md: %+d to %+d %%" % (tractor, p_i, locked, rr, rule, *rule_range))
            if tractor == "t4-75-4rm":
                ours, theirs = 100 * (rows[-1][1] / rows[0][1] - 1), 100 * (rows[-1][3] / rows[0][3] - 1)
                # model.md said -13 % until this test: the twist falls by 12.4 % (its own table's
                # rounded 277 -> 242 N m reads as -12.6 %).
                if not (within_quoted(ours, -12, -12) and within_quoted(theirs, -36, -36)):
                    problems.append("T4.75.4RM from 0.8 to 2.4 bar: ours %+.2f %% (model.md -12), Gough %+.2f %% "
                                    "(model.md -36)" % (ours, theirs))
        lo_c, hi_c, lo_g, hi_g = min(over_circle), max(over_circle), min(over_gough), max(over_gough)
        # "by 9-52 % over the circle and 23-72 % over Gough's form": the ends of the ranges.
        if not (within_quoted(lo_c, 9, 9) and within_quoted(hi_c, 52, 52) and within_quoted(lo_g, 23, 23)
                and within_quoted(hi_g, 72, 72)):
            problems.append("over the circle %.2f-%.2f %% (model.md 9-52), over Gough %.2f-%.2f %% (model.md 23-72)"
                            % (lo_c, hi_c, lo_g, hi_g))
        # At 1.6 bar against the rigid tyre's b x b imprint (T4.75.4RM 250 against 362, T6.180
        # 1361 against 1965; locked 945 against 988, 3301 against 3639).
        locked_less = []
        for tractor in ("t4-75-4rm", "t6-180"):
            common = ["--soil", "asphalt", "--tractor", tractor, "--model", "extended"]
            flat = soil_sinkage(self.bin, self.src, common + ["--inflation-bar", "1.6"])["torque"]["shear_Nm"]
            rigid = soil_sinkage(self.bin, self.src, common)["torque"]["shear_Nm"]
            flat_l = soil_sinkage(self.bin, self.src, common + ["--inflation-bar", "1.6", "--wheel", "locked"])["torque"]["shear_Nm"]
            rigid_l = soil_sinkage(self.bin, self.src, common + ["--wheel", "locked"])["torque"]["shear_Nm"]
            less = 100 * (1 - flat / rigid)
            locked_less.append(100 * (1 - flat_l / rigid_l))
            if not within_quoted(less, 31, 31):
                problems.append("%s at 1.6 bar: the twist %.1f against the rigid imprint's %.1f, %.2f %% less "
                                "(model.md 31 %%)" % (tractor, flat, rigid, less))
        if not (within_quoted(min(locked_less), 4, 9) and within_quoted(max(locked_less), 4, 9)):
            problems.append("the locked scrub at 1.6 bar %.2f and %.2f %% under the rigid imprint's (model.md 4-9 %%)"
                            % tuple(locked_less))
        if problems:
            raise Failure("; ".join(problems))
        return "over the circle %.1f-%.1f %%, over Gough %.1f-%.1f %%" % (lo_c, hi_c, lo_g, hi_g)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    args = parser.parse_args()
    c = Checks(os.path.abspath(args.bin_dir), os.path.abspath(args.source_dir))
    return run_checks([("section 6: the T6.180's quoted torques, by the mpmath reference", c.check_section6),
                       ("section 11: the parking-torque brackets, from the catalogs", c.check_brackets)])


if __name__ == "__main__":
    sys.exit(main())
