"""A second, independent Lagrangian reference for the transient shear contact on a STATIC patch,
in numpy: used by tests/cli/test_transient_rolling.py to check tests/reference/
transient_lagrangian.py on a rigid surface (asphalt), where the patch does not move (model.md
section 14: rigid surfaces keep section 10's static patch), by a different method (closed-form
entry angles and path integrals instead of soil points on a lattice). It was written for section
10's former lambda blend of the patch toward a rolled arc, which the transient preset no longer
uses on soil; only its static patch (lambda = 0 on a rigid surface) is used now.

Written from model.md section 10, not from the library's Eulerian field
(lib/src/terramechanics/transient_shear.cpp): instead of a field on a grid advected from step to
step, it follows the soil element that is now at each quadrature point back along its path
through the contact to where it entered, and sums the slip it took on the way.

For inputs held constant in the wheel frame (a standing pivot: v_K = 0, the soil turns about the
kingpin's ground point K; a wheel at a held hub angle on a turning vehicle: it turns about the
turn centre) the soil moves through the wheel frame as a rigid rotation about a fixed point P0
at the rate -psi_dot, so the element now at p was at P0 + R(s a)(p - P0) when the wheel had
turned a (s = sign psi_dot) less. With the slip of model.md section 10,
v_s = v_K + psi_dot z x (p - K) - omega r cos(theta) x = psi_dot z x (p - P0) - omega r cos(theta) x,
the history integral j = int R(-psi_dot (t - t')) v_s dt' over the time in contact splits in

  j_rot  = s a_in z x (p - P0)                        (exact: rotations commute with z x)
  j_roll = -sum_m nu_m int_{step m} r cos(theta(a)) (cos a, -s sin a) da

with a_in = min(entry angle, angle turned since the start) and nu_m the wheel's roll angle per
angle turned over step m. The entry angle is where the element's circle crosses the edge of the
patch (closed form); the roll integrals are fixed per quadrature point and step (Gauss-Legendre
on each step, and on the part of a step after the entry), so a step costs one matrix-vector
product. The free wheel's nu_n is the root (brentq) of the tread's moment about the axle,
sum f_x r cos(theta) dA = 0, at the end of the step; lambda follows as d(lambda) = d(roll) r/L_s
(model.md section 10) and the stress of a step uses the lambda at its start, as the preset.

The patch: sigma = (1 - |lambda|) sigma_s + |lambda| sigma_f (sigma_f mirrored for lambda < 0),
tau = min(mu sigma, c + sigma tan phi), integrated over the tread area r dtheta dy by composite
Gauss-Legendre between the patch edges (-theta_s, 0, theta_s, theta_f). The leading arc: theta_f
a bracketed root of W = b r C I_n(theta_f) with Bekker's C = (k_c/b + k_phi) r^n (mpmath).

The part a sinkage field will reuse is `History` (the soil's paths, entry angles, slip
integrals): it takes the support rectangle and the point quadrature, not the pressure.

Limits: inputs constant in the wheel frame, the wheel turning one way (monotone), and 0 <= |lambda|
< 1 (the patch's support, the union of both patches, then does not change after the start).
Its error: the angle step (first order in nu's steps; estimated by halving) and the quadrature
(estimated by doubling the panels); `rolling_run` returns both estimates.
"""
import math

import mpmath as mp
import numpy as np
from scipy.optimize import brentq

import terramechanics


def gauss_legendre(n):
    x, w = np.polynomial.legendre.leggauss(n)
    return x, w


def composite_nodes(a, b, panels, order):
    """Composite Gauss-Legendre on [a, b]: nodes and weights."""
    x, w = gauss_legendre(order)
    edges = np.linspace(a, b, panels + 1)
    lo, hi = edges[:-1, None], edges[1:, None]
    nodes = (lo + hi) / 2 + (hi - lo) / 2 * x[None, :]
    weights = (hi - lo) / 2 * w[None, :] * np.ones_like(nodes)
    return nodes.ravel(), weights.ravel()


def rolling_arc_angle(soil, tractor, W):
    """theta_f of model.md section 10's leading arc: W = b r C I_n(theta_f), C Bekker's."""
    with mp.workdps(terramechanics.WORKING_DPS):
        b, r, n = mp.mpf(tractor.b), mp.mpf(tractor.r), mp.mpf(soil.n)
        C = (mp.mpf(soil.k_c) / b + mp.mpf(soil.k_phi)) * r ** n
        theta_f = terramechanics.bracketed_root(lambda t: b * r * C * terramechanics.load_integral(t, n) - W,
                                                mp.mpf("1e-12"), mp.pi / 2, mp.mpf(10) ** (4 - terramechanics.WORKING_DPS))
        return float(theta_f), float(C)


