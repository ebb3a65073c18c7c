#!/usr/bin/python3
"""Checks of the reference model itself (tests/reference), so that its accuracy claims hold.

Usage: test_reference.py --source-dir SRC

The CLI physics test (tests/cli/test_physics_columns.py) holds the tools to this reference with
tolerances that assume its error is below 1e-13 relative; this shows it, and checks each piece
by a second, different method:
  * contact and torques at WORKING_DPS digits against the same at 45 digits;
  * the load balance Eq. 3.9 as printed (the symmetric integral over [-theta_s, theta_s], with
    scipy's QUADPACK, not mpmath) at the reference's theta_s;
  * the paper shear and the extended levers against scipy quadrature (dblquad for the 2-D
    lever integral), the literal Eq. 3.19 against a 2-D quadrature without the Gauss rule;
  * the flexible tyre's flat patch (model.md section 11): its shear against scipy's dblquad over
    the rectangle, every term at 45 digits;
  * closed forms from outside the spec: Hegedus' D1 equals the Rankine 2 sqrt(N_phi); the mean
    distance of a square patch from its centre is (sqrt 2 + asinh 1)/6 b = 0.3826 b;
  * the slider-crank: ds/dalpha against a central difference and against model.md's
    a cos(alpha + beta)/sin(beta), dgamma/du against finite differences of gamma(u), the inverse
    round trip, and virtual work F du = M_R dgamma_R + M_L dgamma_L over finite steps
    (integrated, so that it does not just restate F = sum M dgamma/du);
  * the trapezoid catalogs (model.md section 13), which it does not model, are refused by name.
Prints "ok NAME" / "FAIL NAME: reason"; exits 1 if anything failed.
"""
import argparse
import math
import os
import sys
import traceback
import warnings

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import mpmath as mp  # noqa: E402
from scipy import integrate  # noqa: E402

import kinematics  # noqa: E402
import terramechanics  # noqa: E402
from model import Reference  # noqa: E402


class Failure(Exception):
    pass


def close(label, got, want, rel, abs_=0.0):
    if not abs(got - want) <= rel * abs(want) + abs_:
        raise Failure("%s: %.17g vs %.17g (rel %.3g > %.3g)" % (label, got, want,
                                                               abs(got - want) / max(abs(want), 1e-300), rel))


CASES = [  # (soil, tractor, preset, wheel, fraction, sinkage)
    ("fertile-loam", "t4-75-4rm", "paper", None, None, None),
    ("moist-heavy-clay", "t6-180", "paper", None, None, None),          # n = 0.11 and the kink
    ("moist-heavy-clay", "t6-180", "extended", "locked", None, None),   # minimal imprint
    ("standard-sandy-loam", "t6-180", "extended", "rolling", 1.0, None),
    ("moist-heavy-clay", "t4-75-4rm", "extended", "rolling", None, 0.15),
    ("asphalt", "t4-75-4rm", "extended", "rolling", None, None),
]


def test_precision(ref):
    """WORKING_DPS against 45 digits: every contact number and torque term to 1e-13."""
    for soil, tractor, preset, wheel, fraction, sinkage in CASES[:4]:
        S, T = ref.soil(soil), ref.tractor(tractor)
        W = ref.wheel_load(tractor, preset, None, fraction)
        k = terramechanics.contact(S, T, W, sinkage)
        t = terramechanics.torques(S, T, k, preset, wheel)
        saved = terramechanics.WORKING_DPS
        terramechanics.WORKING_DPS = 45
        try:
            k2 = terramechanics.contact(S, T, W, sinkage)
            t2 = terramechanics.torques(S, T, k2, preset, wheel)
        finally:
            terramechanics.WORKING_DPS = saved
        for name in ("theta_s", "zs", "L", "C", "peak", "d"):
            close("%s %s" % (soil, name), getattr(k, name), getattr(k2, name), 1e-13)
        for name in ("shear", "bulldozing", "rolling", "rolling_resistance", "lift_amplitude"):
            close("%s %s" % (soil, name), getattr(t, name), getattr(t2, name), 1e-13, 1e-300)


