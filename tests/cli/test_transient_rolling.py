#!/usr/bin/python3
"""The transient preset on soil that remembers (model.md sections 10 and 14) against the
Lagrangian reference tests/reference/transient_lagrangian.py, and that reference's own limits.

Usage: test_transient_rolling.py --bin-dir DIR --source-dir SRC [--reference-only]
       test_transient_rolling.py --bin-dir DIR --source-dir SRC --report CASE:SOIL... [--grids 32x16,128x64]

The reference follows soil points fixed on the ground (each with its own sinkage history and its
own slip path) under the rigid tread, solves the vertical balance and the free wheel's roll rate
every sub-step by root finders, and shares no code or numerical method with the library's grids
(lib/src/terramechanics/transient/, transient_shear.cpp). Its own error is estimated every run by
a second evaluation at twice the lattice spacing (and twice the sub-step), and enters each
tolerance; the library's share of each tolerance is its grid's, measured (see the checks).

The reference's own checks (no tool involved):
  first sample      the balance in section 5's pit at rest gives section 5's sinkage;
  pivot figures     T6.180, 27.8 kN, pivot about the contact centre to 30 deg: model.md section 14's
                    published sinkages (loam 4.45 -> 5.34 cm, clay 10.9 -> 14.7 cm), and its M_sh
                    at 1, 5, 30 deg against the soil's entry angles on its own capacities
                    (tests/reference/pivot_entry.py: the slip's transport, grid-free);
  K_s -> 0          a locked pivot about K and a free pivot about the centre, a hundredth of a degree
                    in: the extended preset's shear terms (section 6), from section 5's patch;
  straight roll     the steady rolling resistance against Bekker's closed form at the same sinkage
                    less the elastic rebound (section 14), and no roll-back of the shear;
  mirror            a left turn of the left wheel mirrors a right turn of the right one;
  static patch      on asphalt, against the second reference tests/reference/
                    entry_angle_lagrangian.py (closed-form entry angles, no lattice).

dutycycle-gen --model transient against it (both wheels, T4.75.4RM; CASES below): a free wheel
pivoting about its kingpin at V = 0, the pivot about the contact centre (a tractor copy with
e = 0, delta = 0), a roll out of the pit at 1 m/s with the hubs held, a lock-to-lock at 2 m/s; on
fertile loam, moist heavy clay and asphalt: the shear's moment M_sh, the mobilised fraction, the
hub torque M, and where the CSV has them the sinkage s and the moments M_roll, M_bu.

Prints "ok NAME" or "FAIL NAME: reason" per check and "N passed, M failed"; exits 1 if anything
failed.
"""
import argparse
import json
import math
import os
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "reference"))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "support"))
import entry_angle_lagrangian as entry_angle  # noqa: E402
import pivot_entry  # noqa: E402
import transient_lagrangian as lagrangian  # noqa: E402
from check_runner import Failure, run_checks  # noqa: E402
from model import Reference  # noqa: E402
from test_transient_chain import run, soil_with_ks  # noqa: E402  (dutycycle-gen's rows, as the chain test reads them)

RAD = math.pi / 180.0
TRACTOR = "t4-75-4rm"
# K_e, the elastic unloading modulus (model.md section 14: SCM's default order, the catalog's
# representative value for both agricultural soils).
K_E = 2e8
H = 0.005  # the reference's lattice spacing, m (the library's memory cells are 2 cm)


def with_error(make, samples, h=H):
    """The reference's samples at spacing h and its error, estimated as the change at 2h (first
    order where an edge crosses the lattice: the change is then the finer run's error; measured
    at h = 10, 5, 2.5 mm on every case here, the change from 5 to 2.5 mm is below the change from
    10 to 5 mm but for one sample, see check_case)."""
    fine = make(h).run(samples)
    coarse = make(2 * h).run(samples)
    return fine, coarse


