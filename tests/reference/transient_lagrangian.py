"""A Lagrangian reference for the whole transient preset on soil that remembers (model.md
sections 10 and 14), in numpy.

Written from model.md, not from the library (lib/src/terramechanics/transient/ and the shear
field): where the library keeps the plastic sinkage z_p and the shear displacement j on grids and
moves them from sample to sample, this follows individual SOIL POINTS FIXED ON THE GROUND. Each
point of a square ground lattice (spacing h, finer than the library's 2 cm memory cells and its
shear cells) carries its own history: z_p, the deepest the tread has pressed it, and j, its slip
path (a ground-frame vector, the integral of the tread's slip velocity over the time it has been
under stress). Nothing is advected, interpolated or re-mapped: a point only ever sees the tread
pass over it. The wheel's pose over the ground (contact centre C, heading psi) is closed form per
sample interval (`ChainMotion`: the vehicle's arc at the sample's yaw rate, the hub's angle
linear), and each interval is cut into sub-steps over which the tread moves at most h.

Per sub-step (t0 -> t1), with the points' wheel-frame places (x, y) at the end pose:
  * crossings: a point whose x changed sign (it passed under the axle) is pressed to the sinkage
    there, with the last s before the balance and the interpolated s after it;
  * the vertical balance sum sigma dA = W for the tread's sinkage s (brentq, bracketed from the last
    s): each point stands for its cell (h x h, as a square along the wheel's axes), and its stress
    is the cell's mean in closed form (`cell_stress`): the tread's depth z_t = s - rise(x) linear
    across the cell; loading (z_t > z_p at the point, or virgin soil) k max(z_t, 0)^n, unloading
    max(0, k P^n - K_e (z_p - z_t)) with the pressed depth P parallel to the tread across the cell
    (exact in the pit at rest). The two agree where z_t = z_p, so the balance is continuous in s,
    and a contact edge inside a cell moves it smoothly (a point rule locks onto the depths at which
    new points touch). Across the width, the share of the cell inside |y| <= b/2;
  * pressing: z_p := max(z_p, z_t) for the points under the tread;
  * the shear (model.md section 10): where sigma > 0, j += v_s dt with the slip of the tread over
    the ground point at mid-step, v_s = v_C + psi_dot z x (p - C) - omega r cos(theta) x_hat
    (sin theta = x/r), in the ground frame (a point not under stress keeps its j); the stress
    f = -tau_max(sigma) (1 - exp(-|j|/K_s)) j/|j| per tread area dA/cos(theta), tau_max = min(mu sigma,
    c + sigma tan phi) (mu sigma on a rigid surface);
  * the free wheel's omega: the root (brentq) of the shear's moment about the axle,
    sum f_x r cos(theta) dA = 0 (j is affine in omega within a sub-step); omega = 0 when locked;
  * the moments about the kingpin's ground point K = (0, -side d): M_sh = -sum((p - K) x f)_z; the
    rolling resistance R = sum sigma dA tan(theta) (the horizontal part of the normal stress, along
    -x_hat) and its moment M_roll; the bulldozing M_bu of model.md section 6/10's side faces at the
    tread's depth at the sides, by Gauss-Legendre along x with the sign of each face's lateral
    velocity regularised as section 10 writes; the hub torque cos(delta) (M_sh + M_roll + M_bu) +
    M_lift.

On a rigid surface (asphalt) there is no field: the static patch of section 5 (uniform pressure
over |x| <= r sin theta_s) carries the shear, tau_max = mu sigma, and R = f_r W.

Its error: first order in h where a contact edge or a fresh layer of soil crosses the lattice,
second order elsewhere; `run` is called twice by the tests (h and 2h, each with its sub-steps)
and the difference is taken as the finer run's error.
"""
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq


def rise(r, x):
    """The tread's height above its lowest point at x: r - sqrt(r^2 - x^2)."""
    return r - np.sqrt(np.maximum(r * r - x * x, 0.0))


