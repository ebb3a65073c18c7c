#!/usr/bin/python3
"""dutycycle-gen --model transient at the chain level, against independent evaluations.

Usage: test_transient_chain.py --bin-dir DIR --source-dir SRC [--matrix]

Runs the real executable and holds its columns to evaluations that share no code with the
library (the Python reference of tests/reference for the contact, the linkage and the static
terms; the pivot integral below for the shear):

  pivot      A locked wheel pivoting at V = 0 about its kingpin's ground point K (model.md
             section 10): the soil element now at p has slipped along the circle about K through
             the angle it spent in contact, min(dpsi, alpha(p)), alpha(p) the angle back to where
             it entered the static patch; so M_sh = int tau rho (1 - e^{-rho min(dpsi, alpha)/K_s})
             dA over the tread area r dtheta dy, rho = |p - K|. Evaluated here by composite
             Gauss-Legendre (its own error estimated by halving the panels) for the catalog's K_s
             on a cohesive soil and on asphalt, both wheels, at hub-angle changes of 1 to 12 deg.
  hold       A short ramp then a hold: the held shear is the pivot integral at the whole ramp's
             angle (the field turns over each sample with the hub's secant rate).
  K_s -> 0   The same run with K_s = 1 nm: the extended locked preset's shear term at every row
             past the first degrees, mobilised fraction 1, and the whole row (M_R, M_L, force,
             delta p) the static reference's.
  assembly   M_R - cos(delta) M_sh_R is the static terms (bulldozing with the direction sign,
             the exact lift) for a locked pivot, and the force is the virtual work of M_R, M_L.
  K_s large  At the schema's largest K_s (1 m) the law is linear in j to O(j/K_s): the pivot
             integral's first-order term.
  V -> 0     A rolling pivot at V tends to the standing one as V -> 0, linearly, while the hub
             moves (a creeping wheel still takes in soil when the hub stops: model.md section 10).
  speed      The plateau of a headland turn falls as the speed grows (fresh soil per degree).
  lut-export The table of a rolling lock-to-lock is its two sweeps, branch by branch.
  --matrix   Instead: every manoeuvre at a forward and a reversing speed, both tractors, every
             surface, runs and gives finite numbers (a separate CTest entry, run in parallel).

Prints "ok NAME" or "FAIL NAME: reason" per check and "N passed, M failed"; exits 1 if anything
failed. About 3 s.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "reference"))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "support"))
import dutycycle  # noqa: E402
import kinematics  # noqa: E402
import terramechanics  # noqa: E402
from check_runner import Failure, run_checks  # noqa: E402
from model import Reference  # noqa: E402

RAD = math.pi / 180.0


def run(bin_dir, args, cwd):
    p = subprocess.run([os.path.join(bin_dir, "dutycycle-gen")] + args, cwd=cwd, capture_output=True,
                       text=True, env={"LC_ALL": "C", "PATH": "/usr/bin:/bin"})
    if p.returncode != 0 or p.stderr:
        raise Failure("dutycycle-gen %s: exit %d, %s" % (" ".join(args), p.returncode, p.stderr.strip()))
    lines = [l for l in p.stdout.splitlines() if not l.startswith("#")]
    header = lines[0].split(",")
    return [dict(zip(header, l.split(","))) for l in lines[1:]]


def soil_with_ks(source_dir, soil, ks, tmp):
    """A copy of a shipped soil with K_s replaced (the text edit keeps every other byte)."""
    path = os.path.join(source_dir, "soils", soil + ".json")
    text = open(path, encoding="utf-8").read()
    key = '"shear_deformation_modulus_m": '
    start = text.index(key) + len(key)
    end = text.index(",", start)
    out = os.path.join(tmp, "%s-ks-%g.json" % (soil, ks))
    with open(out, "w", encoding="utf-8") as f:
        f.write(text[:start] + repr(ks) + text[end:])
    return out


def catalog_ks(source_dir, soil):
    import json
    return json.load(open(os.path.join(source_dir, "soils", soil + ".json")))["shear_deformation_modulus_m"]


# --- the pivot integral ----------------------------------------------------------------------

def gauss_legendre(n):
    """Nodes and weights on [-1, 1] (Newton on P_n, to machine precision)."""
    nodes = []
    for i in range(1, n + 1):
        x = math.cos(math.pi * (i - 0.25) / (n + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for k in range(2, n + 1):
                p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
            dp = n * (x * p1 - p0) / (x * x - 1)
            dx = p1 / dp
            x -= dx
            if abs(dx) < 1e-16:
                break
        nodes.append((x, 2 / ((1 - x * x) * dp * dp)))
    return nodes


GL6 = gauss_legendre(6)


def composite(a, b, panels):
    h = (b - a) / panels
    return [(a + h * (i + 0.5) + h / 2 * x, h / 2 * w) for i in range(panels) for x, w in GL6]


def shear_limit(soil, k):
    """model.md section 6's tau(theta) on the static patch: min(mu sigma, c + sigma tan phi)."""
    cos_ts = math.cos(k.theta_s)

    def tau(t):
        s = k.C * max(math.cos(t) - cos_ts, 0.0) ** k.n
        return soil.mu * s if soil.rigid else min(soil.mu * s, soil.c + s * math.tan(soil.phi))
    kinks = []
    if not soil.rigid and soil.mu > math.tan(soil.phi):
        star = soil.c / (soil.mu - math.tan(soil.phi))
        if k.peak > star:  # sigma(theta*) = sigma*: cos theta* = cos theta_s + (sigma*/C)^(1/n)
            kinks.append(math.acos(cos_ts + (star / k.C) ** (1 / k.n)))
    return tau, kinks