class Patch:
    """The blended pressure and shear limit of model.md section 10 (rolling forward for lam > 0)."""

    def __init__(self, soil, tractor, k):
        self.soil, self.r, self.b = soil, tractor.r, tractor.b
        self.theta_s, self.C_s, self.n = k.theta_s, k.C, k.n
        self.L_s = k.L
        self.rigid = soil.rigid
        if self.rigid:
            self.theta_f, self.C_f = 0.0, 0.0
        else:
            self.theta_f, self.C_f = rolling_arc_angle(soil, tractor, k.W)

    def sigma(self, theta, lam):
        cs, cf = math.cos(self.theta_s), math.cos(self.theta_f)
        c = np.cos(theta)
        static = self.C_s * np.maximum(c - cs, 0.0) ** self.n * (np.abs(theta) <= self.theta_s)
        if lam == 0.0 or self.rigid:
            return static
        forward = theta * math.copysign(1.0, lam)
        arc = self.C_f * np.maximum(c - cf, 0.0) ** self.n * ((forward > 0) & (forward <= self.theta_f))
        return (1 - abs(lam)) * static + abs(lam) * arc

    def tau(self, theta, lam):
        s = self.sigma(theta, lam)
        if self.rigid:
            return self.soil.mu * s
        return np.minimum(self.soil.mu * s, self.soil.c + s * math.tan(self.soil.phi)) * (s > 0)

    def linear(self):
        """True where tau is mu sigma throughout (no kink of the min() inside the patch)."""
        return self.rigid or self.soil.c == 0 or self.soil.mu <= math.tan(self.soil.phi)

    def support(self, direction):
        """The x range of the union of the static patch and the arc rolled toward `direction`."""
        xs = self.r * math.sin(self.theta_s)
        if self.rigid or direction == 0:
            return -xs, xs
        xf = self.r * math.sin(self.theta_f)
        return (-xs, max(xs, xf)) if direction > 0 else (-max(xs, xf), xs)

    def quadrature(self, direction, panels, order=6):
        """Nodes (theta, y) and tread-area weights r dtheta dy over the support: composite
        Gauss-Legendre between the patch edges (the pressure's edges and the arc's jump at 0)."""
        edges = {-self.theta_s, 0.0, self.theta_s}
        if not self.rigid and direction != 0:
            edges.add(direction * self.theta_f)
        edges = sorted(edges)
        lo, hi = edges[0], edges[-1]
        th, wt = [], []
        for a, b in zip(edges, edges[1:]):
            if b - a > 1e-15 and a >= lo and b <= hi:
                n, w = composite_nodes(a, b, panels, order)
                th.append(n), wt.append(w)
        th, wt = np.concatenate(th), np.concatenate(wt)
        y, wy = composite_nodes(-self.b / 2, self.b / 2, panels, order)
        T, Y = np.meshgrid(th, y, indexing="ij")
        W = self.r * wt[:, None] * wy[None, :]
        return T.ravel(), Y.ravel(), W.ravel()


def entry_angle(px, py, P0, rect, s):
    """The angle a > 0 back along the circle about P0 (the element was at P0 + R(s a)(p - P0))
    to where the element now at p crossed into the rectangle x0 <= x <= x1, |y| <= B: the first
    crossing of a side's line going back from inside is a crossing of the boundary."""
    x0, x1, B = rect
    qx, qy = px - P0[0], py - P0[1]
    rho = np.hypot(qx, qy)
    phi0 = np.arctan2(qy, qx)
    best = np.full(px.shape, np.inf)

    def consider(phi, valid):
        a = np.mod(s * (phi - phi0), 2 * np.pi)
        ok = valid & (a > 1e-13)
        np.minimum(best, np.where(ok, a, np.inf), out=best)

    for X in (x0, x1):
        c = (X - P0[0]) / rho
        valid = np.abs(c) <= 1
        a = np.arccos(np.clip(c, -1, 1))
        consider(a, valid), consider(-a, valid)
    for Y in (-B, B):
        sn = (Y - P0[1]) / rho
        valid = np.abs(sn) <= 1
        a = np.arcsin(np.clip(sn, -1, 1))
        consider(a, valid), consider(np.pi - a, valid)
    return best