def sigma_of(k):
    return lambda th: k.C * max(math.cos(th) - math.cos(k.theta_s), 0.0) ** k.n


def test_load_balance(ref):
    """Eq. 3.9 as printed, W = int_{-theta_s}^{theta_s} sigma b r cos theta, by QUADPACK."""
    for soil, tractor, preset, wheel, fraction, sinkage in CASES:
        S, T = ref.soil(soil), ref.tractor(tractor)
        k, _ = ref.contact(soil, tractor, preset, wheel, None, fraction, sinkage)
        sigma = sigma_of(k)
        W, _ = integrate.quad(lambda th: sigma(th) * T.b * T.r * math.cos(th), -k.theta_s, k.theta_s,
                              epsabs=0, epsrel=1e-13, limit=400)
        close("%s load balance" % soil, W, k.W, 1e-11)  # QUADPACK on an edge singularity: ~1e-12
        if k.minimal_imprint:
            close("%s imprint length" % soil, k.L, T.b, 1e-15)
        close("%s sinkage" % soil, k.zs, T.r * (1 - math.cos(k.theta_s)), 1e-14)


def test_torques_by_quadpack(ref):
    """The shear and bulldozing integrals again, with scipy and without the reference's tricks."""
    for soil, tractor, preset, wheel, fraction, sinkage in CASES:
        S, T = ref.soil(soil), ref.tractor(tractor)
        k, t = ref.contact(soil, tractor, preset, wheel, None, fraction, sinkage)
        sigma = sigma_of(k)
        if S.rigid:
            tau = lambda th: S.mu * sigma(th)
        else:
            tau = lambda th: min(S.mu * sigma(th), S.c + sigma(th) * math.tan(S.phi))
        b, r, d = T.b, T.r, k.d
        opts = dict(epsabs=0, epsrel=1e-12)
        if preset == "paper":
            # Eq. 3.18/3.20: int int |r sin theta| tau r dtheta dy over the strip
            shear, _ = integrate.dblquad(lambda y, th: abs(r * math.sin(th)) * tau(th) * r,
                                         -k.theta_s, k.theta_s, -b / 2, b / 2, **opts)
        else:
            centre = 0.0 if wheel == "rolling" else d
            shear, _ = integrate.dblquad(lambda y, th: math.hypot(r * math.sin(th), y + centre) * tau(th) * r,
                                         -k.theta_s, k.theta_s, -b / 2, b / 2, **opts)
        close("%s %s %s shear" % (soil, preset, wheel), shear, t.shear, 1e-8)  # dblquad's own accuracy
        if S.rigid:
            continue
        xc = math.pi / 4 - S.phi / 2
        D1 = 1 / math.tan(xc) + math.tan(xc + S.phi)
        D2 = 1 / math.tan(xc) + math.tan(S.phi) / math.tan(xc) ** 2
        R_b = lambda z: D1 * (S.c * z + D2 * S.rho_a * z * z / 2)
        cs = math.cos(k.theta_s)
        if preset == "paper":  # Eq. 3.19 literally, both integrals numerically
            bull, _ = integrate.dblquad(lambda rs, th: math.sin(th) * rs * R_b(rs * math.cos(th) - r * cs),
                                        0, k.theta_s, lambda th: r - r * (math.cos(th) - cs), lambda th: r, **opts)
            bull *= 2
        else:
            bull, _ = integrate.quad(lambda th: 2 * r * math.sin(th) * R_b(r * (math.cos(th) - cs)) * r * math.cos(th),
                                     0, k.theta_s, **opts)
        close("%s %s bulldozing" % (soil, preset), bull, t.bulldozing, 1e-8)