def tread_reach(r, s):
    """Half the chord where the tread cuts the undisturbed surface at sinkage s."""
    return math.sqrt(max(0.0, s * (2 * r - s)))


@dataclass
class Wheel:
    """One wheel on one surface: the inputs of model.md sections 5, 6, 10, 14."""
    r: float
    b: float
    W: float
    rigid: bool
    mu: float
    # deformable soil
    k: float = 0.0          # sigma = k z^n on virgin soil (C/r^n of section 5)
    n: float = 1.0
    K_e: float = 0.0        # elastic unloading modulus, Pa/m
    c: float = 0.0
    tan_phi: float = 0.0
    D1: float = 0.0         # Hegedus, section 6
    D2: float = 0.0
    unit_weight: float = 0.0
    zs: float = 0.0         # section 5's sinkage: the start's pit
    # rigid surface
    xs: float = 0.0         # r sin theta_s: the static patch's half length
    f_r: float = 0.0
    # the transient preset
    K_s: float = 0.015
    d: float = 0.0          # kingpin ground offset
    side: int = 1           # +1 right wheel (K = (0, -d)), -1 left
    locked: bool = False
    omega_eps: float = 0.5 * math.pi / 180
    cos_delta: float = 1.0
    lift_amplitude: float = 0.0  # M_lift = lift_amplitude sin(gamma) (section 6's exact form)
    # which shear area: "tread" (dA / cos theta, section 6's r dtheta dy) or "projected"
    shear_area: str = "tread"

    @property
    def Ky(self):
        return -self.side * self.d


def wheel_from_contact(soil, tractor, k, K_s, K_e, side=1, locked=False, d=None, omega_eps_deg=0.5):
    """A Wheel from the reference catalogs' soil and tractor and section 5's contact k
    (tests/reference/terramechanics.py)."""
    import terramechanics
    d = k.d if d is None else d
    w = Wheel(r=tractor.r, b=tractor.b, W=k.W, rigid=soil.rigid, mu=soil.mu, K_s=K_s, d=d, side=side,
              locked=locked, omega_eps=omega_eps_deg * math.pi / 180, cos_delta=math.cos(tractor.delta),
              lift_amplitude=k.W * d / 2 * math.sin(2 * tractor.delta))
    if soil.rigid:
        w.xs, w.f_r = tractor.r * math.sin(k.theta_s), soil.f_r
    else:
        D1, D2 = terramechanics.hegedus(soil)
        w.k, w.n, w.K_e, w.c, w.tan_phi = k.C / tractor.r ** k.n, k.n, K_e, soil.c, math.tan(soil.phi)
        w.D1, w.D2, w.unit_weight, w.zs = float(D1), float(D2), soil.rho_a, k.zs
        w.xs = tractor.r * math.sin(k.theta_s)
    return w