def entry_angle(x, y, X, B, Ky):
    """The angle back along the circle about K = (0, Ky) to where the soil now at (x, y) entered
    the rectangle |x| <= X, |y| <= B (the first crossing of a side's line: the region is convex)."""
    vx, vy = x, y - Ky
    rho = math.hypot(vx, vy)
    phi0 = math.atan2(vy, vx)
    best = math.inf
    candidates = []
    for c in (X / rho, -X / rho):
        if abs(c) <= 1:
            a = math.acos(c)
            candidates += [a, -a]
    for s in ((B - Ky) / rho, (-B - Ky) / rho):
        if abs(s) <= 1:
            a = math.asin(s)
            candidates += [a, math.pi - a]
    for phi in candidates:
        alpha = (phi - phi0) % (2 * math.pi)
        if 1e-12 < alpha < best:
            best = alpha
    return best


def pivot_shear(soil, tractor, k, side, dpsi, ks, panels):
    """M_sh of a locked pivot through dpsi at V = 0 (see the module's docstring)."""
    return pivot_integrals(soil, tractor, k, side, dpsi, ks, panels)[0]


def pivot_integrals(soil, tractor, k, side, dpsi, ks, panels):
    """(M_sh, mobilised fraction int tau g dA / int tau dA) of a locked pivot through dpsi."""
    tau, kinks = shear_limit(soil, k)
    r, B, X, Ky = tractor.r, tractor.b / 2, tractor.r * math.sin(k.theta_s), -side * k.d
    edges = sorted({-k.theta_s, k.theta_s, *kinks, *[-t for t in kinks]})
    thetas = [q for a, b in zip(edges, edges[1:]) for q in composite(a, b, panels)]
    ys = composite(-B, B, panels)
    total = capacity = mobilised = 0.0
    for t, wt in thetas:
        x, tt = r * math.sin(t), tau(t) * r * wt
        for y, wy in ys:
            rho = math.hypot(x, y - Ky)
            slip = rho * min(abs(dpsi), entry_angle(x, y, X, B, Ky))
            g = 1.0 - math.exp(-slip / ks) if ks > 0 else 1.0
            total += tt * wy * rho * g
            capacity += tt * wy
            mobilised += tt * wy * g
    return math.copysign(total, dpsi), mobilised / capacity


