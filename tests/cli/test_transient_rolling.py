#!/usr/bin/python3
"""dutycycle-gen --model transient between rest and a rolled arc (0 < |lambda| < 1, model.md
section 10), against the Lagrangian reference tests/reference/transient_lagrangian.py.

Usage: test_transient_rolling.py --bin-dir DIR --source-dir SRC

The reference follows each soil element back through the contact (its entry angle in closed
form, its slip as integrals along its path, the free wheel's roll rate as a root per step) and
shares no code or numerical method with the library's Eulerian field. Its own error is estimated
here every run, by a second evaluation at half the panels and twice the angle step, and enters
each tolerance; the library's part of each tolerance is its grid's, measured (see the checks).

  standing pivot  V = 0, a free wheel pivoting about K from rest on its static patch: it rolls
                  back along its arc and its patch blends toward the rear arc (|lambda| from 0 to
                  0.55 over 30 deg). M_sh and the mobilised fraction of both wheels at 1-30 deg,
                  on the default grid and on 128 x 64 cells (fertile loam, standard sandy loam;
                  and asphalt, where the patch stays static: the free wheel's root alone).
  roll out        A tractor that starts at 1 m/s with the hub angles held: each wheel rolls out
                  of its static patch onto its leading arc (lambda from 0 to 0.8) while the
                  vehicle turns, the soil turning about the turn centre in the wheel frame.

Prints "ok NAME" or "FAIL NAME: reason" per check and "N passed, M failed"; exits 1 if anything
failed.
"""
import argparse
import json
import math
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "reference"))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "support"))
import transient_lagrangian as lagrangian  # noqa: E402
from check_runner import Failure, run_checks  # noqa: E402
from model import Reference  # noqa: E402
from test_transient_chain import run  # noqa: E402  (dutycycle-gen's rows, as the chain test reads them)

RAD = math.pi / 180.0
TRACTOR = "t4-75-4rm"




