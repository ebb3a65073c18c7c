"""Contact and hub-torque terms of one wheel steered on the spot, in mpmath.

Written from share/doc/model.md sections 5-6 and 11 and the paper's Eq. 3.7-3.20, not from the
library: every integral is an mpmath tanh-sinh quadrature (which absorbs the (theta_s - theta)^n
edge behaviour without a special rule) at WORKING_DPS digits, split at the kink of the min() in
Eq. 3.12 (found by a root finder, not in closed form), and theta_s is a bracketed root of the
load balance Eq. 3.9 on [0, pi/2] (no small-angle starting guess). The lateral lever integrals of
the extended preset use the antiderivative of sqrt(X^2 + t^2) over the tyre width, the
bulldozing inner integral of Eq. 3.19 a 3-point Gauss-Legendre rule (exact: the integrand is a
cubic in r_s). Results are floats; their error is far below 1e-13 relative (checked in
test_reference.py against a second evaluation at more digits). The flexible tyre's flat patch
(section 11) integrates its levers as a quadrature along the patch of the same width
antiderivative, split at the patch centre (the library uses the rectangle's corner formula).
"""
import math
from dataclasses import dataclass

import mpmath as mp

WORKING_DPS = 30


class ReferenceError(ValueError):
    """The inputs have no contact (the tools refuse them too)."""


def bracketed_root(f, lo, hi, rtol):
    """Illinois regula falsi on a sign change of f in [lo, hi], to a bracket of rtol*|hi|."""
    flo, fhi = f(lo), f(hi)
    if flo == 0:
        return lo
    if fhi == 0:
        return hi
    if (flo < 0) == (fhi < 0):
        raise ReferenceError("no sign change in [%s, %s]" % (lo, hi))
    side = 0
    for _ in range(400):
        if hi - lo <= rtol * abs(hi):
            break
        x = (lo * fhi - hi * flo) / (fhi - flo)
        if not lo < x < hi:  # regula falsi stalled at a bracket end: bisect once
            x = (lo + hi) / 2
        fx = f(x)
        if fx == 0:
            return x
        if (fx < 0) == (flo < 0):
            lo, flo = x, fx
            if side == -1:
                fhi /= 2
            side = -1
        else:
            hi, fhi = x, fx
            if side == 1:
                flo /= 2
            side = 1
    return (lo + hi) / 2


def quad(f, points):
    return mp.quad(f, points)


def load_integral(theta_s, n):
    """I_n(theta_s) = int_0^theta_s (cos t - cos theta_s)^n cos t dt: Eq. 3.9 is W = 2 b r C I_n."""
    c = mp.cos(theta_s)
    return quad(lambda t: max(mp.cos(t) - c, 0) ** n * mp.cos(t), [0, theta_s])


@dataclass
class Contact:
    W: float
    theta_s: float
    zs: float
    L: float
    minimal_imprint: bool
    forced: bool
    rigid: bool
    C: float          # sigma = C (cos theta - cos theta_s)^n
    n: float
    peak: float       # sigma(0)
    d: float          # kingpin ground offset, Eq. 3.17
    delta: float