def ks_zero_misses(case, rows, label):
    """The rows of a locked pivot at V = 0 with K_s = 1 nm against the extended locked preset
    (model.md section 10's limit): (misses, comparisons, worst relative shear deviation)."""
    k, t = case.contact, case.torques
    g0 = float(rows[0]["gamma_R_deg"])
    misses, compared, worst = [], 0, 0.0
    for row in rows:
        # Past the first degrees: before that the fresh soil entering the faces in thin
        # layers is not yet a small share (model.md section 10: "once past a few degrees").
        # At rest (u_dot = 0) the static preset's regularised sign gives no shear, while the
        # transient field holds its stress: the presets differ there by design.
        if abs(float(row["gamma_R_deg"]) - g0) < 3.0 or float(row["u_dot_m_per_s"]) == 0.0:
            continue
        u, u_dot = float(row["u_m"]), float(row["u_dot_m_per_s"])
        st = case.axle.state(u)
        for side in "RL":
            compared += 1
            got = float(row["M_sh_%s_Nm" % side])
            # 0.1 %: the default grid's lever quadrature against the exact shear term
            # (model.md section 10: 0.02-0.1 %, order 2).
            worst = max(worst, abs(got - t.shear) / t.shear)
            if not abs(got - t.shear) <= 1e-3 * t.shear:
                misses.append("M_sh_%s at t=%s: %s, extended locked %.6f" % (side, row["t_s"], got, t.shear))
            mob = float(row["mobilised_%s" % side])
            # 1e-8: every cell that has slipped is saturated (K_s = 1e-9 m against slips of
            # at least (d - b/2)*3 deg ~ 5 mm), but the fresh layer entering along a face
            # carries j from 0 over a width ~K_s: a share ~K_s/L of the patch.
            if not abs(mob - 1.0) <= 1e-8:
                misses.append("mobilised_%s at t=%s: %s, expected 1" % (side, row["t_s"], row["mobilised_%s" % side]))
        gd = {side: getattr(st, "dg%s_du" % side) * u_dot / RAD for side in "RL"}
        M = {}
        for side in "RL":
            gamma = getattr(st, "gamma_%s" % side)
            M[side], scale = terramechanics.hub_torque(t, k, "extended", gamma, gd[side], case.omega_eps)
            compared += 1
            got = float(row["M_%s_Nm" % side])
            # The shear's 0.1 % (above) times cos(delta), + 1e-6 printed.
            if not abs(got - M[side]) <= 1e-3 * t.shear + 1e-6:
                misses.append("M_%s at t=%s: %s, static reference %.6f" % (side, row["t_s"], got, M[side]))
        F = kinematics.actuator_force(st, M["R"], M["L"])
        compared += 1
        sF = 1e-3 * t.shear * (abs(st.dgR_du) + abs(st.dgL_du))
        if not abs(float(row["force_N"]) - F) <= sF + 1e-6:
            misses.append("force_N at t=%s: %s, static reference %.6f" % (row["t_s"], row["force_N"], F))
    return ["%s: %s" % (label, m) for m in misses], compared, worst


# --- the checks ------------------------------------------------------------------------------