def reference_with_error(soil, tractor, k, ks, side, P0, v_cx, checkpoints, step, panels):
    """The reference at (step, panels) and its error estimated against (2 step, panels / 2): the
    change bounds the finer evaluation's error where both converge monotonically (measured on
    fertile loam: the step's share 1e-4, the panels' 2e-3 at 1 deg down to 3e-4 at 30 deg)."""
    fine, patch, direction = lagrangian.rolling_run(soil, tractor, k, ks, side, P0, v_cx, checkpoints, step, panels)
    coarse, _, _ = lagrangian.rolling_run(soil, tractor, k, ks, side, P0, v_cx, checkpoints, 2 * step, panels // 2)
    return [(f, [abs(a - b) for a, b in zip(f, c)]) for f, c in zip(fine, coarse)], patch


class Checks:
    def __init__(self, bin_dir, source_dir, tmp):
        self.bin, self.src, self.tmp = bin_dir, source_dir, tmp
        self.ref = Reference(source_dir)

    def catalog(self, kind, name):
        return json.load(open(os.path.join(self.src, kind, name + ".json")))

    def check_standing_pivot(self, soil, grids):
        """V = 0, rolling: M_sh and the mobilised fraction of both wheels at 1-30 deg of hub angle."""
        ks = self.catalog("soils", soil)["shear_deformation_modulus_m"]
        s, t = self.ref.soil(soil), self.ref.tractor(TRACTOR)
        k, _ = self.ref.contact(soil, TRACTOR, preset="extended", wheel="rolling")
        runs = {g: run(self.bin, ["--soil", soil, "--model", "transient", "--maneuver", "ramp-hold", "--target-deg",
                                  "800", "--hold-s", "0", "--sample-rate-hz", "200", "--transient-grid", g], self.tmp)
                for g in grids}
        rows = runs[grids[0]]
        g0 = {side: float(rows[0]["gamma_%s_deg" % side]) for side in "RL"}
        picks = []
        for target in (1.0, 3.0, 6.0, 10.0, 20.0, 30.0):
            for side in "RL":
                i = min(range(len(rows)), key=lambda i: abs(float(rows[i]["gamma_%s_deg" % side]) - g0[side] - target))
                picks.append((side, i, (float(rows[i]["gamma_%s_deg" % side]) - g0[side]) * RAD))
        # Both wheels steer right (+gamma); the left wheel's pivot is the right one's mirror image
        # (K on the other side, the wheel rolling the other way), so one reference serves both:
        # the right wheel's at each wheel's angle turned.
        angles = sorted(p[2] for p in picks)
        if not angles[0] > 0:
            raise Failure("the ramp does not turn both hubs from the start: %s" % angles[:3])
        Ky = -k.d  # the right wheel's K = (0, -d)
        ref, patch = reference_with_error(s, t, k, ks, 1, (0.0, Ky), Ky, angles, 0.1 * RAD, 8)
        at = dict(zip(angles, ref))
        lam_max = max(abs(v[0][2]) for v in ref)
        misses, worst, compared = [], {g: 0.0 for g in grids}, 0
        for side, i, angle in picks:
            (M, mob, lam, nu), (eM, emob, _, _) = at[angle]
            for g in grids:
                row = runs[g][i]
                if abs(float(row["gamma_%s_deg" % side]) - float(rows[i]["gamma_%s_deg" % side])) > 1e-9:
                    raise Failure("the grids' runs sample different hub angles")
                # The library's grid (model.md section 10): on the default 32 x 16 cells the
                # rolling pivot is 0.34-1.08 % under this reference (fertile loam, standard sandy
                # loam), 0.07-0.35 % on 128 x 64, 0.03-0.25 % on 256 x 128: it converges to the
                # reference, down to the floor of about 1e-3 that the fresh layers thinner than a
                # cell set (section 10's square-patch check). So 1.25 % on the default grid and
                # 0.4 % on 128 x 64, + the reference's estimated error, + the printed 6 decimals'
                # share of the angle (dM/dpsi 5e-7 deg ~ 1e-5 N m).
                grid_share = 1.25e-2 if g == "32x16" else 4e-3
                got = float(row["M_sh_%s_Nm" % side])
                tol = grid_share * abs(M) + eM + 1e-5
                worst[g] = max(worst[g], abs(got - M) / abs(M))
                compared += 2
                if not abs(got - M) <= tol:
                    misses.append("%s %s M_sh at %.3f deg (lambda %.3f): %.6f, reference %.6f (%+.3g %%, tolerance %.3g)"
                                  % (g, side, angle / RAD, lam, got, M, 100 * (got - M) / M, tol))
                # The capacity-weighted mobilised fraction: the same grid share, + 9 decimals.
                fraction = float(row["mobilised_%s" % side])
                if not abs(fraction - mob) <= grid_share * mob + emob + 5e-10:
                    misses.append("%s %s mobilised at %.3f deg: %.9f, reference %.9f"
                                  % (g, side, angle / RAD, fraction, mob))
        # On soil the patch blends toward the rear arc; on a rigid surface it stays static
        # (model.md section 10), which this case checks the free wheel's root with.
        if not (0.4 < lam_max < 1 if not s.rigid else lam_max == 0):
            raise Failure("the pivot's patch blend reaches %.3f" % lam_max)
        if misses:
            raise Failure("%d of %d off: %s" % (len(misses), compared, "; ".join(misses)))
        return "lambda up to %.2f; largest deviation %s" % (
            lam_max, ", ".join("%.2g %% (%s)" % (100 * worst[g], g) for g in grids))

    def check_roll_out(self, soil):
        """Starting at V with the hub angles held: the wheels roll out of their static patches."""
        ks = self.catalog("soils", soil)["shear_deformation_modulus_m"]
        tractor_json = self.catalog("tractors", TRACTOR)
        wheelbase, track = tractor_json["wheelbase_m"], tractor_json["front_track_m"]
        s, t = self.ref.soil(soil), self.ref.tractor(TRACTOR)
        k, _ = self.ref.contact(soil, TRACTOR, preset="extended", wheel="rolling")
        V, wheel_deg, duration = 1.0, 300.0, 0.2
        log = os.path.join(self.tmp, "roll-out.csv")
        with open(log, "w") as f:
            f.write("t_s,wheel_angle_deg,v_m_per_s\n0,%g,%g\n%g,%g,%g\n" % (wheel_deg, V, duration, wheel_deg, V))
        grids = ("32x16", "128x64", "256x128")
        runs = {g: run(self.bin, ["--soil", soil, "--model", "transient", "--maneuver", "file", "--input", log,
                                  "--sample-rate-hz", "200", "--transient-grid", g], self.tmp) for g in grids}
        rows = runs[grids[0]]
        gamma = {side: float(rows[0]["gamma_%s_deg" % side]) * RAD for side in "RL"}
        # model.md section 10: Omega = V tan(gamma_mean)/l; K at (l, +-t/2) (y to the right),
        # v_K = (V -+ Omega t/2, Omega l) in the vehicle frame, R(-gamma) v_K in the wheel's.
        omega_v = V * math.tan((gamma["R"] + gamma["L"]) / 2) / wheelbase
        picks = [i for i, r in enumerate(rows) if float(r["t_s"]) in (0.05, 0.1, 0.15, 0.2)]
        if len(picks) != 4:
            raise Failure("the run does not sample t = 0.05, 0.1, 0.15, 0.2 s")
        misses, compared, worst, lams = [], 0, {"default": 0.0, "extrapolated": 0.0}, []
        for side, sign in (("R", 1), ("L", -1)):
            vx, vy = V - sign * omega_v * track / 2, omega_v * wheelbase
            c, sn = math.cos(gamma[side]), math.sin(gamma[side])
            wx, wy = c * vx + sn * vy, -sn * vx + c * vy
            Ky = -sign * k.d
            # The soil turns about P0 = K + z x v_K/psi_dot in the wheel frame (psi_dot = Omega,
            # the hub held); the contact centre's forward speed v_K.x + psi_dot K_y per |psi_dot|.
            P0 = (-wy / omega_v, Ky + wx / omega_v)
            v_cx = (wx + omega_v * Ky) / abs(omega_v)
            angles = [float(rows[i]["t_s"]) * omega_v for i in picks]
            ref, patch = reference_with_error(s, t, k, ks, sign, P0, v_cx, angles, angles[-1] / 400, 8)
            for i, ((M, mob, lam, nu), (eM, emob, _, _)) in zip(picks, ref):
                lams.append(lam)
                got = {g: float(runs[g][i]["M_sh_%s_Nm" % side]) for g in grids}
                # Driving is the grid's hard case (model.md section 10: 1-3 % of the torque on the
                # default grid, first order where fresh soil enters in layers thinner than a cell):
                # measured here 0.1-3.6 % on 32 x 16, falling to 0.1-0.8 % on 256 x 128 at about
                # first order. So 4 % on the default grid, and the first-order extrapolate
                # 2 M(256 x 128) - M(128 x 64) within 0.5 % (measured 0.05-0.35 %); each + the
                # reference's estimated error + the printed 6 decimals.
                extrapolated = 2 * got["256x128"] - got["128x64"]
                for name, value, share in (("default", got["32x16"], 4e-2), ("extrapolated", extrapolated, 5e-3)):
                    compared += 1
                    worst[name] = max(worst[name], abs(value - M) / abs(M))
                    if not abs(value - M) <= share * abs(M) + eM + 3e-6:
                        misses.append("%s %s M_sh at t = %s s (lambda %.3f): %.6f, reference %.6f (%+.3g %%)"
                                      % (name, side, rows[i]["t_s"], lam, value, M, 100 * (value - M) / M))
        if not (min(lams) < 0.25 and 0.6 < max(lams) < 1):
            raise Failure("the roll-out's patch blend spans %.3f-%.3f: expected the transient range" % (min(lams), max(lams)))
        if misses:
            raise Failure("%d of %d off: %s" % (len(misses), compared, "; ".join(misses)))
        return "lambda %.2f-%.2f; largest deviation %.2g %% (default grid), %.2g %% (extrapolated)" % (
            min(lams), max(lams), 100 * worst["default"], 100 * worst["extrapolated"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        c = Checks(os.path.abspath(args.bin_dir), os.path.abspath(args.source_dir), tmp)
        return run_checks([
            ("roll out: fertile loam, 1 m/s from rest, hubs held", lambda: c.check_roll_out("fertile-loam")),
            ("standing pivot: fertile loam, rolling, 1-30 deg",
             lambda: c.check_standing_pivot("fertile-loam", ["32x16", "128x64"])),
            ("standing pivot: standard sandy loam, rolling, 1-30 deg",
             lambda: c.check_standing_pivot("standard-sandy-loam", ["32x16", "128x64"])),
            ("standing pivot: asphalt (the patch static), rolling, 1-30 deg",
             lambda: c.check_standing_pivot("asphalt", ["32x16", "128x64"])),
        ])


if __name__ == "__main__":
    sys.exit(main())