def contact(soil, tractor, W, forced_sinkage=None):
    """model.md section 5: Bekker load balance, minimal imprint, rigid surface, forced sinkage."""
    with mp.workdps(WORKING_DPS):
        b, r, W_ = mp.mpf(tractor.b), mp.mpf(tractor.r), mp.mpf(W)
        imprint_angle = mp.asin(b / (2 * r))  # the contact is never shorter than b
        if soil.rigid:
            theta_s, n, minimal = imprint_angle, mp.mpf(0), True
            C = W_ / (b * 2 * r * mp.sin(theta_s))  # uniform pressure W/(b L)
        else:
            n = mp.mpf(soil.n)
            if forced_sinkage is not None:
                zs = mp.mpf(forced_sinkage)
                if not 0 < zs <= r:
                    raise ReferenceError("forced sinkage %s m outside (0, r]" % forced_sinkage)
                theta_s = mp.acos(1 - zs / r)
                C = None
            else:
                C = (mp.mpf(soil.k_c) / b + mp.mpf(soil.k_phi)) * r ** n
                capacity = 2 * b * r * C * load_integral(mp.pi / 2, n)
                if W_ > capacity:
                    raise ReferenceError("W = %s N exceeds what theta_s = 90 deg carries" % W)
                theta_s = bracketed_root(lambda t: 2 * b * r * C * load_integral(t, n) - W_,
                                         mp.mpf("1e-12"), mp.pi / 2, mp.mpf(10) ** (4 - WORKING_DPS))
            minimal = 2 * r * mp.sin(theta_s) < b
            if minimal:
                theta_s = imprint_angle
            if minimal or C is None:
                C = W_ / (2 * b * r * load_integral(theta_s, n))  # Eq. 3.9 still gives W
        zs = r * (1 - mp.cos(theta_s))
        peak = C * (1 - mp.cos(theta_s)) ** n
        delta = mp.mpf(tractor.delta)
        d = mp.mpf(tractor.e) + (r - zs) * mp.tan(delta)
        return Contact(W=float(W_), theta_s=float(theta_s), zs=float(zs),
                       L=float(2 * r * mp.sin(theta_s)), minimal_imprint=bool(minimal),
                       forced=forced_sinkage is not None and not soil.rigid, rigid=soil.rigid,
                       C=float(C), n=float(n), peak=float(peak), d=float(d), delta=float(delta))


def hegedus(soil):
    """D1, D2 of Eq. 3.16 (Hegedus): X_c = pi/4 - phi/2."""
    phi = mp.mpf(soil.phi)
    xc = mp.pi / 4 - phi / 2
    D1 = mp.cot(xc) + mp.tan(xc + phi)
    D2 = mp.cot(xc) + mp.cot(xc) ** 2 * mp.tan(phi)
    return D1, D2


def lateral_lever(X, t1, t2):
    """int_t1^t2 sqrt(X^2 + t^2) dt, from the antiderivative (t sqrt(X^2+t^2) + X^2 asinh(t/X))/2."""
    def F(t):
        if X == 0:
            return t * abs(t) / 2
        return (t * mp.sqrt(X * X + t * t) + X * X * mp.asinh(t / X)) / 2
    return F(t2) - F(t1)


GL3 = ((-mp.sqrt(mp.mpf(3) / 5), mp.mpf(5) / 9), (0, mp.mpf(8) / 9), (mp.sqrt(mp.mpf(3) / 5), mp.mpf(5) / 9))


@dataclass
class Torques:
    shear: float
    bulldozing: float
    rolling: float
    rolling_resistance: float
    lift_amplitude: float
    lift_law: str      # "sin(gamma/2)" (paper) or "sin(gamma)" (extended)