FLAT_CASES = [  # (soil, tractor, preset, wheel, p_i Pa): the flexible tyre flattened (model.md section 11)
    ("fertile-loam", "t4-75-4rm", "paper", None, 1e5),
    ("standard-sandy-loam", "t6-180", "extended", "locked", 0.9e5),
    ("fertile-loam", "t6-180", "extended", "rolling", 0.8e5),
    ("asphalt", "t4-75-4rm", "extended", "rolling", 1.6e5),
    ("asphalt", "t6-180", "extended", "locked", 2.4e5),
]


def test_flat_patch(ref):
    """The flat patch by scipy's dblquad over the rectangle, and at 45 digits: every term."""
    for soil, tractor, preset, wheel, p_i in FLAT_CASES:
        S, T = ref.soil(soil), ref.tractor(tractor)
        k, t = ref.contact(soil, tractor, preset, wheel, fraction=1.0, inflation=p_i)
        outcome = ref.tyre(soil, tractor, preset, wheel, fraction=1.0, inflation=p_i)
        if not outcome.flat:
            raise Failure("%s %s at %g Pa: the tyre does not flatten" % (soil, tractor, p_i))
        p_g = p_i + T.p_c
        close("%s L_f" % soil, k.L, k.W / (T.b * p_g), 1e-15)
        tau = S.mu * p_g if S.rigid else min(S.mu * p_g, S.c + p_g * math.tan(S.phi))
        centre = 0.0 if wheel != "locked" else k.d
        lever = (lambda y, x: abs(x)) if preset == "paper" else (lambda y, x: math.hypot(x, y + centre))
        opts = dict(epsabs=0, epsrel=1e-12)
        shear = sum(integrate.dblquad(lever, a, c, -T.b / 2, T.b / 2, **opts)[0]
                    for a, c in ((-k.L / 2, 0.0), (0.0, k.L / 2)))
        close("%s %s %s flat shear" % (soil, preset, wheel), tau * shear, t.shear, 1e-10)
        saved = terramechanics.WORKING_DPS
        terramechanics.WORKING_DPS = 45
        try:
            k2, _ = terramechanics.flexible_contact(S, T, k.W, p_g)
            t2 = terramechanics.flat_torques(S, T, k2, preset, wheel)
        finally:
            terramechanics.WORKING_DPS = saved
        for name in ("theta_s", "zs", "L", "d"):
            close("%s %s" % (soil, name), getattr(k, name), getattr(k2, name), 1e-13, 1e-300)
        for name in ("shear", "bulldozing", "rolling", "rolling_resistance", "lift_amplitude"):
            close("%s flat %s" % (soil, name), getattr(t, name), getattr(t2, name), 1e-13, 1e-300)


def test_outside_anchors():
    """Closed forms from outside model.md: Rankine's D1 and the square patch's mean lever."""
    for phi_deg in (6.0, 29.0, 29.8, 40.0):
        phi = math.radians(phi_deg)
        soil = type("S", (), {"phi": phi})()
        with mp.workdps(30):
            D1, _ = terramechanics.hegedus(soil)
            close("D1(%g)" % phi_deg, float(D1), 2 * math.tan(math.pi / 4 + phi / 2), 1e-14)
    b = 0.48
    with mp.workdps(30):
        mean = mp.quad(lambda x: terramechanics.lateral_lever(abs(x), -b / 2, b / 2), [-b / 2, 0, b / 2]) / b ** 2
    close("square patch mean distance", float(mean), (math.sqrt(2) + math.asinh(1)) / 6 * b, 1e-14)
    close("... = 0.3826 b", float(mean) / b, 0.3826, 1e-4)


