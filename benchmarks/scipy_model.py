#!/usr/bin/python3
"""A plain SciPy implementation of the contact and hub-torque model (share/doc/model.md §5–6), the
yardstick for the C++ library's speed (run_benchmarks.py times both on the same cases, in the same
run). Written the way one would with SciPy: scipy.integrate.quad for every integral (its QAGS
extrapolation absorbs the (θs − θ)^n edge and the x² ln x of the extended levers), split at the
kink of min(μσ, c + σ tan φ); scipy.optimize.brentq for θs on [asin(b/2r), π/2]; the width
integral of the extended levers and the inner integral of Eq. 3.19 (a cubic) in closed form.
Relative tolerance 1e-10 for quad, 1e-14 on θs.

  scipy_model.py CASES.json      # [{"soil": {...catalog...}, "tractor": {...}, "preset": ..., "W": ...}]
prints, per case, the seconds per solve (best of several) and the values, as JSON lines.
"""
import json
import math
import sys
import time

from scipy import integrate, optimize

TOL = 1e-10


def quad(f, a, b, points=None):
    if not b > a:
        return 0.0
    inner = [p for p in (points or []) if a < p < b]
    return integrate.quad(f, a, b, epsabs=0.0, epsrel=TOL, limit=200, points=inner or None)[0]


def solve(soil, tractor, preset, W):
    b, r = tractor["tyre"]["width_m"], tractor["tyre"]["radius_m"]
    e, delta = tractor["kingpin_offset_m"], math.radians(tractor["kingpin_angle_deg"])
    theta_min = math.asin(b / (2 * r))
    rigid = soil["surface"] == "rigid"
    mu = soil["friction_coefficient"]
    if rigid:
        n, theta_s = 0.0, theta_min
        C = W / (b * 2 * r * math.sin(theta_min))
    else:
        n = soil["n"]
        C = (soil["k_c"] / b + soil["k_phi"]) * r ** n  # Eq. 3.11

        def load(ts):  # Eq. 3.9
            return 2 * b * r * C * quad(lambda t: (math.cos(t) - math.cos(ts)) ** n * math.cos(t), 0, ts)

        if load(theta_min) >= W:
            theta_s = theta_min
            C *= W / load(theta_min)
        else:
            theta_s = optimize.brentq(lambda ts: load(ts) - W, theta_min, math.pi / 2, xtol=1e-14, rtol=1e-14)
    zs = r * (1 - math.cos(theta_s))
    d = e + (r - zs) * math.tan(delta)

    def sigma(t):
        return C * (math.cos(t) - math.cos(theta_s)) ** n

    if rigid:
        tau, kink = (lambda t: mu * sigma(t)), []
    else:
        c, tan_phi = soil["cohesion_Pa"], math.tan(math.radians(soil["friction_angle_deg"]))

        def tau(t):
            s = sigma(t)
            return min(mu * s, c + s * tan_phi)

        kink = []
        if mu > tan_phi and not n == 0:
            gap = (c / (mu - tan_phi) / C) ** (1 / n)
            if gap < 1 - math.cos(theta_s):
                kink = [math.acos(math.cos(theta_s) + gap)]
    terms = {"theta_s_rad": theta_s}
    if preset == "paper":
        terms["shear_Nm"] = 2 * b * r * r * quad(lambda t: tau(t) * math.sin(t), 0, theta_s, kink)
    else:
        y1, y2 = (-b / 2, b / 2) if preset == "rolling" else (d - b / 2, d + b / 2)

        def width(x):  # ∫_{y1}^{y2} √(x² + y²) dy
            F = (lambda y: 0.5 * (y * math.hypot(x, y) + x * x * math.asinh(y / x))) if x else (
                lambda y: 0.5 * y * abs(y))
            return F(y2) - F(y1)

        terms["shear_Nm"] = 2 * r * quad(lambda t: tau(t) * width(r * math.sin(t)), 0, theta_s, kink)
    if not rigid:
        phi = math.radians(soil["friction_angle_deg"])
        Xc = math.pi / 4 - phi / 2  # Eq. 3.16
        D1 = 1 / math.tan(Xc) + math.tan(Xc + phi)
        D2 = 1 / math.tan(Xc) + math.tan(phi) / math.tan(Xc) ** 2
        c, rho = soil["cohesion_Pa"], soil["unit_weight_N_per_m3"]

        def Rb(z):
            return D1 * (c * z + D2 * rho * z * z / 2)

        cs = math.cos(theta_s)
        if preset == "paper":  # Eq. 3.19 literally; the inner cubic by 2-point Gauss–Legendre
            def inner(t):
                q = math.cos(t)
                lo, hi = r - r * (q - cs), r
                return integrate.fixed_quad(lambda rs: rs * Rb(rs * q - r * cs), lo, hi, n=2)[0]

            terms["bulldozing_Nm"] = 2 * quad(lambda t: math.sin(t) * inner(t), 0, theta_s)
        else:
            terms["bulldozing_Nm"] = 2 * quad(
                lambda t: r * math.sin(t) * Rb(r * (math.cos(t) - cs)) * r * math.cos(t), 0, theta_s)
    else:
        terms["bulldozing_Nm"] = 0.0
    if preset == "rolling":
        Rc = soil.get("rolling_resistance_coefficient", 0) * W if rigid else b * (C / r ** n) * zs ** (n + 1) / (n + 1)
        terms["rolling_Nm"] = d * Rc
    else:
        terms["rolling_Nm"] = 0.0
    terms["lift_amplitude_Nm"] = W * d * math.sin(2 * delta) * (1.0 if preset == "paper" else 0.5)
    return terms


def main():
    cases = json.load(open(sys.argv[1]))
    for case in cases:
        args = (case["soil"], case["tractor"], case["preset"], case["W"])
        values = solve(*args)
        best, repeats = math.inf, 0
        while repeats < 5 or (repeats < 200 and best * repeats < 0.3):
            start = time.process_time()
            solve(*args)
            best = min(best, time.process_time() - start)
            repeats += 1
        print(json.dumps({"label": case["label"], "seconds": best, "values": values}))


if __name__ == "__main__":
    main()