class Checks:
    def __init__(self, bin_dir, source_dir, tmp):
        self.bin, self.src, self.tmp = bin_dir, source_dir, tmp
        self.ref = Reference(source_dir)

    def pivot_rows(self, soil_path, extra=()):
        return run(self.bin, ["--soil", soil_path, "--model", "transient", "--wheel", "locked",
                              "--sample-rate-hz", "200", *extra], self.tmp)

    def check_pivot(self, soil):
        """Catalog K_s: the chain's M_sh against the pivot integral."""
        ks = catalog_ks(self.src, soil)
        rows = self.pivot_rows(soil)
        s, t = self.ref.soil(soil), self.ref.tractor("t4-75-4rm")
        k, _ = self.ref.contact(soil, "t4-75-4rm", preset="extended", wheel="locked")
        g0 = {side: float(rows[0]["gamma_%s_deg" % side]) for side in "RL"}
        misses, compared, worst, worst_mob = [], 0, 0.0, 0.0
        for target in (1.0, 3.0, 6.0, 12.0):
            row = min(rows, key=lambda rw: abs(float(rw["gamma_R_deg"]) - g0["R"] - target))
            for side, sign in (("R", 1), ("L", -1)):
                dpsi = (float(row["gamma_%s_deg" % side]) - g0[side]) * RAD
                coarse = pivot_shear(s, t, k, sign, dpsi, ks, 12)
                fine, fraction = pivot_integrals(s, t, k, sign, dpsi, ks, 24)
                # The evaluation's own error: the kink of min(dpsi, alpha) cuts the panels, so
                # composite Gauss converges at second order; the halving's change bounds it.
                if abs(fine - coarse) > 2e-4 * abs(fine):
                    raise Failure("the pivot integral is not converged: %g against %g" % (coarse, fine))
                got = float(row["M_sh_%s_Nm" % side])
                # 0.5 %: model.md section 10's closed-form check of a square patch finds 0.1-0.5 %
                # at 1-10 deg on the default grid (the layers of fresh soil entering along the
                # faces, thinner than a cell, set a floor that does not shrink with the grid);
                # + 0.02 N m for the hub angle's 6 printed decimals (dM/dpsi dpsi).
                tol = 5e-3 * abs(fine) + 0.02
                compared += 1
                worst = max(worst, abs(got - fine) / abs(fine))
                # The mobilised fraction (capacity-weighted, model.md section 10) of each wheel:
                # the same 0.5 % of the grid, + the printed 9 decimals.
                mob = float(row["mobilised_%s" % side])
                worst_mob = max(worst_mob, abs(mob - fraction) / fraction)
                compared += 1
                if not abs(mob - fraction) <= 5e-3 * fraction + 5e-10:
                    misses.append("mobilised_%s at %.3f deg: %s, integral %.9f" % (side, dpsi / RAD, row["mobilised_%s" % side], fraction))
                if not abs(got - fine) <= tol:
                    misses.append("%s at %.3f deg: %s, integral %.6f (|diff| %.3g > %.3g)"
                                  % (side, dpsi / RAD, row["M_sh_%s_Nm" % side], fine, abs(got - fine), tol))
        if misses:
            raise Failure("%d of %d off: %s" % (len(misses), compared, "; ".join(misses)))
        return "largest deviation %.2g relative, of the mobilised fraction %.2g" % (worst, worst_mob)

    def check_hold(self, soil):
        """A short ramp then a hold, locked, V = 0: the field turned through the whole ramp, its
        last sample included (the hub's secant rate over a sample, model.md section 10)."""
        ks = catalog_ks(self.src, soil)
        rows = run(self.bin, ["--soil", soil, "--model", "transient", "--wheel", "locked", "--maneuver", "ramp-hold",
                              "--target-deg", "30", "--hold-s", "0.05", "--sample-rate-hz", "200"], self.tmp)
        s, t = self.ref.soil(soil), self.ref.tractor("t4-75-4rm")
        k, _ = self.ref.contact(soil, "t4-75-4rm", preset="extended", wheel="locked")
        held = [r for r in rows if float(r["u_dot_m_per_s"]) == 0.0 and float(r["t_s"]) > 0]
        if len(held) < 5:
            raise Failure("only %d held rows" % len(held))
        for side, sign in (("R", 1), ("L", -1)):
            dpsi = (float(held[0]["gamma_%s_deg" % side]) - float(rows[0]["gamma_%s_deg" % side])) * RAD
            expected = pivot_shear(s, t, k, sign, dpsi, ks, 24)
            for r in held:
                # 0.5 % as the pivot check; a lost last increment (0.04 of the 1.3 deg ramp)
                # would be several times that in the build-up.
                got = float(r["M_sh_%s_Nm" % side])
                if not abs(got - expected) <= 5e-3 * abs(expected) + 0.02:
                    raise Failure("M_sh_%s held at %.3f deg, t = %s: %s, pivot integral %.6f"
                                  % (side, dpsi / RAD, r["t_s"], got, expected))
        return "held %.3f deg" % (dpsi / RAD)

    def check_ks_to_zero(self, soil):
        """K_s = 1 nm: extended locked's shear and whole row; every cell fully mobilised."""
        rows = self.pivot_rows(soil_with_ks(self.src, soil, 1e-9, self.tmp))
        case = self.ref.duty_case(soil, "t4-75-4rm", preset="extended", wheel="locked")
        misses, compared, worst = ks_zero_misses(case, rows, soil)
        if compared < 100:
            raise Failure("only %d comparisons" % compared)
        if misses:
            raise Failure("%d of %d off: %s" % (len(misses), compared, "; ".join(misses[:6])))
        return "shear within %.2g relative of extended locked's" % worst

    def check_assembly(self, soil):
        """Catalog K_s, locked pivot: M_R = cos(delta) M_sh_R + the static non-shear terms."""
        rows = self.pivot_rows(soil)
        case = self.ref.duty_case(soil, "t4-75-4rm", preset="extended", wheel="locked")
        k, t = case.contact, case.torques
        no_shear = terramechanics.Torques(shear=0.0, bulldozing=t.bulldozing, rolling=t.rolling,
                                          rolling_resistance=t.rolling_resistance,
                                          lift_amplitude=t.lift_amplitude, lift_law=t.lift_law)
        misses, compared = [], 0
        for row in rows[1:]:
            # A sample at rest reports u_dot = 0, but its field advanced over the sample at the
            # hubs' secant rate (model.md section 10), which also signs the bulldozing.
            if float(row["u_dot_m_per_s"]) == 0.0:
                continue
            st = case.axle.state(float(row["u_m"]))
            u_dot = float(row["u_dot_m_per_s"])
            M = {}
            for side in "RL":
                gamma = getattr(st, "gamma_%s" % side)
                gd = getattr(st, "dg%s_du" % side) * u_dot / RAD
                rest, scale = terramechanics.hub_torque(no_shear, k, "extended", gamma, gd, case.omega_eps)
                M[side] = float(row["M_%s_Nm" % side])
                expected = math.cos(k.delta) * float(row["M_sh_%s_Nm" % side]) + rest
                compared += 1
                # 1e-10 of the terms (the reference's contact accuracy) + the half units of the
                # printed M and M_sh (0.5e-6 each) and the rounding of the printed u_dot.
                if not abs(M[side] - expected) <= 1e-10 * scale + 2e-6:
                    misses.append("M_%s at t=%s: %s, cos(delta) M_sh + static %.6f" % (side, row["t_s"], M[side], expected))
            F = kinematics.actuator_force(st, M["R"], M["L"])
            compared += 1
            # The printed M's half units through dgamma/du, the force's own, and the printed u's
            # half unit (5e-10 m) through d2gamma/du2 (central differences of the reference).
            h = 1e-6
            up, down = case.axle.state(st.u + h), case.axle.state(st.u - h)
            d2R, d2L = (up.dgR_du - down.dgR_du) / (2 * h), (up.dgL_du - down.dgL_du) / (2 * h)
            tol_F = (0.5e-6 * (abs(st.dgR_du) + abs(st.dgL_du)) + 0.5e-6
                     + 5e-10 * (abs(M["R"] * d2R) + abs(M["L"] * d2L)))
            if not abs(float(row["force_N"]) - F) <= tol_F:
                misses.append("force_N at t=%s: %s, virtual work %.6f" % (row["t_s"], row["force_N"], F))
        if misses:
            raise Failure("%d of %d off: %s" % (len(misses), compared, "; ".join(misses[:6])))

    def check_large_ks(self, soil):
        """K_s = 1 m: M_sh = (first-order pivot integral) * (1 + O(j/K_s))."""
        rows = self.pivot_rows(soil_with_ks(self.src, soil, 1.0, self.tmp))
        s, t = self.ref.soil(soil), self.ref.tractor("t4-75-4rm")
        k, _ = self.ref.contact(soil, "t4-75-4rm", preset="extended", wheel="locked")
        g0 = float(rows[0]["gamma_R_deg"])
        for target in (2.0, 5.0):
            row = min(rows, key=lambda rw: abs(float(rw["gamma_R_deg"]) - g0 - target))
            dpsi = (float(row["gamma_R_deg"]) - g0) * RAD
            full = pivot_shear(s, t, k, 1, dpsi, 1.0, 12)
            # The linear law, g = rho*min(dpsi, alpha)/K_s: the exponential's first term.
            linear = pivot_shear(s, t, k, 1, dpsi, 1e12, 12) * 1e12
            got = float(row["M_sh_R_Nm"])
            j_max = dpsi * (k.d + t.b / 2)
            # The evaluation itself: 1 - e^{-q} lies between q - q^2/2 and q.
            if not (linear > full and linear - full <= j_max / 2 * linear):
                raise Failure("the evaluation: linear %g against full %g" % (linear, full))
            # The chain against the linear law: the grid's 0.5 % (as the pivot check) plus the
            # second-order term, at most j_max/(2 K_s) of it.
            if not abs(got - linear) <= (5e-3 + j_max / 2) * linear:
                raise Failure("M_sh_R at %.2f deg: %s, linear law %.6f (tolerance %.3g relative)"
                              % (dpsi / RAD, got, linear, 5e-3 + j_max / 2))

    def check_speed_to_zero(self):
        """Rolling pivot while steering: max |M(V) - M(0)| shrinks linearly with V."""
        def torques(v):
            # On asphalt: on soil the sinkage field's sub-steps (one per 5 mm the tread moves) change
            # in number with V, a step in M(V) that is not linear at 1e-5 m/s (measured 0.11 N m).
            rows = run(self.bin, ["--soil", "asphalt", "--model", "transient", "--maneuver", "ramp-hold",
                                  "--target-deg", "360", "--hold-s", "0", "--sample-rate-hz", "200",
                                  "--speed-m-per-s", repr(v)], self.tmp)
            return [(float(r["M_R_Nm"]), float(r["M_L_Nm"])) for r in rows if float(r["u_dot_m_per_s"]) != 0]
        base = torques(0.0)
        diffs = []
        # Speeds well below omega_eps * d (0.5 deg/s x 0.28 m = 2.4 mm/s), the scale of the
        # regularised rolling-resistance sign: beyond it M(V) is not linear.
        for v in (1e-5, 1e-4):
            m = torques(v)
            diffs.append(max(max(abs(a[0] - b[0]), abs(a[1] - b[1])) for a, b in zip(m, base)))
        scale = max(max(abs(a), abs(b)) for a, b in base)
        # Linear in V: a tenth of the speed, a tenth of the change (within 30 %: the printed
        # 1e-6 N m and the second-order term), and small at 0.1 mm/s.
        ratio = diffs[1] / diffs[0]
        note = "max |M(V) - M(0)| %.3g and %.3g N m at 1e-5 and 1e-4 m/s" % tuple(diffs)
        if not (7 < ratio < 13 and diffs[1] < 1e-3 * scale):
            raise Failure("max |M(V) - M(0)| = %.4g at 0.01 mm/s, %.4g at 0.1 mm/s (ratio %.3g, scale %.4g N m)"
                          % (diffs[0], diffs[1], ratio, scale))
        return note

    def check_speed_trend(self):
        """Headland turns: the torque at the end of the ramp falls as the speed grows."""
        ends = []
        for v in (0.0, 0.5, 1.0, 2.0, 3.0):
            rows = run(self.bin, ["--soil", "fertile-loam", "--model", "transient", "--maneuver", "headland",
                                  "--hold-s", "0.5", "--sample-rate-hz", "200", "--speed-m-per-s", repr(v)],
                       self.tmp)
            at_lock = [r for r in rows if float(r["u_dot_m_per_s"]) > 0][-1]
            ends.append(float(at_lock["M_sh_R_Nm"]) + float(at_lock["M_sh_L_Nm"]))
        if not all(a > b for a, b in zip(ends, ends[1:])):
            raise Failure("shear at the lock, 0-3 m/s: %s does not fall" % ends)
        return "M_sh_R + M_sh_L at the lock, 0/0.5/1/2/3 m/s: " + ", ".join("%.1f" % e for e in ends)

    def check_lut_export(self):
        """lut-export on a rolling lock-to-lock: each branch's table is the duty cycle's sweep."""
        dc = os.path.join(self.tmp, "l2l.csv")
        p = subprocess.run([os.path.join(self.bin, "dutycycle-gen"), "--soil", "fertile-loam", "--model",
                            "transient", "--maneuver", "lock-to-lock", "--return", "--speed-m-per-s", "2",
                            "--sample-rate-hz", "200", "-o", dc], capture_output=True, text=True,
                           env={"LC_ALL": "C"})
        if p.returncode != 0:
            raise Failure("dutycycle-gen: %s" % p.stderr.strip())
        table = os.path.join(self.tmp, "l2l.tsv")
        p = subprocess.run([os.path.join(self.bin, "lut-export"), "-o", table], stdin=open(dc), capture_output=True,
                           text=True, env={"LC_ALL": "C"})
        if p.returncode != 0:
            raise Failure("lut-export: exit %d, %s" % (p.returncode, p.stderr.strip()))
        import json
        sidecar = json.load(open(table + ".json"))
        maneuver = sidecar["provenance"]["parameters"]["duty_cycle"]["maneuver"]
        if maneuver.get("speed_m_per_s") != 2.0 or "transient" not in sidecar["provenance"]["parameters"]["duty_cycle"]:
            raise Failure("the sidecar does not carry the speed and the transient preset: %s" % maneuver)
        rows = [l.split(",") for l in open(dc) if not l.startswith("#")]
        header, rows = rows[0], rows[1:]
        iu, iud, iF = header.index("u_m"), header.index("u_dot_m_per_s"), header.index("force_N")
        branches = {+1: [], -1: []}
        for r in rows:
            if float(r[iud]) != 0:
                branches[1 if float(r[iud]) > 0 else -1].append((float(r[iu]) * 1e3, float(r[iF])))
        for b in branches.values():
            b.sort()
        lines = [l.rstrip("\n").split("\t") for l in open(table)]
        names, points = lines[0], lines[1:]
        compared = 0
        for pt in points:
            u = float(pt[0])
            for sign, column in ((1, "force_pos_N"), (-1, "force_neg_N")):
                b = branches[sign]
                if not b[0][0] <= u <= b[-1][0]:
                    continue
                i = next(k for k in range(1, len(b)) if b[k][0] >= u)
                (u0, f0), (u1, f1) = b[i - 1], b[i]
                force = sign * (f0 + (f1 - f0) * (u - u0) / (u1 - u0) if u1 > u0 else f0)
                compared += 1
                # The table's 3 printed decimals and the duty cycle's printed u (1e-6 mm) through
                # dF/du, at most ~1e3 N/mm here.
                if not abs(float(pt[names.index(column)]) - max(0.0, force)) <= 5e-4 + 1e-3:
                    raise Failure("%s at u = %s mm: %s, the duty cycle's branch %.4f"
                                  % (column, pt[0], pt[names.index(column)], force))
        if compared < len(points):
            raise Failure("only %d of %d table points compared" % (compared, 2 * len(points)))
        return "%d points, max grid error %.3g N" % (len(points), sidecar["grid"]["max_error_N"])

    def row_identities(self, case, row):
        """What holds on every row whatever the speed and the field (model.md sections 3-4, 7,
        10): the hubs and their rates are the linkage's at the printed u and u_dot, the force is
        the virtual work of the printed M_R, M_L, the load generator's columns follow from the
        force, the mobilised fractions are fractions. Returns the misses."""
        misses = []
        u, u_dot = float(row["u_m"]), float(row["u_dot_m_per_s"])
        st = case.axle.state(u)
        # The printed u's half unit (5e-10 m) through dgamma/du (< 20 rad/m) is 6e-7 deg, + the
        # 6 printed decimals; the reference's own angles are exact to 1e-12.
        for side in "RL":
            gamma, dg = getattr(st, "gamma_%s" % side), getattr(st, "dg%s_du" % side)
            if not abs(float(row["gamma_%s_deg" % side]) - math.degrees(gamma)) <= 1.5e-6:
                misses.append("gamma_%s_deg %s, linkage %.7f" % (side, row["gamma_%s_deg" % side], math.degrees(gamma)))
            rate = math.degrees(dg * u_dot)
            if not abs(float(row["gamma_dot_%s_deg_per_s" % side]) - rate) <= 1e-6 * abs(rate) + 1e-6:
                misses.append("gamma_dot_%s %s, linkage %.7f" % (side, row["gamma_dot_%s_deg_per_s" % side], rate))
            mob = float(row["mobilised_%s" % side])
            if not 0.0 <= mob <= 1.0:
                misses.append("mobilised_%s = %s, not a fraction" % (side, row["mobilised_%s" % side]))
        M_R, M_L = float(row["M_R_Nm"]), float(row["M_L_Nm"])
        F = kinematics.actuator_force(st, M_R, M_L)
        # The printed M's half units through dgamma/du, the printed u's through dM/du (the hub
        # torques' rate along u is below 1e5 N m/m here: 5e-10 m of it is 5e-5 N m) and
        # d2gamma/du2, and the force's own half unit.
        h = 1e-6
        up, down = case.axle.state(u + h), case.axle.state(u - h)
        d2R, d2L = (up.dgR_du - down.dgR_du) / (2 * h), (up.dgL_du - down.dgL_du) / (2 * h)
        tol_F = ((0.5e-6 + 5e-5) * (abs(st.dgR_du) + abs(st.dgL_du)) + 0.5e-6
                 + 5e-10 * (abs(M_R * d2R) + abs(M_L * d2L)))
        force = float(row["force_N"])
        if not abs(force - F) <= tol_F:
            misses.append("force_N %s, virtual work %.6f" % (row["force_N"], F))
        # At a turning point the tool's u_dot can be a few ulps from zero and print as 0: its
        # valve then names the sign.
        sign_rate = u_dot if u_dot != 0 else {"A": 1e-300, "B": -1e-300}.get(row["valve"], 0.0)
        valve, bar, passive, limited = dutycycle.load_generator(case.bench, sign_rate, force)
        if (row["valve"], int(row["passive_limited"]), int(row["bench_limited"])) != (valve, passive, limited) or \
                not abs(float(row["delta_p_bar"]) - bar) <= 1e-6 * bar + 1e-6:
            misses.append("load generator %s/%s/%s/%s, expected %s/%.6f/%d/%d"
                          % (row["valve"], row["delta_p_bar"], row["passive_limited"], row["bench_limited"],
                             valve, bar, passive, limited))
        return misses

    def check_matrix(self):
        """Every manoeuvre at a forward and a reversing speed, both tractors, every surface:
        exit 0, no stderr, every number finite, every row of the transient columns, and on every
        row the identities of row_identities. Then the limits: each tractor and surface once at
        V = 0 with K_s = 1 nm and a locked wheel, every row of the first monotone leg past its
        first degrees (as check_ks_to_zero) the extended locked preset's row."""
        log = os.path.join(self.tmp, "log.csv")
        with open(log, "w") as f:
            f.write("t_s,wheel_angle_deg\n0,0\n1,300\n2,-200\n3,0\n")
        maneuvers = ["lock-to-lock", "sine", "ramp-hold", "headland", "file"]
        runs = rows_checked = limit_rows = 0
        misses = []
        for i, (tractor, soil) in enumerate((t, s) for t in ("t4-75-4rm", "t6-180")
                                            for s in ("asphalt", "fertile-loam", "moist-heavy-clay",
                                                      "standard-sandy-loam")):
            case = self.ref.duty_case(soil, tractor, preset="extended", wheel="locked")
            for k, v in enumerate(("-2", "3")):
                m = maneuvers[(2 * i + k) % len(maneuvers)]
                log_option = ["--input", log] if m == "file" else []  # the others take no --input
                rows = run(self.bin, ["--tractor", tractor, "--soil", soil, "--model", "transient", "--maneuver", m]
                           + log_option + ["--speed-m-per-s", v, "--sample-rate-hz", "50"], self.tmp)
                runs += 1
                for r in rows:
                    if len(r) != 21 or r["v_m_per_s"] != "%.6f" % float(v):
                        raise Failure("%s %s %s at %s m/s: row %r" % (tractor, soil, m, v, r))
                    for key, value in r.items():
                        if key != "valve" and not math.isfinite(float(value)):
                            raise Failure("%s %s %s at %s m/s: %s = %s" % (tractor, soil, m, v, key, value))
                    rows_checked += 1
                    misses += ["%s %s %s %s m/s t=%s: %s" % (tractor, soil, m, v, r["t_s"], x)
                               for x in self.row_identities(case, r)]
            # The limit K_s -> 0 at V = 0, locked: the manoeuvre's first monotone leg. On the rigid
            # surface only: on soil the wheel digs in as it pivots, so extended locked's static
            # patch is the limit at the first sample only (model.md §14; tested in
            # tests/terramechanics/test_transient_shear.cpp).
            if soil != "asphalt":
                continue
            m = maneuvers[i % len(maneuvers)]
            rows = run(self.bin, ["--tractor", tractor, "--soil", soil_with_ks(self.src, soil, 1e-9, self.tmp),
                                  "--model", "transient", "--wheel", "locked", "--maneuver", m,
                                  "--sample-rate-hz", "50"] + (["--input", log] if m == "file" else []), self.tmp)
            runs += 1
            leg, direction = [], 0
            for r in rows:
                u_dot = float(r["u_dot_m_per_s"])
                if direction == 0 and u_dot != 0:
                    direction = 1 if u_dot > 0 else -1
                if direction and u_dot * direction < 0:
                    break
                # Where a hub turns slower than 8 omega_eps the static preset's regularised
                # sign tanh(gamma_dot/omega_eps) is more than 1e-6 below 1 (the sine's ends),
                # while the field's stress keeps its direction: the presets differ by design.
                if all(abs(float(r["gamma_dot_%s_deg_per_s" % side])) >= 8 * case.omega_eps for side in "RL"):
                    leg.append(r)
            found, count, _ = ks_zero_misses(case, leg, "%s %s %s" % (tractor, soil, m))
            misses += found
            limit_rows += count
            if count < 10:
                misses.append("%s %s %s: only %d rows in the limit's leg" % (tractor, soil, m, count))
        if misses:
            raise Failure("%d misses: %s" % (len(misses), "; ".join(misses[:6])))
        return "%d runs, every manoeuvre; the identities on %d rows, %d comparisons with the K_s -> 0 limit" % (
            runs, rows_checked, limit_rows)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--matrix", action="store_true", help="only the tractor x surface x manoeuvre matrix")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        c = Checks(os.path.abspath(args.bin_dir), os.path.abspath(args.source_dir), tmp)
        # The references below are §5's static patch, which on soil the transient preset now
        # leaves as the wheel digs in and ruts (model.md §14): they hold on the rigid surface,
        # whose patch stays static; the soils' limits are tests/terramechanics/test_transient_shear.cpp's
        # (first sample) and the Lagrangian reference's (tests/cli/test_transient_rolling.py).
        checks = [
            ("pivot: asphalt, catalog K_s, against the pivot integral", lambda: c.check_pivot("asphalt")),
            ("hold: a ramp's last sample turns the field too (asphalt)", lambda: c.check_hold("asphalt")),
            ("K_s -> 0: asphalt, extended locked's shear and rows", lambda: c.check_ks_to_zero("asphalt")),
            ("assembly: asphalt, M = cos(delta) M_sh + static terms", lambda: c.check_assembly("asphalt")),
            ("K_s = 1 m: asphalt, the linear law to O(j/K_s)", lambda: c.check_large_ks("asphalt")),
            ("V -> 0: a rolling pivot tends to the standing one, linearly", c.check_speed_to_zero),
            ("speed: the headland's shear at the lock falls from 0 to 3 m/s", c.check_speed_trend),
            ("lut-export: a lock-to-lock at 2 m/s, each branch's table is the sweep", c.check_lut_export),
        ]
        matrix = [("every manoeuvre at -2 and 3 m/s, both tractors, every surface", c.check_matrix)]
        return run_checks(matrix if args.matrix else checks)


if __name__ == "__main__":
    sys.exit(main())