def test_kinematics(ref):
    skew = type(ref.tractor("t4-75-4rm").linkage)(a=0.2, l=0.38, h=0.045, alpha0=math.radians(98))
    for linkage in (ref.tractor("t4-75-4rm").linkage, skew):
        side = kinematics.Side(linkage)
        for alpha in [linkage.alpha0 + x for x in (-0.5, -0.2, 0.0, 0.3, 0.55)]:
            h = 1e-6
            fd = (side.s(alpha + h) - side.s(alpha - h)) / (2 * h)
            close("ds/dalpha central difference", side.ds_dalpha(alpha), fd, 1e-8)
            beta = side.beta(alpha)
            close("ds/dalpha = a cos(alpha+beta)/sin(beta)", side.ds_dalpha(alpha),
                  linkage.a * math.cos(alpha + beta) / math.sin(beta), 1e-13)
            close("inverse round trip", side.alpha_of_s(side.s(alpha)), alpha, 1e-14)
    tractor, bench = ref.tractor("t4-75-4rm"), ref.bench()
    axle = kinematics.Axle(tractor, bench)
    for u in (-0.09, -0.03, 0.0, 0.04, 0.093):
        st, h = axle.state(u), 1e-6
        p, m = axle.state(u + h), axle.state(u - h)
        close("dgamma_R/du", st.dgR_du, (p.gamma_R - m.gamma_R) / (2 * h), 1e-7)
        close("dgamma_L/du", st.dgL_du, (p.gamma_L - m.gamma_L) / (2 * h), 1e-7)
    # Virtual work over the whole stroke: int F du = M_R dgamma_R + M_L dgamma_L summed over
    # finite steps (gamma differences, no derivative), for torques that vary along the stroke.
    M_R = lambda g: 800 + 900 * math.sin(g)
    M_L = lambda g: -300 + 200 * g
    us = [-0.095 + 0.19 * i / 4000 for i in range(4001)]
    states = [axle.state(u) for u in us]
    work_F = sum(0.5 * (kinematics.actuator_force(a, M_R(a.gamma_R), M_L(a.gamma_L))
                        + kinematics.actuator_force(b, M_R(b.gamma_R), M_L(b.gamma_L))) * (b.u - a.u)
                 for a, b in zip(states, states[1:]))
    work_M = sum(0.5 * (M_R(a.gamma_R) + M_R(b.gamma_R)) * (b.gamma_R - a.gamma_R)
                 + 0.5 * (M_L(a.gamma_L) + M_L(b.gamma_L)) * (b.gamma_L - a.gamma_L)
                 for a, b in zip(states, states[1:]))
    close("virtual work over the stroke", work_F, work_M, 1e-6)  # two trapezoid rules, h^2 ~ 2e-9


def test_refuses_trapezoids(ref):
    """The trapezoid catalogs (model.md section 13) are refused by name, never read as a through rod."""
    for tractor in ("t6-180-trapezoid", "t6-180-twin-cylinder"):
        try:
            ref.tractor(tractor)
        except ValueError as e:
            if "/steering_linkage/type" not in str(e) or "through-rod" not in str(e):
                raise Failure("%s: refused with an unclear message: %s" % (tractor, e))
        else:
            raise Failure("%s: the reference read a trapezoid as a through-rod linkage" % tractor)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source-dir", required=True)
    options = parser.parse_args()
    ref = Reference(os.path.abspath(options.source_dir))
    # QUADPACK's round-off notes: each result is held to its stated tolerance below instead
    warnings.simplefilter("ignore", integrate.IntegrationWarning)
    passed = failed = 0
    for name, function, args in [
            ("contact and torques: 30 against 45 digits", test_precision, (ref,)),
            ("load balance Eq. 3.9 by QUADPACK", test_load_balance, (ref,)),
            ("shear and bulldozing by scipy quadrature", test_torques_by_quadpack, (ref,)),
            ("flexible tyre's flat patch by scipy and at 45 digits", test_flat_patch, (ref,)),
            ("Rankine D1, square-patch lever", test_outside_anchors, ()),
            ("slider-crank derivatives, inverse, virtual work", test_kinematics, (ref,)),
            ("the trapezoid catalogs are refused by name", test_refuses_trapezoids, (ref,))]:
        try:
            function(*args)
        except Failure as e:
            failed += 1
            print("FAIL %s: %s" % (name, e))
        except Exception:
            failed += 1
            print("FAIL %s: %s" % (name, traceback.format_exc(limit=4).strip().replace("\n", " | ")))
        else:
            passed += 1
            print("ok %s" % name)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