class Checks:
    def __init__(self, bin_dir, source_dir, tmp):
        self.bin, self.src, self.tmp = bin_dir, source_dir, tmp
        self.ref = Reference(source_dir)

    def wheel(self, soil, tractor, fraction=None, wheel_load=None, ks=0.015, **kw):
        s, t = self.ref.soil(soil), self.ref.tractor(tractor)
        k, _ = self.ref.contact(soil, tractor, preset="extended", wheel="rolling", fraction=fraction,
                                wheel_load=wheel_load)
        return lagrangian.wheel_from_contact(s, t, k, K_s=ks, K_e=K_E, **kw), k

    # -- the reference's own checks ------------------------------------------------------------
    def check_first_sample(self):
        """The balance in section 5's pit, at rest: section 5's sinkage."""
        notes = []
        for soil in ("fertile-loam", "moist-heavy-clay", "standard-sandy-loam"):
            for tractor, load in ((TRACTOR, None), ("t6-180", 27755.0)):
                w, k = self.wheel(soil, tractor, wheel_load=load)
                motion = lagrangian.ChainMotion([0.0], [0.0], [0.0], 0.0, 2.0, 1.5, 1, w.d)
                fine = lagrangian.Lagrangian(w, motion, H).start()
                coarse = lagrangian.Lagrangian(w, motion, 2 * H).start()
                err = abs(fine.s / k.zs - 1)
                # The pit's z_p is the tread's own profile, so at rest every pressed cell's stress
                # is section 5's k z^n exactly in closed form; what is left is the cells across the
                # pit's rim and sides (first order in h): within the change at 2h, + 1e-5 of the
                # balance's root (brentq to 1e-13) and the lattice's offset against the rim.
                tol = abs(coarse.s / k.zs - 1) + 1e-5
                if not err <= tol or abs(fine.W / w.W - 1) > 1e-9:
                    raise Failure("%s, %s: s %.7f m against section 5's %.7f (%.2g, tolerance %.2g), load %.6f N"
                                  % (soil, tractor, fine.s, k.zs, err, tol, fine.W))
                notes.append("%.1g" % err)
        return "relative to section 5: " + ", ".join(notes)

    def check_pivot_figures(self):
        """model.md section 14: the T6.180 wheel under 27.8 kN pivoting about its contact centre at
        5 deg/s digs in from 4.45 to 5.34 cm (fertile loam), from 10.9 to 14.7 cm (moist heavy clay)."""
        notes = []
        for soil, start, end, digits in (("fertile-loam", 4.45, 5.34, 0.005), ("moist-heavy-clay", 10.9, 14.7, 0.05)):
            t = np.linspace(0.0, 6.0, 31)
            g = 5 * RAD * t

            def make(h):
                w, _ = self.wheel(soil, "t6-180", wheel_load=27755.0, d=0.0)
                return lagrangian.Lagrangian(w, lagrangian.ChainMotion(t, g, g, 0.0, 2.64, 1.85, 1, 0.0), h)

            lag = make(H)
            fine, coarse = lag.run([0, 1, 5, 30]), make(2 * H).run([0, 1, 5, 30])
            notes.append("%s M_sh against the entry angles %s" % (soil, self.entry_angles(lag, g, fine, coarse)))
            fine, coarse = [fine[0], fine[3]], [coarse[0], coarse[3]]
            for got, err, figure in ((fine[0].s, abs(fine[0].s - coarse[0].s), start),
                                     (fine[1].s, abs(fine[1].s - coarse[1].s), end)):
                # The published figures are the library's, to 3 digits (half a unit of the last
                # digit), and the library is within 0.26 % (loam) and 0.53 % (clay) of the
                # long-double reference of tests/terramechanics/sinkage_reference.hpp (model.md
                # section 14): so 0.6 % + the rounding + this reference's estimated error. (Measured
                # here: loam 5.335, clay 14.63 cm; sinkage_reference.hpp itself gives 5.3405 and
                # 14.677 cm at 5 mm, 14.647 cm at 2.5 mm: it converges toward this one from above.)
                tol = 6e-3 * figure + digits + 100 * err
                if not abs(100 * got - figure) <= tol:
                    raise Failure("%s: s %.4f cm against the published %.2f cm (tolerance %.3f cm)"
                                  % (soil, 100 * got, figure, tol))
            if not fine[1].s > 1.15 * fine[0].s:
                raise Failure("%s: no progressive sinkage (%.4f -> %.4f m)" % (soil, fine[0].s, fine[1].s))
            notes.append("%s %.3f -> %.3f cm" % (soil, 100 * fine[0].s, 100 * fine[1].s))
        return "; ".join(notes)

    def entry_angles(self, lag, g, fine, coarse):
        """The pivot about C's M_sh at 1, 5 and 30 deg against tests/reference/pivot_entry.py: the
        slip rho (psi - psi_e) of each point since it entered the stretch |x| <= sqrt(s (2 r - s)),
        |y| <= b/2 (model.md section 14's rule), from this run's s history, on this run's own
        capacities: a check of the reference's transport of the slip alone (its fresh layers, its
        partial cells, the contact's growth as the wheel digs in), whatever its stresses."""
        w = lag.w
        history = np.array(lag.history)
        yaw = np.interp(history[:, 0], lag.m.t, g)
        reach = np.sqrt(history[:, 1] * (2 * w.r - history[:, 1]))
        reach[0] = w.xs  # at rest the stretch is section 5's pit
        notes = []
        for sample, f, c in zip((1, 5, 30), fine[1:], coarse[1:]):
            X, Y, T = f.cells
            exact = pivot_entry.entry_moment(X, Y, T, lag.h, w.b, w.K_s, g[sample], yaw, reach, sub=4,
                                             step=0.25 * RAD)
            # The reference's error: its change at 2h, at least 1e-3 of it (first order where the
            # fresh layers cross its lattice and not monotone: measured 1e-3-1.9e-3 from the entry
            # angles at h = 5 mm, changes at 2h of 1e-4-1.6e-3); the quadrature's own, its points
            # at a quarter of the lattice's cells against an eighth: 4e-4 (5e-4).
            tol = max(abs(f.M_sh - c.M_sh), 1e-3 * abs(exact)) + 5e-4 * abs(exact)
            if not abs(f.M_sh - exact) <= tol:
                raise Failure("pivot about C at %d deg: M_sh %.6g N m against the entry angles' %.6g (tolerance %.3g)"
                              % (sample, f.M_sh, exact, tol))
            notes.append("%+.1g" % (f.M_sh / exact - 1))
        return "/".join(notes)

    def check_shear_limits(self):
        """K_s -> 0, 0.01 deg into a standing pivot from the pit: the extended preset's shear terms
        (model.md section 6): locked about K, sum tau sqrt(x^2 + (y + d)^2) dA; free about the contact
        centre (d = 0), sum tau sqrt(x^2 + y^2) dA (the wheel does not roll, by symmetry)."""
        notes = []
        for soil in ("fertile-loam", "moist-heavy-clay", "asphalt"):
            s, t = self.ref.soil(soil), self.ref.tractor(TRACTOR)
            for locked in (True, False):
                k, tq = self.ref.contact(soil, TRACTOR, preset="extended", wheel="locked" if locked else "rolling")
                time = np.array([0.0, 0.002])
                g = 5 * RAD * time

                def make(h):
                    w = lagrangian.wheel_from_contact(s, t, k, K_s=1e-9, K_e=K_E, locked=locked,
                                                      d=None if locked else 0.0)
                    return lagrangian.Lagrangian(w, lagrangian.ChainMotion(time, g, g, 0.0, 2.1, 1.45, 1, w.d), h)

                fine, coarse = with_error(make, [1])
                got, err = fine[0].M_sh, abs(fine[0].M_sh - coarse[0].M_sh)
                # The lever's quadrature over the soil points (first order at the patch's edges:
                # within the change at 2h, measured 1e-4 to 3e-4 at h = 5 mm) + the progressive
                # sinkage of the first 0.01 deg (s moves by 6e-4 of zs; the shear with it): 5e-4.
                tol = err + 5e-4 * abs(tq.shear)
                if not abs(got - tq.shear) <= tol:
                    raise Failure("%s %s: M_sh %.4f N m against the extended preset's %.4f (tolerance %.3g)"
                                  % (soil, "locked" if locked else "free", got, tq.shear, tol))
                notes.append("%.1g" % (got / tq.shear - 1))
        return "relative: " + ", ".join(notes)

    def check_straight_roll(self):
        """A straight roll at 1 m/s from the pit: the rolling resistance builds up from zero to
        Bekker's b k s^(n+1)/(n+1) at the same sinkage less the elastic rebound b (k s^n)^2/(2 K_e)
        (model.md section 14: the virgin front arc and the elastic zone behind the axle)."""
        notes = []
        # (not the clay: with n = 0.11 it keeps deepening for metres toward its one-sided arc, model.md
        # section 14, and while it sinks its rut is not flat behind the axle)
        for soil in ("fertile-loam", "standard-sandy-loam"):
            t = np.linspace(0.0, 0.8, 17)

            def make(h):
                w, _ = self.wheel(soil, TRACTOR)
                return lagrangian.Lagrangian(w, lagrangian.ChainMotion(t, 0 * t, 0 * t, 1.0, 2.1, 1.45, 1, w.d), h)

            w, _ = self.wheel(soil, TRACTOR)
            fine, coarse = with_error(make, [0, 1, 15, 16])
            # in the symmetric pit R is zero (to the round-off of the sum); after 5 cm it has not
            # reached its steady value (measured 63 % on the loam)
            if not (abs(fine[0].R) < 1e-9 * fine[3].R and 0 < fine[1].R < 0.9 * fine[3].R):
                raise Failure("%s: R does not build up from zero: %s" % (soil, [round(x.R, 3) for x in fine]))
            a, b_ = fine[2], fine[3]
            s_ = b_.s
            closed = w.b * (w.k * s_ ** (w.n + 1) / (w.n + 1) - (w.k * s_ ** w.n) ** 2 / (2 * w.K_e))
            err = abs(b_.R - coarse[3].R)
            # Steady: the last 5 cm change s by < 3e-4 of it (measured 0.3e-4 on the loam, 1.4e-4 on
            # the sandy loam, which still creeps);
            # R against the closed form at the reference's own s within the change at 2h + 2e-4
            # (measured 8e-5 on the loam at h = 5 mm, T6.180).
            creep = abs(b_.s / a.s - 1)
            if creep > 3e-4:
                raise Failure("%s: not steady after 0.8 m: s %.6f -> %.6f m" % (soil, a.s, b_.s))
            if not abs(b_.R - closed) <= err + 2e-4 * closed:
                raise Failure("%s: R %.3f N against Bekker less the rebound %.3f N at s = %.5f m (tolerance %.3g)"
                              % (soil, b_.R, closed, s_, err + 2e-4 * closed))
            notes.append("%s s %.4f cm, R %.2f N (closed form %+.1g)" % (soil, 100 * s_, b_.R, b_.R / closed - 1))
        return "; ".join(notes)

    def check_static_patch(self):
        """On asphalt (the static patch of model.md section 10) a free wheel pivoting at V = 0 about
        its kingpin's ground point K from rest, 1-30 deg: M_sh and the mobilised fraction against
        tests/reference/entry_angle_lagrangian.py, which follows each soil element back along its
        circle about K to its entry angle in closed form and integrates its slip along the path
        (no lattice)."""
        s, t = self.ref.soil("asphalt"), self.ref.tractor(TRACTOR)
        k, _ = self.ref.contact("asphalt", TRACTOR, preset="extended", wheel="rolling")
        ks = json.load(open(os.path.join(self.src, "soils", "asphalt.json")))["shear_deformation_modulus_m"]
        degrees = (1, 3, 6, 10, 20, 30)
        angles = [a * RAD for a in degrees]
        paths = {}
        for step, panels in ((0.2, 4), (0.1, 8)):
            paths[step] = entry_angle.rolling_run(s, t, k, ks, 1, (0.0, -k.d), -k.d, angles, step * RAD, panels)[0]
        time = np.linspace(0.0, 6.0, 601)  # 5 deg/s: every degree a sample
        g = 5 * RAD * time

        def make(h):
            w = lagrangian.wheel_from_contact(s, t, k, K_s=ks, K_e=K_E)
            return lagrangian.Lagrangian(w, lagrangian.ChainMotion(time, g, g, 0.0, 2.1, 1.45, 1, k.d), h)

        fine, coarse = with_error(make, [20 * a for a in degrees])
        notes = []
        for a, f, c, e1, e2 in zip(degrees, fine, coarse, paths[0.1], paths[0.2]):
            for name, got, err, ref, ref_err in (("M_sh", f.M_sh, abs(f.M_sh - c.M_sh), e1[0], abs(e1[0] - e2[0])),
                                                 ("mobilised", f.mobilised, abs(f.mobilised - c.mobilised), e1[1],
                                                  abs(e1[1] - e2[1]))):
                # Each reference's estimated error (this one's change at 2h, the entry-angle one's
                # at twice its angle step and half its panels) + 2.5e-3: the static patch's sides
                # hold the same soil through the pivot, where a lattice cell across the side takes
                # half the slip since its first touch (the mean of an entering layer; here the whole
                # of it would be right): measured -3.1e-3 at 1 deg, -1.9e-3 at 3 deg falling to
                # 1e-4 at 20-30 deg on h = 5 mm, first order (-2.2e-3 and -1.2e-3 on 2.5 mm).
                tol = err + ref_err + 2.5e-3 * abs(ref)
                if not abs(got - ref) <= tol:
                    raise Failure("%s at %d deg: %.6g against the entry-angle reference's %.6g (tolerance %.3g)"
                                  % (name, a, got, ref, tol))
            notes.append("%+.1g" % (f.M_sh / e1[0] - 1))
        return "M_sh relative at 1-30 deg: " + ", ".join(notes)

    def check_mirror(self):
        """A roll out at 1 m/s with the hubs held at 10 deg right (the right wheel) and its mirror
        image, 10 deg left (the left wheel): s, R equal, M_sh, M_roll, M_bu opposite (the lattice
        is mirror-symmetric: round-off only)."""
        t = np.linspace(0.0, 0.1, 6)
        out = {}
        for side, sign in ((1, 1.0), (-1, -1.0)):
            w, _ = self.wheel("fertile-loam", TRACTOR, side=side)
            g = sign * 10 * RAD * np.ones_like(t)
            m = lagrangian.ChainMotion(t, g, g, 1.0, 2.1, 1.45, side, w.d)
            out[side] = lagrangian.Lagrangian(w, m, H, offset=(0.37, 0.5)).run([5])[0]
        a, b = out[1], out[-1]
        worst = 0.0
        for name, sgn in (("s", 1), ("R", 1), ("M_sh", -1), ("M_roll", -1), ("M_bu", -1), ("mobilised", 1)):
            x, y = getattr(a, name), sgn * getattr(b, name)
            rel = abs(x - y) / max(abs(x), 1e-12)
            worst = max(worst, rel)
            if not rel <= 1e-9:  # round-off of the two lattices' arithmetic
                raise Failure("%s: %.12g against the mirror's %.12g" % (name, x, y))
        return "largest relative difference %.1g (M_sh %.2f N m)" % (worst, a.M_sh)

    # -- dutycycle-gen against the reference ---------------------------------------------------
    def with_unloading_modulus(self, soil_path):
        """A temporary copy of a soil catalog with K_e added (for a tool whose soils lack the key)."""
        data = json.load(open(soil_path, encoding="utf-8"))
        data["elastic_unloading_modulus_Pa_per_m"] = K_E
        path = os.path.join(self.tmp, os.path.basename(soil_path)[:-5] + "-ke.json")
        json.dump(data, open(path, "w", encoding="utf-8"), indent=2)
        return path

    def catalogs(self, soil, centre=False):
        """The soil's and the tractor's catalog paths; for `centre` a copy of the tractor with e = 0
        and delta = 0, whose kingpin's ground point is the contact centre (d = 0: the pivot about
        the centre)."""
        soil_path = os.path.join(self.src, "soils", soil + ".json")
        tractor_path = os.path.join(self.src, "tractors", TRACTOR + ".json")
        if centre:
            t = json.load(open(tractor_path, encoding="utf-8"))
            t["kingpin_offset_m"], t["kingpin_angle_deg"], t["id"] = 0.0, 0.0, TRACTOR + "-centre"
            tractor_path = os.path.join(self.tmp, TRACTOR + "-centre.json")
            json.dump(t, open(tractor_path, "w", encoding="utf-8"), indent=2)
        return soil_path, tractor_path

    def gen(self, soil_path, tractor_path, args):
        """dutycycle-gen's rows and the soil catalog it ran with: the shipped one, or where the tool
        refuses it for the missing K_e key, a copy with the catalog's representative value."""
        tool = ["--tractor", tractor_path, "--model", "transient"] + args
        try:
            return run(self.bin, ["--soil", soil_path] + tool, self.tmp), soil_path
        except Failure as e:
            if "elastic_unloading_modulus_Pa_per_m" not in str(e):
                raise
        soil_path = self.with_unloading_modulus(soil_path)
        return run(self.bin, ["--soil", soil_path] + tool, self.tmp), soil_path

    def reference(self, soil_path, tractor_path, rows, side, picks, locked=False, h=H):
        """The reference's samples (fine, coarse) at the rows `picks` of a dutycycle-gen run, for the
        wheel on `side` (+1 right, -1 left), driven by the run's own hub angles and speed."""
        s, t = self.ref.soil(soil_path), self.ref.tractor(tractor_path)
        k, _ = self.ref.contact(soil_path, tractor_path, preset="extended", wheel="rolling")
        soil_json = json.load(open(soil_path, encoding="utf-8"))
        ks = soil_json["shear_deformation_modulus_m"]
        ke = soil_json.get("elastic_unloading_modulus_Pa_per_m", K_E)
        tj = json.load(open(tractor_path, encoding="utf-8"))
        time = [float(r["t_s"]) for r in rows]
        gR = [float(r["gamma_R_deg"]) * RAD for r in rows]
        gL = [float(r["gamma_L_deg"]) * RAD for r in rows]
        V = [float(r["v_m_per_s"]) for r in rows]
        motion = lagrangian.ChainMotion(time, gR, gL, V, tj["wheelbase_m"], tj["front_track_m"], side, k.d)

        def make(h):
            w = lagrangian.wheel_from_contact(s, t, k, K_s=ks, K_e=ke, side=side, locked=locked)
            return lagrangian.Lagrangian(w, motion, h)

        return with_error(make, picks, h)

    def case_rows(self, case, soil, grid=None):
        """dutycycle-gen's rows for a case, the catalogs it ran with and the rows compared."""
        soil_path, tractor_path = self.catalogs(soil, case == "centre")
        args = list(CASES[case]["args"])
        if case == "roll-out":
            log = os.path.join(self.tmp, "roll-out.csv")
            with open(log, "w") as f:
                f.write("t_s,wheel_angle_deg,v_m_per_s\n0,300,1\n0.2,300,1\n")
            args += ["--input", log]
        if grid:
            args += ["--transient-grid", grid]
        rows, soil_path = self.gen(soil_path, tractor_path, args)
        return rows, soil_path, tractor_path, CASES[case]["picks"](rows)

    def comparisons(self, case, soil, grids=("32x16",)):
        """Per wheel, picked row and quantity: (grid values, the reference's, its estimated error)."""
        out = []
        runs = {g: self.case_rows(case, soil, g) for g in grids}
        rows, soil_path, tractor_path, picks = runs[grids[0]]
        for g in grids[1:]:
            if [r["gamma_R_deg"] for r in runs[g][0]] != [r["gamma_R_deg"] for r in rows]:
                raise Failure("the grids' runs sample different hub angles")
        for side, name in ((1, "R"), (-1, "L")):
            fine, coarse = self.reference(soil_path, tractor_path, rows, side, picks, h=CASES[case].get("h", H))
            for i, f, c in zip(picks, fine, coarse):
                for key, column in COLUMNS:
                    if column % name not in rows[i]:
                        continue  # a tool without the column (the CSV's sinkage columns)
                    got = {g: float(runs[g][0][i][column % name]) for g in grids}
                    ref = getattr(f, key)
                    out.append(dict(side=name, t=rows[i]["t_s"], gamma=float(rows[i]["gamma_%s_deg" % name]),
                                    key=key, got=got, ref=ref, err=abs(ref - getattr(c, key)), sample=f))
        return out

    def check_case(self, case, soil):
        """dutycycle-gen --model transient against the reference for a case of CASES, both wheels, at
        the picked rows: each quantity within the library's share (TOLERANCES: its grids'
        measured error, with the reason) + the reference's estimated error + the printed digits."""
        misses, worst, compared = [], {}, 0
        rigid = self.ref.soil(soil).rigid
        shares = TOLERANCES[(case, "rigid" if rigid else "soil")]
        comparisons = self.comparisons(case, soil)
        # The grid's error is a fraction of a quantity's scale over the case, not of its value where
        # it passes near zero (the lock-to-lock's M_sh at 0.1 s, a twelfth of its largest on the
        # clay): each share applies to the value, but to no less than a quarter of the case's
        # largest |value| on that wheel.
        scale = {}
        for c in comparisons:
            scale[(c["side"], c["key"])] = max(scale.get((c["side"], c["key"]), 0.0), abs(c["ref"]))
        for c in comparisons:
            key, ref, got = c["key"], c["ref"], c["got"]["32x16"]
            if key not in shares:
                continue  # not compared: see TOLERANCES
            if key == "M":
                # the hub torque cos(delta) (M_sh + M_roll + M_bu) + M_lift: its terms' shares (the
                # lift is closed form on both sides)
                share = sum(shares[k] * abs(getattr(c["sample"], k)) for k in ("M_sh", "M_roll", "M_bu"))
            else:
                share = shares[key] * max(abs(ref), 0.25 * scale[(c["side"], key)])
            # the reference's error: its change at 2h, at least 1e-3 of it (where the convergence
            # is not monotone the change can vanish by accident: once measured, 2e-5 against 7e-4
            # from h = 2.5 mm, a lock-to-lock's M_sh at 1.5 s)
            err = max(c["err"], 1e-3 * abs(ref))
            tol = share + err + PRINTED[key]
            compared += 1
            worst[key] = max(worst.get(key, 0.0), abs(got - ref) / max(abs(ref), 1e-300))
            if not abs(got - ref) <= tol:
                misses.append("%s %s at t = %s s (hub %.2f deg): %.6g, reference %.6g (%+.3g %%, tolerance %.3g)"
                              % (c["side"], key, c["t"], c["gamma"], got, ref, 100 * (got - ref) / (abs(ref) + 1e-300),
                                 tol))
        if misses:
            raise Failure("%d of %d off: %s" % (len(misses), compared, "; ".join(misses)))
        return "largest deviations: " + ", ".join("%s %.2g %%" % (k, 100 * v) for k, v in sorted(worst.items()))

    def check_shear_limit_chain(self, soil):
        """The pivot about K on soil with K_s -> 0 (1 um, a copy of the catalog): the shear fully
        mobilised from the first sample, M_sh = the capacities' moment about K along the slip,
        against the reference's (both wheels, 1-30 deg: the sinkage field's capacities and the
        levers, without the slip's build-up)."""
        soil_path = soil_with_ks(self.src, soil, 1e-6, self.tmp)
        tractor_path = os.path.join(self.src, "tractors", TRACTOR + ".json")
        rows, soil_path = self.gen(soil_path, tractor_path, list(CASES["pivot"]["args"]))
        picks = CASES["pivot"]["picks"](rows)
        worst, misses = 0.0, []
        for side, name in ((1, "R"), (-1, "L")):
            fine, coarse = self.reference(soil_path, tractor_path, rows, side, picks)
            for i, f, c in zip(picks, fine, coarse):
                got = float(rows[i]["M_sh_%s_Nm" % name])
                # the capacities' share: the sinkage field's s within 1 % (TOLERANCES) moves the
                # capacity of a fully mobilised patch by less (measured 0.15-0.29 %): 0.5 %, + the
                # reference's change at 2h (at least 1e-3 of it) + the printed digits
                tol = 5e-3 * abs(f.M_sh) + max(abs(f.M_sh - c.M_sh), 1e-3 * abs(f.M_sh)) + 1e-6
                worst = max(worst, abs(got / f.M_sh - 1))
                if not abs(got - f.M_sh) <= tol:
                    misses.append("%s at t = %s s: %.6g against %.6g (tolerance %.3g)" % (name, rows[i]["t_s"], got,
                                                                                            f.M_sh, tol))
        if misses:
            raise Failure("; ".join(misses))
        return "largest deviation %.2g %%" % (100 * worst)

    def report(self, case, soil, grids):
        for c in self.comparisons(case, soil, grids):
            print("%s %s %s t=%s gamma=%.2f %s: ref %.6g (err %.2g) %s" % (
                case, soil, c["side"], c["t"], c["gamma"], c["key"], c["ref"], c["err"],
                " ".join("%s %.6g (%+.3g %%)" % (g, v, 100 * (v - c["ref"]) / (abs(c["ref"]) + 1e-300))
                         for g, v in c["got"].items())))