def torques(soil, tractor, k, preset="paper", wheel=None):
    """model.md section 6 for the contact k: magnitudes before cos(delta) and the sign."""
    if preset == "extended" and wheel is None:
        wheel = "rolling"
    with mp.workdps(WORKING_DPS):
        b, r = mp.mpf(tractor.b), mp.mpf(tractor.r)
        ts, C, n = mp.mpf(k.theta_s), mp.mpf(k.C), mp.mpf(k.n)
        d, W, delta = mp.mpf(k.d), mp.mpf(k.W), mp.mpf(k.delta)
        cos_ts = mp.cos(ts)
        mu = mp.mpf(soil.mu)

        def sigma(t):
            return C * max(mp.cos(t) - cos_ts, 0) ** n

        if soil.rigid:
            def tau(t):
                return mu * sigma(t)  # no soil failure on a rigid surface
            splits = [0, ts]
        else:
            c, tan_phi = mp.mpf(soil.c), mp.tan(mp.mpf(soil.phi))

            def tau(t):  # Eq. 3.12
                s = sigma(t)
                return min(mu * s, c + s * tan_phi)
            splits = [0, ts]
            if mu > tan_phi:
                sigma_star = c / (mu - tan_phi)  # where mu sigma = c + sigma tan(phi)
                if sigma(0) > sigma_star:
                    kink = bracketed_root(lambda t: sigma(t) - sigma_star, mp.mpf(0), ts,
                                          mp.mpf(10) ** (4 - WORKING_DPS))
                    splits = [0, kink, ts]

        if preset == "paper":
            shear = 2 * b * r * r * quad(lambda t: mp.sin(t) * tau(t), splits)  # Eq. 3.18, 3.20
        elif wheel == "rolling":  # twist about the contact centre
            shear = 2 * r * quad(lambda t: tau(t) * lateral_lever(r * mp.sin(t), -b / 2, b / 2), splits)
        elif wheel == "locked":  # scrub about the kingpin's ground point, y = -d
            shear = 2 * r * quad(lambda t: tau(t) * lateral_lever(r * mp.sin(t), d - b / 2, d + b / 2),
                                 splits)
        else:
            raise ValueError("wheel %r" % wheel)

        if soil.rigid:
            bulldozing = mp.mpf(0)  # nothing to bulldoze on a rigid surface
        else:
            D1, D2 = hegedus(soil)
            c, rho = mp.mpf(soil.c), mp.mpf(soil.rho_a)

            def R_b(z):  # Eq. 3.16, a force per unit width
                return D1 * (c * z + D2 * rho * z * z / 2)

            if preset == "paper":  # Eq. 3.19 literally
                def inner(t):
                    lo, hi = r - r * (mp.cos(t) - cos_ts), r
                    mid, half = (lo + hi) / 2, (hi - lo) / 2
                    return half * mp.fsum(w * (mid + half * x) * R_b((mid + half * x) * mp.cos(t) - r * cos_ts)
                                          for x, w in GL3)
                bulldozing = 2 * quad(lambda t: mp.sin(t) * inner(t), [0, ts])
            else:  # vertical strips
                bulldozing = 2 * quad(lambda t: r * mp.sin(t) * R_b(r * (mp.cos(t) - cos_ts)) * r * mp.cos(t),
                                      [0, ts])

        rolling_resistance = mp.mpf(0)
        if preset == "extended" and wheel == "rolling":
            if soil.rigid:
                rolling_resistance = mp.mpf(soil.f_r) * W
            else:
                zs, k_bekker = mp.mpf(k.zs), C / r ** n  # k = C / r^n (Bekker's compaction)
                rolling_resistance = b * k_bekker * zs ** (n + 1) / (n + 1)
        rolling = d * rolling_resistance

        if preset == "paper":
            lift, law = W * d * mp.sin(2 * delta), "sin(gamma/2)"        # Eq. 3.17
        else:
            lift, law = W * d / 2 * mp.sin(2 * delta), "sin(gamma)"     # exact, about the kingpin
        return Torques(shear=float(shear), bulldozing=float(bulldozing), rolling=float(rolling),
                       rolling_resistance=float(rolling_resistance), lift_amplitude=float(lift),
                       lift_law=law)


@dataclass
class TyreOutcome:
    """The flexible tyre's criterion (model.md section 11)."""
    p_g: float          # ground pressure p_i + p_c
    sigma_max: float    # the rigid wheel's peak pressure
    flat: bool          # the tyre flattened
    L_f: float          # the flat patch's length (None unless flat)


def flexible_contact(soil, tractor, W, p_g, forced_sinkage=None):
    """model.md section 11: (contact used, TyreOutcome). The rigid wheel first; where p_g is below
    its peak pressure (always on a rigid surface) the flat patch b x L_f at uniform p_g, written as
    a contact: C = p_g, n = 0, theta_s = asin(L_f / 2r), zs = z_0 = (p_g / k)^(1/n)."""
    rigid = contact(soil, tractor, W, forced_sinkage)
    if not (soil.rigid or p_g < rigid.peak):
        return rigid, TyreOutcome(p_g=p_g, sigma_max=rigid.peak, flat=False, L_f=None)
    with mp.workdps(WORKING_DPS):
        b, r, W_, pg = mp.mpf(tractor.b), mp.mpf(tractor.r), mp.mpf(W), mp.mpf(p_g)
        L = W_ / (b * pg)  # the whole load on the flat part
        if not L < 2 * r:
            raise ReferenceError("flat patch %s m not shorter than the diameter" % L)
        if soil.rigid:
            z0 = mp.mpf(0)
        else:
            k = mp.mpf(soil.k_c) / b + mp.mpf(soil.k_phi)
            if soil.n == 0:
                if not pg < k:
                    raise ReferenceError("n = 0 and p_g >= k: no sinkage")
                z0 = mp.mpf(0)
            else:
                z0 = (pg / k) ** (1 / mp.mpf(soil.n))
        delta = mp.mpf(tractor.delta)
        d = mp.mpf(tractor.e) + (r - z0) * mp.tan(delta)
        flat = Contact(W=float(W_), theta_s=float(mp.asin(L / (2 * r))), zs=float(z0), L=float(L),
                       minimal_imprint=False, forced=False, rigid=soil.rigid, C=float(pg), n=0.0,
                       peak=float(pg), d=float(d), delta=float(delta))
    return flat, TyreOutcome(p_g=p_g, sigma_max=rigid.peak, flat=True, L_f=float(L))