class History:
    """The soil elements now at the quadrature points, followed back through the contact: their
    entry angles and the roll integrals per step (see the module's docstring)."""

    def __init__(self, px, py, cos_theta_of_x, P0, rect, s, step, steps, order=3):
        self.px, self.py, self.P0, self.s, self.step = px, py, P0, s, step
        qx, qy = px - P0[0], py - P0[1]
        self.entry = entry_angle(px, py, P0, rect, s)
        # z x (p - P0) per unit angle: the rotation's slip.
        self.rot_x, self.rot_y = -s * qy, s * qx
        rho, phi0 = np.hypot(qx, qy), np.arctan2(qy, qx)
        xg, wg = gauss_legendre(order)
        # [step, point]: a step's row is contiguous, so that the sum over the steps is one
        # matrix-vector product over a contiguous block.
        self.Gx = np.zeros((steps, px.size))
        self.Gy = np.zeros((steps, px.size))
        for m in range(steps):
            lo = m * step
            hi = np.minimum((m + 1) * step, self.entry)
            live = hi > lo
            if not live.any():
                break
            half = np.where(live, (hi - lo) / 2, 0.0)
            mid = lo + half
            for xk, wk in zip(xg, wg):
                a = mid + half * xk
                x = P0[0] + rho * np.cos(phi0 + s * a)
                f = cos_theta_of_x(x) * half * wk
                self.Gx[m] += f * np.cos(a)
                self.Gy[m] -= f * s * np.sin(a)

    def field(self, n, nu):
        """j at the end of step n (1-based) for the roll rates nu[0..n-1] of steps 1..n."""
        turned = np.minimum(self.entry, n * self.step)
        back = nu[n - 1::-1]  # step n is the last (m = 0 back)
        jx = self.rot_x * turned - back @ self.Gx[:n]
        jy = self.rot_y * turned - back @ self.Gy[:n]
        return jx, jy


def rolling_run(soil, tractor, k, ks, side, P0, v_cx, checkpoints, step, panels, order=6):
    """A free wheel whose soil turns about P0 (wheel frame) from rest on the static patch, through
    `checkpoints` (angles turned, rad; signed, one sign). Returns per checkpoint
    (M_sh about K [N m], mobilised fraction, lambda, nu) by linear interpolation between steps.
    side: +1 right wheel (K = (0, -d)), -1 left. v_cx: the contact centre's forward speed per unit
    psi_dot sign, whose sign is the way the wheel rolls (model.md section 10: omega r ~ v_C.x)."""
    patch = Patch(soil, tractor, k)
    s = 1 if checkpoints[-1] > 0 else -1
    total = max(abs(c) for c in checkpoints)
    steps = int(math.ceil(total / step)) + 1
    direction = 0 if patch.rigid else (1 if v_cx > 0 else -1)
    x0, x1 = patch.support(direction)
    T, Y, W = patch.quadrature(direction, panels, order)
    r = patch.r
    X = r * np.sin(T)
    cos_t = np.cos(T)
    Ky = -side * k.d
    hist = History(X, Y, lambda x: r * np.sqrt(np.maximum(0.0, 1 - (x / r) ** 2)), P0,
                   (x0, x1, patch.b / 2), s, step, steps)
    nu = np.zeros(steps)
    lam = 0.0
    out = [(0.0, 0.0, 0.0, 0.0)]
    for n in range(1, steps + 1):
        tau = patch.tau(T, lam) * W
        base_x, base_y = hist.field(n, np.concatenate([nu[:n - 1], [0.0]]))
        gx, gy = hist.Gx[0], hist.Gy[0]

        def stress(v):
            jx, jy = base_x - v * gx, base_y - v * gy
            q = np.hypot(jx, jy)
            g = -np.expm1(-q / ks)
            unit = np.where(q > 0, 1 / np.where(q > 0, q, 1), 0.0)
            return jx, jy, q, g, unit

        def axle(v):  # the tread's shear moment about the axle, up to the factor -r
            jx, jy, q, g, unit = stress(v)
            return np.sum(tau * g * jx * unit * cos_t)

        guess = nu[n - 2] if n > 1 else v_cx / r
        lo, hi = guess - 0.05 - abs(guess), guess + 0.05 + abs(guess)
        for _ in range(60):
            if axle(lo) > 0 > axle(hi) or axle(lo) < 0 < axle(hi):
                break
            lo, hi = lo - (hi - lo), hi + (hi - lo)
        v = brentq(axle, lo, hi, xtol=1e-15, rtol=1e-15, maxiter=200)
        nu[n - 1] = v
        jx, jy, q, g, unit = stress(v)
        # M_sh = -sum((p - K) x f)_z dA, f = -tau g j/|j|.
        M = np.sum(tau * g * unit * (X * jy - (Y - Ky) * jx))
        mob = np.sum(tau * g) / np.sum(tau)
        if not patch.rigid:
            lam = lam + v * step * r / patch.L_s
        if not abs(lam) < 1:
            raise ValueError("the patch blend reached %g: the reference holds for |lambda| < 1" % lam)
        out.append((M, mob, lam, v))
    result = []
    for c in checkpoints:
        u = abs(c) / step
        i = int(u)
        f = u - i
        a, b = out[i], out[min(i + 1, len(out) - 1)]
        result.append(tuple(a[j] + f * (b[j] - a[j]) for j in range(4)))
    return result, patch, direction