class ChainMotion:
    """The wheel's pose over the ground as dutycycle-gen drives it (model.md section 10): per sample
    interval (t_{i-1}, t_i] the vehicle yaws at Omega_i = V_i tan((gamma_R + gamma_L)/2)/l (the
    hub angles at t_i) and drives at V_i, so the rear-axle centre O moves on an arc; the hub angle
    is linear between the samples (the secant rate). K = O + R(Theta)(l, side t/2), psi = Theta +
    gamma, C = K - R(psi)(0, Ky). Ground frame = the vehicle's frame at t_0, x forward, y right;
    R(a) turns x toward y."""

    def __init__(self, t, gamma_R, gamma_L, V, wheelbase, track, side, d):
        self.t = np.asarray(t, float)
        self.g = np.asarray(gamma_R if side > 0 else gamma_L, float)
        gm = 0.5 * (np.asarray(gamma_R, float) + np.asarray(gamma_L, float))
        self.V = np.asarray(V, float) * np.ones_like(self.t)
        self.l, self.side, self.Ky, self.track = wheelbase, side, -side * d, track
        self.Omega = self.V * np.tan(gm) / wheelbase
        self.Theta = np.zeros_like(self.t)
        self.O = np.zeros((self.t.size, 2))
        for i in range(1, self.t.size):
            dt = self.t[i] - self.t[i - 1]
            self.Theta[i] = self.Theta[i - 1] + self.Omega[i] * dt
            self.O[i] = self.O[i - 1] + self._arc(i, dt)

    def _arc(self, i, tau):
        """O's displacement over tau into interval i (ground frame)."""
        V, W, th = self.V[i], self.Omega[i], self.Theta[i - 1]
        a = W * tau
        if abs(a) < 1e-9:
            lx, ly = V * tau * (1 - a * a / 6), V * tau * (a / 2)
        else:
            lx, ly = V / W * math.sin(a), V / W * (1 - math.cos(a))
        c, s = math.cos(th), math.sin(th)
        return np.array([c * lx - s * ly, s * lx + c * ly])

    def pose(self, i, frac):
        """(Cx, Cy, psi) at t_{i-1} + frac (t_i - t_{i-1}) (i >= 1), or at t_0 for i = 0."""
        if i == 0:
            th, O, g = 0.0, self.O[0], self.g[0]
        else:
            tau = frac * (self.t[i] - self.t[i - 1])
            th = self.Theta[i - 1] + self.Omega[i] * tau
            O = self.O[i - 1] + self._arc(i, tau)
            g = self.g[i - 1] + frac * (self.g[i] - self.g[i - 1])
        c, s = math.cos(th), math.sin(th)
        kx, ky = self.l, self.side * self.track / 2
        K = O + np.array([c * kx - s * ky, s * kx + c * ky])
        psi = th + g
        cp, sp = math.cos(psi), math.sin(psi)
        return K[0] + sp * self.Ky, K[1] - cp * self.Ky, psi

    def hub_angle(self, i):
        return self.g[i]


def cell_stress(w, s, zp, kzp_n, rise_a, rise_b, rise_c):
    """The mean normal stress over each point's cell (see the module's docstring): z_t linear
    across the cell from s - rise_a to s - rise_b; loading where z_t(centre) > z_p or the soil is
    virgin (P = z_t, no gap), else unloading with the gap z_p - z_t(centre) and P = z_t + gap."""
    gap = zp - (s - rise_c)
    unloading = (gap > 0) & (zp > 0)
    gap = np.where(unloading, gap, 0.0)
    pa, pb = s - rise_a + gap, s - rise_b + gap
    lo, hi = np.minimum(pa, pb), np.maximum(pa, pb)
    drop = w.K_e * gap
    # P below which k P^n <= K_e gap (the stress has fallen to 0): the threshold on P
    with np.errstate(divide="ignore", invalid="ignore"):
        pstar = np.where(drop > 0, (drop / w.k) ** (1.0 / w.n), 0.0)
    u = np.maximum(np.maximum(lo, pstar), 0.0)
    n1 = w.n + 1.0
    span = hi - lo
    live = hi > u
    hi_p = np.maximum(hi, 0.0)
    integral = w.k * (hi_p ** n1 - u ** n1) / n1 - drop * (hi_p - u)
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = np.where(span > 1e-12 * np.maximum(hi_p, 1e-300), integral / span, 0.0)
    # a cell across which the depth does not change (under the axle): the point value
    mid = 0.5 * (lo + hi)
    point = np.where(mid > 0, w.k * np.maximum(mid, 0.0) ** w.n - drop, 0.0)
    point = np.maximum(point, 0.0)
    out = np.where(span > 1e-12 * np.maximum(hi_p, 1e-300), np.where(live, mean, 0.0), point)
    return np.maximum(out, 0.0)


@dataclass
class Sample:
    """The reference's outputs at a sample (the chain's sign conventions, model.md section 10)."""
    s: float = 0.0
    R: float = 0.0
    M_sh: float = 0.0
    M_roll: float = 0.0
    M_bu: float = 0.0
    M: float = 0.0
    mobilised: float = 0.0
    omega: float = 0.0
    W: float = 0.0