def flat_torques(soil, tractor, k, preset="paper", wheel=None):
    """model.md section 11: the torque terms over the flat patch |x| <= L/2, |y| <= b/2 of the
    contact k (from flexible_contact) at its uniform pressure k.C."""
    if preset == "extended" and wheel is None:
        wheel = "rolling"
    with mp.workdps(WORKING_DPS):
        b, L, p = mp.mpf(tractor.b), mp.mpf(k.L), mp.mpf(k.C)
        d, W, delta, z0 = mp.mpf(k.d), mp.mpf(k.W), mp.mpf(k.delta), mp.mpf(k.zs)
        mu = mp.mpf(soil.mu)
        tau = mu * p if soil.rigid else min(mu * p, mp.mpf(soil.c) + p * mp.tan(mp.mpf(soil.phi)))
        along = [-L / 2, 0, L / 2]
        if preset == "paper":
            shear = tau * b * quad(lambda x: abs(x), along)
        elif wheel == "rolling":  # lateral_lever wants |x|: its asinh(t/X) is odd in X
            shear = tau * quad(lambda x: lateral_lever(abs(x), -b / 2, b / 2), along)
        elif wheel == "locked":
            shear = tau * quad(lambda x: lateral_lever(abs(x), d - b / 2, d + b / 2), along)
        else:
            raise ValueError("wheel %r" % wheel)
        if soil.rigid:
            bulldozing = mp.mpf(0)
        else:
            D1, D2 = hegedus(soil)
            c, rho = mp.mpf(soil.c), mp.mpf(soil.rho_a)
            R_b = D1 * (c * z0 + D2 * rho * z0 * z0 / 2)
            bulldozing = quad(lambda x: abs(x) * R_b, along)  # strips at depth z_0, both presets
        rolling_resistance = mp.mpf(0)
        if preset == "extended" and wheel == "rolling":
            if soil.rigid:
                rolling_resistance = mp.mpf(soil.f_r) * W
            else:
                n, k_bekker = mp.mpf(soil.n), mp.mpf(soil.k_c) / b + mp.mpf(soil.k_phi)
                rolling_resistance = b * k_bekker * z0 ** (n + 1) / (n + 1)
        rolling = d * rolling_resistance
        if preset == "paper":
            lift, law = W * d * mp.sin(2 * delta), "sin(gamma/2)"
        else:
            lift, law = W * d / 2 * mp.sin(2 * delta), "sin(gamma)"
        return Torques(shear=float(shear), bulldozing=float(bulldozing), rolling=float(rolling),
                       rolling_resistance=float(rolling_resistance), lift_amplitude=float(lift),
                       lift_law=law)


def hub_torque(t, k, preset, gamma, gamma_dot, omega_eps):
    """Per side (model.md section 6): the torque the linkage supplies in +gamma, with the regularised
    direction sign s = tanh(gamma_dot / omega_eps). Returns (M, scale): scale is the sum of the
    magnitudes that make up M, which the error of M is proportional to."""
    s = math.tanh(gamma_dot / omega_eps)
    cd = math.cos(k.delta)
    if preset == "paper":
        lift = t.lift_amplitude * math.sin(gamma / 2)
        M = cd * (s * (t.shear + t.bulldozing) + lift)
    else:
        lift = t.lift_amplitude * math.sin(gamma)
        M = s * cd * (t.shear + t.bulldozing + t.rolling) + lift
    return M, abs(t.shear) + abs(t.bulldozing) + abs(t.rolling) + abs(lift)