# The quantities compared and dutycycle-gen's columns (%s: R or L): the shear's moment about K,
# the capacity-weighted mobilised fraction, the hub torque cos(delta) (M_sh + M_roll + M_bu) +
# M_lift (model.md section 10), and where the CSV has them (section 14) the sinkage and the
# moments of the rolling resistance and of the bulldozing.
COLUMNS = (("M_sh", "M_sh_%s_Nm"), ("mobilised", "mobilised_%s"), ("M", "M_%s_Nm"), ("s", "sinkage_%s_m"),
           ("M_roll", "M_roll_%s_Nm"), ("M_bu", "M_bu_%s_Nm"))


def nearest_hub_angles(targets):
    def picks(rows):
        return [min(range(len(rows)), key=lambda i: abs(float(rows[i]["gamma_R_deg"]) - t)) for t in targets]
    return picks


def at_times(times):
    def picks(rows):
        out = [i for i, r in enumerate(rows) if float(r["t_s"]) in times]
        if len(out) != len(times):
            raise Failure("the run does not sample t = %s s" % (times,))
        return out
    return picks


# The cases (T4.75.4RM, half the front load per wheel, 200 Hz):
#   pivot     V = 0, a free wheel turning about its kingpin's ground point K from rest in its pit
#             (ramp-hold of the steering wheel at 180 deg/s to 30 deg of hub angle): it rolls
#             back along its arc; compared at 1, 3, 6, 10, 20, 30 deg;
#   centre    the same ramp on a copy of the tractor with e = 0 and delta = 0: K is the contact
#             centre, the pivot about the centre (no roll by symmetry, no lift);
#   roll-out  the tractor starts at 1 m/s with the hub angles held (300 deg of steering wheel):
#             each wheel rolls out of its pit while the vehicle turns; at 0.05-0.2 s;
#   lock-to-lock  at 2 m/s, the steering wheel from the left stop at 720 deg/s: the hubs sweep
#             from -28/-33 deg through straight ahead; at 0.1, 0.5, 1.0 s (2 m of rolling).
# The library's share of each tolerance (relative to the reference's value), per case and surface,
# with what it was measured against (dutycycle-gen on its default 32 x 16 shear grid, the
# reference at h = 2.5 mm and the library on 128 x 64 where noted).
TOLERANCES = {
    # Asphalt keeps section 10's static patch: the shear field alone. Pivots: 0.5 % (model.md
    # section 10's grid study: pivots within 0.5 % of the finest grid; measured here <= 0.28 % for
    # M_sh, 0.19 % for the fraction); driving: section 10's rolling field on asphalt, first order
    # where fresh layers are thinner than a cell, 1-3 % of the torque on the default grid: the
    # roll-out 1 % (measured <= 0.52 %), the lock-to-lock at 2 m/s 2 % (measured 1.5 %, M_sh at
    # 0.5 s, where the reference at 2.5 and 1.25 mm moves toward the library by 0.1 %). The
    # rolling resistance's moment on a rigid surface is f_r W d tanh(.) on both sides: exact.
    ("pivot", "rigid"): dict(M_sh=5e-3, mobilised=5e-3, M=0.0, M_roll=0.0, M_bu=0.0, s=0.0),
    ("centre", "rigid"): dict(M_sh=5e-3, mobilised=5e-3, M=0.0, M_roll=0.0, M_bu=0.0, s=0.0),
    ("roll-out", "rigid"): dict(M_sh=1e-2, mobilised=1e-2, M=0.0, M_roll=0.0, M_bu=0.0, s=0.0),
    ("lock-to-lock", "rigid"): dict(M_sh=2e-2, mobilised=2e-2, M=0.0, M_roll=0.0, M_bu=0.0, s=0.0),
    # On soil: the sinkage field's grid (model.md section 14: 24 -> 48 cells change s and R by
    # < 0.5 %; its memory cells are 1.2 cm on the T4.75.4RM), measured here s within 0.28 % (pivot),
    # 0.13 % (roll-out), 0.58 % (lock-to-lock), 0.9 % (the pivot about the centre at 30 deg on the
    # clay, where the corners dig deepest), R's moment within 1.1 %, the bulldozing's within 1.8 %
    # (the depth's square: twice the sinkage's share): s 1 %, M_roll 1.5 %, M_bu 2 % (not in the
    # lock-to-lock: its faces' signs, tanh((v_y + psi_dot x)/(omega_eps |x|)), change within the
    # patch at speed and turn with the hub in a sample; the library takes them at its last
    # sub-step's middle, this reference at the sample: measured 5-16 % apart). On asphalt the
    # sinkage is section 5's chord depth on both sides.
    # The shear with the catalog's K_s (M_sh, the mobilised fraction; M from its terms' shares):
    # the shear grid's error at 32 x 16, measured as the change to 128 x 64 (on soil the grid spans
    # the lattice's reach, twice the contact, so its cells are 1.8 cm on the T4.75.4RM; the
    # stretch's ends lie inside them, model.md section 14, the wiring), plus what is left on
    # 128 x 64 (the sinkage field's capacities, whose fully mobilised moment the K_s -> 0 check
    # holds within 0.6 %); each of a quarter of the case's largest at the least (check_case):
    #   pivot about K   grid 0.65 %, on the clay at 6-10 deg up to 1.3 % left on 128 x 64   -> 1.5 %
    #   pivot about C   grid 1.1 % (clay), 0.84 % left                                       -> 1.5 %
    #   roll-out        grid 3.7 % (clay: its front arc on 1.8 cm cells, the edge columns'
    #                   covered part read at its midpoint), 0.77 % left                      -> 4.5 %
    #   lock-to-lock    grid 2.2 % (of a quarter of its largest at the 0.1 s sample, where
    #                   M_sh passes near zero), 0.86 % left                                  -> 3 %
    # (test_transient_rolling.py --report CASE:SOIL --grids 32x16,128x64, measured with the edge
    # columns of model.md section 14; before the stretch's ends were placed inside the cells the
    # library was 1-14 % above this reference and did not converge to it.) The lock-to-lock's M
    # is not compared (its M_bu).
    ("pivot", "soil"): dict(s=1e-2, M_roll=1.5e-2, M_bu=2e-2, M_sh=1.5e-2, mobilised=1.5e-2, M=0.0),
    ("centre", "soil"): dict(s=1e-2, M_roll=1.5e-2, M_bu=2e-2, M_sh=1.5e-2, mobilised=1.5e-2, M=0.0),
    ("roll-out", "soil"): dict(s=1e-2, M_roll=1.5e-2, M_bu=2e-2, M_sh=4.5e-2, mobilised=4.5e-2, M=0.0),
    ("lock-to-lock", "soil"): dict(s=1e-2, M_roll=1.5e-2, M_sh=3e-2, mobilised=3e-2),
}