class Lagrangian:
    """One wheel's soil points and the run over a motion (see the module's docstring)."""

    def __init__(self, w, motion, h, s_cap=None, offset=(0.37, 0.29)):
        self.w, self.m, self.h = w, motion, h
        r, b = w.r, w.b
        # the deepest the lattice and the balance allow (the clay's one-sided arc lies deep: model.md section 10)
        self.s_cap = s_cap if s_cap is not None else (0.6 * r if not w.rigid else 0.0)
        reach = tread_reach(r, self.s_cap) if not w.rigid else w.xs
        self.extent = math.hypot(reach, b / 2) + 3 * h
        # The lattice covers every pose's reach (poses at the samples and halfway between).
        pts = [motion.pose(0, 0.0)] + [motion.pose(i, f) for i in range(1, motion.t.size) for f in (0.5, 1.0)]
        cx = np.array([p[0] for p in pts])
        cy = np.array([p[1] for p in pts])
        self.x0 = (math.floor((cx.min() - self.extent) / h) - 2 + offset[0]) * h
        self.y0 = (math.floor((cy.min() - self.extent) / h) - 2 + offset[1]) * h
        self.nx = int(math.ceil((cx.max() + self.extent - self.x0) / h)) + 4
        self.ny = int(math.ceil((cy.max() + self.extent - self.y0) / h)) + 4
        self.zp = np.zeros((self.nx, self.ny))
        self.jx = np.zeros((self.nx, self.ny))
        self.jy = np.zeros((self.nx, self.ny))
        self.s = w.zs
        self.max_gain = 0.02
        self.omega = 0.0
        self.pose = motion.pose(0, 0.0)
        if not w.rigid:  # section 5's pit under the start pose
            sl, X, Y = self._local(self.pose)
            inside = (np.abs(Y) < b / 2 + h / 2) & (np.abs(X) <= w.xs)
            z = self.zp[sl]
            z[inside] = np.maximum(0.0, w.zs - rise(r, X[inside]))

    # -- geometry ------------------------------------------------------------------------------
    def _local(self, pose):
        """The lattice block around the pose and its points' wheel-frame coordinates."""
        Cx, Cy, psi = pose
        h, E = self.h, self.extent
        i0 = max(0, int(math.floor((Cx - E - self.x0) / h)))
        i1 = min(self.nx, int(math.ceil((Cx + E - self.x0) / h)) + 1)
        j0 = max(0, int(math.floor((Cy - E - self.y0) / h)))
        j1 = min(self.ny, int(math.ceil((Cy + E - self.y0) / h)) + 1)
        if i0 == 0 or j0 == 0 or i1 == self.nx or j1 == self.ny:
            raise ValueError("the tread left the reference's lattice")
        gx = (self.x0 + h * np.arange(i0, i1))[:, None] - Cx
        gy = (self.y0 + h * np.arange(j0, j1))[None, :] - Cy
        c, s = math.cos(psi), math.sin(psi)
        X = c * gx + s * gy
        Y = -s * gx + c * gy
        return (slice(i0, i1), slice(j0, j1)), X, Y

    def _reach_bound(self):
        """Where a point can carry stress this sub-step: the tread's reach at the last sinkage plus
        the most the balance may add (`_balance` refuses more)."""
        if self.w.rigid:
            return self.w.xs
        return tread_reach(self.w.r, min(self.w.r, self.s + self.max_gain))

    # -- the balance ---------------------------------------------------------------------------
    def _balance(self, zp, ra, rb, rc, area):
        w = self.w
        kzp = w.k * np.maximum(zp, 0.0) ** w.n

        def load(s):
            return float(np.sum(cell_stress(w, s, zp, kzp, ra, rb, rc) * area)) - w.W

        step = 2e-4
        lo, hi = max(0.0, self.s - step), self.s + step
        flo, fhi = load(lo), load(hi)
        while flo > 0:
            if lo == 0.0:
                raise ValueError("no sinkage carries less than W")
            step *= 2
            lo = max(0.0, lo - step)
            flo = load(lo)
        while fhi < 0:
            step *= 2
            hi += step
            if hi > self.s_cap or hi > self.s + self.max_gain:
                raise ValueError("the wheel sinks past the reference's cap %.3f m, or by more than %g m "
                                 "in a sub-step" % (self.s_cap, self.max_gain))
            fhi = load(hi)
        return brentq(load, lo, hi, xtol=1e-13, rtol=1e-13, maxiter=200)

    # -- one sub-step --------------------------------------------------------------------------
    def substep(self, i, f0, f1, gamma_rate):
        w, h, r, b = self.w, self.h, self.w.r, self.w.b
        p0, p1, pm = self.m.pose(i, f0), self.m.pose(i, f1), self.m.pose(i, 0.5 * (f0 + f1))
        dt = (f1 - f0) * (self.m.t[i] - self.m.t[i - 1])
        sl, X, Y = self._local(p1)
        _, X0, _ = self._local_at(sl, p0)
        _, Xm, Ym = self._local_at(sl, pm)
        zp = self.zp[sl]
        jx, jy = self.jx[sl], self.jy[sl]
        s_last = self.s
        near = (np.abs(Y) < b / 2 + h) & (np.abs(X) < self._reach_bound() + h)
        Xn, Yn = X[near], Y[near]
        wy = np.clip((b / 2 - np.abs(Yn)) / h + 0.5, 0.0, 1.0)
        area = h * h * wy
        # the points pressed: every cell the tread covers in part (a cell across a rut's wall, its
        # centre outside, is pressed where it is covered: left virgin it would load again behind the
        # axle, a rear-facing stress the rut does not have)
        under = wy > 0
        if w.rigid:
            # the static patch as a cell mean along x too: the share of the cell inside |x| <= xs
            wx = np.clip((w.xs - np.abs(Xn)) / h + 0.5, 0.0, 1.0)
            sigma = np.where(wy > 0, w.W / (b * 2 * w.xs), 0.0) * wx
            s_new = 0.0
        else:
            ra, rb, rc = rise(r, Xn - h / 2), rise(r, Xn + h / 2), rise(r, Xn)
            X0n = X0[near]
            crossed = under & (X0n * Xn < 0)
            zpn = zp[near]
            zpn = np.where(crossed, np.maximum(zpn, s_last), zpn)  # pressed on the way, before the balance
            self.s = s_new = self._balance(zpn, ra, rb, rc, area)
            kzp = w.k * np.maximum(zpn, 0.0) ** w.n
            sigma = cell_stress(w, s_new, zpn, kzp, ra, rb, rc)
            pressed = np.where(under & (np.abs(Xn) < r), np.maximum(zpn, s_new - rc), zpn)
            frac = np.where(crossed, X0n / np.where(crossed, X0n - Xn, 1.0), 0.0)
            pressed = np.where(crossed, np.maximum(pressed, s_last + (s_new - s_last) * frac), pressed)
            zp[near] = pressed
        # the shear: j += v_s dt where sigma > 0, v_s at mid-step in the ground frame
        live = sigma > 0
        cos_t_end = np.sqrt(np.maximum(0.0, 1 - (Xn / r) ** 2))
        dA = area if w.shear_area == "projected" else area / np.maximum(cos_t_end, 1e-12)
        sig = sigma
        if w.rigid:
            tau = w.mu * sig
        else:
            tau = np.minimum(w.mu * sig, w.c + sig * w.tan_phi) * (sig > 0)
        T = tau * dA
        Cx0, Cy0, psi0 = p0
        Cx1, Cy1, psi1 = p1
        Cxm, Cym, psim = pm
        vCx, vCy = (Cx1 - Cx0) / dt, (Cy1 - Cy0) / dt
        psid = (psi1 - psi0) / dt
        Xmn, Ymn = Xm[near], Ym[near]
        cm, sm = math.cos(psim), math.sin(psim)
        # ground-frame offset of the point from C at mid-step
        gx, gy = cm * Xmn - sm * Ymn, sm * Xmn + cm * Ymn
        vx, vy = vCx - psid * gy, vCy + psid * gx
        roll = -r * np.sqrt(np.maximum(0.0, 1 - (Xmn / r) ** 2)) * dt  # d(v_s dt)/d omega along the heading
        ax = jx[near] + np.where(live, vx * dt, 0.0)
        ay = jy[near] + np.where(live, vy * dt, 0.0)
        bx = np.where(live, roll * cm, 0.0)
        by = np.where(live, roll * sm, 0.0)
        c1, s1 = math.cos(psi1), math.sin(psi1)
        inv_K = 1.0 / w.K_s

        def fields(om):
            ux, uy = ax + om * bx, ay + om * by
            q = np.hypot(ux, uy)
            g = -np.expm1(-q * inv_K)
            with np.errstate(divide="ignore", invalid="ignore"):
                G = np.where(q > 0, g / np.where(q > 0, q, 1.0), 0.0)
            # to the end pose's wheel frame
            jxw, jyw = c1 * ux + s1 * uy, -s1 * ux + c1 * uy
            return jxw, jyw, q, g, G

        def axle(om):  # the shear's moment about the axle, / (-r)
            jxw, _, _, _, G = fields(om)
            return float(np.sum(T * G * jxw * cos_t_end))

        omega = 0.0
        if not w.locked and np.any(T > 0) and dt > 0:
            guess = self.omega if self.omega != 0.0 else (c1 * vCx + s1 * vCy) / r
            scale = max(abs(guess), w.K_s / (r * dt), 1e-6)
            lo, hi = guess - 0.1 * scale, guess + 0.1 * scale
            flo, fhi = axle(lo), axle(hi)
            for _ in range(80):
                if flo * fhi <= 0:
                    break
                width = hi - lo
                lo, hi = lo - width, hi + width
                flo, fhi = axle(lo), axle(hi)
            else:
                raise ValueError("no free-wheel root")
            omega = brentq(axle, lo, hi, xtol=1e-14 * scale, rtol=1e-14, maxiter=200)
        self.omega = omega
        ux, uy = ax + omega * bx, ay + omega * by
        jx[near], jy[near] = ux, uy
        jxw, jyw, q, g, G = fields(omega)
        Ky = w.Ky
        M_sh = float(np.sum(T * G * (Xn * jyw - (Yn - Ky) * jxw)))
        cap = float(np.sum(T))
        mobilised = float(np.sum(T * g)) / cap if cap > 0 else 0.0
        self.pose = p1
        out = Sample(s=self.s, M_sh=M_sh, mobilised=mobilised, omega=omega)
        out.W = float(np.sum(sigma * area))
        vKy = -s1 * vCx + c1 * vCy  # the kingpin's lateral velocity in the wheel frame (= C's)
        if w.rigid:
            out.R = w.f_r * w.W
            out.M_roll = Ky * out.R * (math.tanh(omega * r / (w.omega_eps * w.d)) if w.d > 0 else 0.0)
            out.M_bu = 0.0
        else:
            rb_, ra_ = rise(r, Xn + h / 2), rise(r, Xn - h / 2)
            horizontal = sigma * (rb_ - ra_) * h * wy  # along -x_hat
            out.R = float(np.sum(horizontal))
            # the soil's moment of -horizontal x_hat about K is sum (y - Ky) horizontal; the linkage's
            # torque its opposite
            out.M_roll = -float(np.sum((Yn - Ky) * horizontal))
            out.M_bu = self.bulldozing(vKy, psid)
        out.M = w.cos_delta * (out.M_sh + out.M_roll + out.M_bu) + w.lift_amplitude * math.sin(
            self.m.g[i - 1] + f1 * (self.m.g[i] - self.m.g[i - 1]))
        return out

    def _local_at(self, sl, pose):
        Cx, Cy, psi = pose
        h = self.h
        gx = (self.x0 + h * np.arange(sl[0].start, sl[0].stop))[:, None] - Cx
        gy = (self.y0 + h * np.arange(sl[1].start, sl[1].stop))[None, :] - Cy
        c, s = math.cos(psi), math.sin(psi)
        return sl, c * gx + s * gy, -s * gx + c * gy

    def bulldozing(self, vKy, psid, nodes=48):
        """Section 6/10's side faces at the tread's depth z(x) = s - rise(x) >= 0 along |x| <= reach:
        int x R_b(z(x)) tanh((v_K,y + psi_dot x)/(omega_eps |x|)) dx, Gauss-Legendre on each side
        of the axle (and of the point where a face's lateral velocity changes sign)."""
        w = self.w
        a = tread_reach(w.r, self.s)
        if a == 0:
            return 0.0
        xg, wg = np.polynomial.legendre.leggauss(nodes)
        breaks = [-a, 0.0, a]
        if psid != 0:
            x_star = -vKy / psid
            if -a < x_star < a and x_star != 0:
                breaks.append(x_star)
        breaks = sorted(breaks)
        total = 0.0
        for lo, hi in zip(breaks, breaks[1:]):
            x = (lo + hi) / 2 + (hi - lo) / 2 * xg
            z = np.maximum(self.s - rise(w.r, x), 0.0)
            Rb = w.D1 * (w.c * z + w.D2 * w.unit_weight * z * z / 2)
            sign = np.tanh((vKy + psid * x) / (w.omega_eps * np.abs(x)))
            total += float(np.sum(wg * x * Rb * sign)) * (hi - lo) / 2
        return total

    def run(self, samples_out, max_move=None):
        """Runs the motion's intervals 1..N; returns the Sample at each index in samples_out (0 the
        start at rest in the pit, after its balance)."""
        w, m = self.w, self.m
        max_move = self.h if max_move is None else max_move
        want = set(samples_out)
        results = {}
        if 0 in want:
            results[0] = self.start()
        corner = self.extent
        last = max(samples_out)
        for i in range(1, last + 1):
            p0, p1 = m.pose(i, 0.0), m.pose(i, 1.0)
            move = math.hypot(p1[0] - p0[0], p1[1] - p0[1]) + abs(p1[2] - p0[2]) * corner
            n = max(1, int(math.ceil(move / max_move)))
            for k in range(n):
                out = self.substep(i, k / n, (k + 1) / n, None)
            if i in want:
                results[i] = out
        return [results[i] for i in samples_out]

    def start(self):
        """The first sample: the balance in section 5's pit at rest (no shear)."""
        w = self.w
        out = Sample()
        if w.rigid:
            out.R, out.W = w.f_r * w.W, w.W
            return out
        sl, X, Y = self._local(self.pose)
        h, r, b = self.h, w.r, w.b
        near = (np.abs(Y) < b / 2 + h) & (np.abs(X) < self._reach_bound() + h)
        Xn, Yn = X[near], Y[near]
        wy = np.clip((b / 2 - np.abs(Yn)) / h + 0.5, 0.0, 1.0)
        area = h * h * wy
        ra, rb, rc = rise(r, Xn - h / 2), rise(r, Xn + h / 2), rise(r, Xn)
        zpn = self.zp[sl][near]
        self.s = self._balance(zpn, ra, rb, rc, area)
        sigma = cell_stress(w, self.s, zpn, w.k * np.maximum(zpn, 0) ** w.n, ra, rb, rc)
        out.s, out.W = self.s, float(np.sum(sigma * area))
        out.R = float(np.sum(sigma * (rb - ra) * h * wy))
        return out