# The printed resolution of each column (6 decimals of N m, 9 of the fraction and of m).
PRINTED = dict(M_sh=1e-6, mobilised=1e-9, M=1e-6, s=1e-9, M_roll=1e-6, M_bu=1e-6)

CASES = {
    "pivot": dict(args=["--maneuver", "ramp-hold", "--target-deg", "800", "--hold-s", "0", "--sample-rate-hz", "200"],
                  picks=nearest_hub_angles((1, 3, 6, 10, 20, 30))),
    "centre": dict(args=["--maneuver", "ramp-hold", "--target-deg", "800", "--hold-s", "0", "--sample-rate-hz", "200"],
                   picks=nearest_hub_angles((1, 3, 6, 10, 20, 30))),
    "roll-out": dict(args=["--maneuver", "file", "--sample-rate-hz", "200"], picks=at_times((0.05, 0.1, 0.15, 0.2))),
    # (2 m of rolling: the reference's lattice at 7.5 mm, 15 mm for its error, to keep the run
    # short; measured at 10, 5, 2.5 mm its M_sh moves 0.4 % and 0.1 %)
    "lock-to-lock": dict(args=["--maneuver", "lock-to-lock", "--wheel-rate-deg-per-s", "720", "--speed-m-per-s", "2",
                               "--sample-rate-hz", "200"], picks=at_times((0.1, 0.5, 1.0)), h=0.0075),
}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--reference-only", action="store_true")
    parser.add_argument("--report", nargs="+", metavar="CASE:SOIL",
                        help="print every comparison of these cases (e.g. pivot:fertile-loam) on --grids")
    parser.add_argument("--grids", default="32x16")
    args = parser.parse_args()
    tmp = tempfile.TemporaryDirectory()
    c = Checks(os.path.abspath(args.bin_dir), os.path.abspath(args.source_dir), tmp.name)
    if args.report:
        for item in args.report:
            case, soil = item.split(":")
            c.report(case, soil, args.grids.split(","))
        return 0
    checks = [
        ("reference: first sample = section 5's sinkage", c.check_first_sample),
        ("reference: K_s -> 0 = the extended preset's shear terms", c.check_shear_limits),
        ("reference: straight roll's R = Bekker less the rebound", c.check_straight_roll),
        ("reference: mirror of the wheels", c.check_mirror),
        ("reference: asphalt's static patch = the entry-angle reference", c.check_static_patch),
        ("reference: pivot about the centre, model.md section 14's sinkages and the entry angles' shear",
         c.check_pivot_figures),
    ]
    if not args.reference_only:
        surfaces = ["asphalt"]
        schema = json.load(open(os.path.join(args.source_dir, "schemas", "soil.schema.json"), encoding="utf-8"))
        if "elastic_unloading_modulus_Pa_per_m" in json.dumps(schema):
            surfaces += ["fertile-loam", "moist-heavy-clay"]
        else:  # a tree without the soil catalog's K_e key: the transient preset cannot run on soil
            print("# not run: the soils (this tree's soil schema has no elastic_unloading_modulus_Pa_per_m, "
                  "model.md section 14's K_e, so the transient preset cannot run on soil)")
        checks += [("dutycycle-gen: %s on %s" % (case, soil), (lambda case=case, soil=soil: c.check_case(case, soil)))
                   for soil in surfaces for case in ("pivot", "centre", "roll-out", "lock-to-lock")]
        checks += [("dutycycle-gen: K_s -> 0 pivot on %s" % soil, (lambda soil=soil: c.check_shear_limit_chain(soil)))
                   for soil in surfaces[1:]]
    return run_checks(checks)


if __name__ == "__main__":
    sys.exit(main())
