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

Per sub-step (t0 -> t1), with the points' wheel-frame places (x, y) at both ends:
  * the vertical balance sum sigma dA = W for the tread's sinkage s (safeguarded Newton from the
    last s on the closed-form derivative): each point stands for its cell (h x h, a square along
    the wheel's axes), and its stress is the cell's mean in closed form (`CellStress`): the
    tread's depth z_t = s - rise(x) linear across the cell; loading (z_t > z_p at the point, or
    virgin soil) k max(z_t, 0)^n, unloading max(0, k P^n - K_e (z_p - z_t)) with the pressed depth
    P parallel to the tread across the cell (exact in the pit at rest). The two agree where
    z_t = z_p, so the balance is continuous in s, and a contact edge inside a cell moves it
    smoothly (a point rule locks onto the depths at which new points touch). Across the width,
    the share of the cell inside |y| <= b/2;
  * pressing: z_p := max(z_p, the deepest the tread reached at the point over the sub-step)
    (`path_max`: s and x linear over it; a point that passed under the axle peaks inside the
    sub-step), with the last s before the balance and with s interpolated after it;
  * the shear (model.md section 10): j += v_s dt over the part of the sub-step the point's cell is
    under stress (`_margin`, `positive_part`), with the slip of the tread over the ground point at
    mid-step, v_s = v_C + psi_dot z x (p - C) - omega r cos(theta) x_hat (sin theta = x/r), in the
    ground frame (a point not under stress keeps its j, as model.md section 14 says); the stress
    f = -tau_max(sigma) (1 - exp(-|j|/K_s)) j/|j| per tread area dA/cos(theta) (section 6's
    r dtheta dy), tau_max = min(mu sigma, c + sigma tan phi) (mu sigma on a rigid surface);
  * the free wheel's omega: the root (`_free_wheel`, safeguarded Newton) of the shear's moment
    about the axle, sum f_x r cos(theta) dA = 0 (j is affine in omega within a sub-step; the roll
    over the sub-step is the mean of omega at its ends); omega = 0 when locked;
  * the moments about the kingpin's ground point K = (0, -side d): M_sh = -sum((p - K) x f)_z; the
    rolling resistance R = sum sigma dA tan(theta) (the horizontal part of the normal stress, along
    -x_hat) and its moment about K, M_roll = -sum (y - K_y) sigma dA tan(theta); the bulldozing M_bu
    of model.md section 6/10's side faces at the tread's depth at the sides, z = s - rise(x), by
    Gauss-Legendre along x with the sign of each face's lateral velocity regularised as section
    10 writes; the hub torque cos(delta) (M_sh + M_roll + M_bu) + M_lift (section 6's exact lift).

On a rigid surface (asphalt) there is no field: the static patch of section 5 (uniform pressure
over |x| <= r sin theta_s) carries the shear, tau_max = mu sigma, R = f_r W and M_roll = K_y R
tanh(omega r/(omega_eps d)) as section 10.

Its error: first order in h where a contact edge or a fresh layer of soil crosses the lattice,
second order elsewhere (measured: a roll-out's M_sh at h = 10, 5, 2.5 mm changes by 0.58 and
0.28 N m, its s and R by < 3e-4); the tests call `run` twice (h and 2h, each with its sub-steps)
and take the difference as the finer run's error.
"""
import functools
import math
from dataclasses import dataclass

import numpy as np


@functools.lru_cache(maxsize=None)
def gauss_legendre(n):
    return np.polynomial.legendre.leggauss(n)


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
        # section 5's rigid patch: the chord's depth zs reported as the sinkage
        w.xs, w.f_r, w.zs = tractor.r * math.sin(k.theta_s), soil.f_r, k.zs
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

    def at(self, T):
        """(interval i, fraction) of the time T (t_0 <= T <= t_N)."""
        i = int(np.searchsorted(self.t, T, side="left"))
        if i == 0:
            return 0, 0.0
        i = min(i, self.t.size - 1)
        return i, (T - self.t[i - 1]) / (self.t[i] - self.t[i - 1])

    def pose_at(self, T):
        return self.pose(*self.at(T))

    def gamma_at(self, T):
        i, f = self.at(T)
        return self.g[0] if i == 0 else self.g[i - 1] + f * (self.g[i] - self.g[i - 1])


class CellStress:
    """The mean normal stress over each point's cell as a function of the tread's sinkage s (see
    the module's docstring), and its derivative in s, for one sub-step's points: z_t linear across
    the cell from s - rise_a to s - rise_b; loading where z_t(centre) > z_p or the soil is virgin,
    k max(z_t, 0)^n; else unloading, max(0, k P^n - K_e gap) with the gap z_p - z_t(centre) and
    P = z_t + gap = z_p - (rise - rise_c), which does not depend on s. Closed form per cell: the
    integral of a power of a linear depth, split where the stress reaches zero."""

    def __init__(self, w, zp, rise_a, rise_b, rise_c):
        self.w, self.zp, self.rc = w, zp, rise_c
        self.ra, self.rb = rise_a, rise_b
        self.span = np.abs(rise_b - rise_a)
        self.flat = self.span <= 1e-13  # a cell across which the depth does not change
        self.pressed = zp > 0
        pa, pb = zp - (rise_a - rise_c), zp - (rise_b - rise_c)
        self.p_lo, self.p_hi = np.minimum(pa, pb), np.maximum(pa, pb)
        n1 = w.n + 1.0
        self.p_hi_pos = np.maximum(self.p_hi, 0.0)
        self.p_hi_n1 = self.p_hi_pos ** n1
        self.inv_span = 1.0 / np.where(self.flat, 1.0, self.span)

    def loading(self, s):
        return ~self.pressed | (s - self.rc > self.zp)

    def __call__(self, s):
        """(sigma, d sigma/d s) per cell at sinkage s."""
        w, n, n1 = self.w, self.w.n, self.w.n + 1.0
        sigma = np.zeros_like(self.zp)
        slope = np.zeros_like(self.zp)
        L = self.loading(s)
        # loading: the mean of k max(z, 0)^n for z linear from s - rise_a to s - rise_b
        za, zb = s - self.ra[L], s - self.rb[L]
        lo, hi = np.maximum(np.minimum(za, zb), 0.0), np.maximum(np.maximum(za, zb), 0.0)
        inv = self.inv_span[L]
        flat = self.flat[L]
        zm = np.maximum(0.5 * (za + zb), 0.0)
        hn, ln = hi ** n, lo ** n
        sigma[L] = np.where(flat, w.k * zm ** n, w.k * (hi * hn - lo * ln) / n1 * inv)
        zm_safe = np.where(zm > 0, zm, 1.0)
        slope[L] = np.where(flat, np.where(zm > 0, w.k * n * zm_safe ** (n - 1.0), 0.0), w.k * (hn - ln) * inv)
        U = ~L
        if U.any():
            drop = w.K_e * (self.zp[U] - s + self.rc[U])
            pstar = (drop / w.k) ** (1.0 / n)
            p_lo, p_hi = self.p_lo[U], self.p_hi_pos[U]
            u = np.maximum(np.maximum(p_lo, pstar), 0.0)
            live = p_hi > u
            inv = self.inv_span[U]
            mean = (w.k * (self.p_hi_n1[U] - u ** n1) / n1 - drop * (p_hi - u)) * inv
            fraction = (p_hi - u) * inv
            pm = np.maximum(0.5 * (self.p_lo[U] + self.p_hi[U]), 0.0)
            point = w.k * pm ** n - drop
            flat = self.flat[U]
            sigma[U] = np.where(flat, np.maximum(point, 0.0), np.where(live, mean, 0.0))
            slope[U] = np.where(flat, np.where(point > 0, w.K_e, 0.0), np.where(live, w.K_e * fraction, 0.0))
        return np.maximum(sigma, 0.0), slope



def path_max(r, s0, s1, x0, x1):
    """The largest tread depth s(t) - rise(x(t)) a point meets over a sub-step with s and its x
    linear from (s0, x0) to (s1, x1): concave in t, so the larger end or the interior point where
    rise'(x) = x/sqrt(r^2 - x^2) equals (s1 - s0)/(x1 - x0), x* = r q/sqrt(1 + q^2)."""
    ends = np.maximum(s0 - rise(r, x0), s1 - rise(r, x1))
    dx = x1 - x0
    with np.errstate(divide="ignore", invalid="ignore"):
        q = np.where(dx != 0, (s1 - s0) / np.where(dx != 0, dx, 1.0), 0.0)
        xs = r * q / np.sqrt(1 + q * q)
        t = np.where(dx != 0, (xs - x0) / np.where(dx != 0, dx, 1.0), -1.0)
    inside = (t > 0) & (t < 1)
    peak = s0 + (s1 - s0) * np.clip(t, 0, 1) - rise(r, xs)
    return np.where(inside, np.maximum(ends, peak), ends)


def positive_share(d0, d1, y0, y1):
    """The share of a sub-step over which both margins (linear from d0 to d1, y0 to y1) are
    positive."""
    lo_d, hi_d = positive_part(d0, d1)
    lo_y, hi_y = positive_part(y0, y1)
    return np.maximum(0.0, np.minimum(hi_d, hi_y) - np.maximum(lo_d, lo_y))


def positive_part(a0, a1):
    """The interval [lo, hi] of [0, 1] where a(t) = a0 + t (a1 - a0) > 0 (empty: lo >= hi)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = np.where(a0 != a1, a0 / (a0 - a1), 0.0)
    lo = np.where(a0 > 0, 0.0, np.where(a1 > 0, cross, 1.0))
    hi = np.where(a1 > 0, 1.0, np.where(a0 > 0, cross, 0.0))
    return lo, hi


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
    cells: tuple = None  # the last sub-step's cells: wheel-frame centres X, Y and shear capacity T


class Lagrangian:
    """One wheel's soil points and the run over a motion (see the module's docstring)."""

    def __init__(self, w, motion, h, s_cap=None, offset=(0.37, 0.29), press_iterations=1, slip_rule="columns"):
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
        # two slip paths per point: of the cell's centre (j) and from the cell's first touch (k)
        self.jx = np.zeros((self.nx, self.ny))
        self.jy = np.zeros((self.nx, self.ny))
        self.kx = np.zeros((self.nx, self.ny))
        self.ky = np.zeros((self.nx, self.ny))
        self.s = w.zs
        self.max_gain = 0.02
        self.press_iterations = press_iterations
        self.slip_rule = slip_rule
        self.region = (-w.xs, w.xs)  # the contact's stretch along the heading: the pit's at rest
        # for the checks: (time, s) after each sub-step's balance
        self.history = [(motion.t[0], w.zs)]
        self.omega = 0.0
        self.rolled = False  # a sub-step has set omega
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
        h = self.h
        # the bounding box of the tread's reach (at the most the next balance may sink), turned
        Lx, Ly = self._reach_bound() + 2 * h, self.w.b / 2 + 2 * h
        c, s = abs(math.cos(psi)), abs(math.sin(psi))
        Ex, Ey = c * Lx + s * Ly, s * Lx + c * Ly
        i0 = max(0, int(math.floor((Cx - Ex - self.x0) / h)))
        i1 = min(self.nx, int(math.ceil((Cx + Ex - self.x0) / h)) + 1)
        j0 = max(0, int(math.floor((Cy - Ey - self.y0) / h)))
        j1 = min(self.ny, int(math.ceil((Cy + Ey - self.y0) / h)) + 1)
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

    def _margin(self, zt, zp):
        """How far the tread at depth zt reaches below where the point's stress vanishes: z_t on
        virgin soil, z_t - (z_p - k z_p^n/K_e) on pressed soil (its elastic rebound); the point
        value of the law is K_e times it where it unloads. Positive iff the point is under stress."""
        w = self.w
        pressed = zp > 0
        rebound = np.where(pressed, w.k * np.maximum(zp, 0.0) ** w.n / w.K_e, 0.0)
        return zt - np.where(pressed, zp, 0.0) + rebound

    # -- the balance ---------------------------------------------------------------------------
    def _balance(self, zp, ra, rb, rc, area):
        """The sinkage s with sum sigma dA = W: Newton from the last s on the closed-form derivative,
        kept inside the bracket it learns (bisection where Newton leaves it); to 1e-12 W."""
        w = self.w
        law = CellStress(w, zp, ra, rb, rc)

        def load(s):
            sigma, slope = law(s)
            return float(np.dot(sigma, area)) - w.W, float(np.dot(slope, area))

        lo, hi = 0.0, min(self.s_cap, self.s + self.max_gain)
        s = self.s
        for _ in range(200):
            f, df = load(s)
            if abs(f) <= 1e-12 * w.W:
                return s
            if f < 0:
                lo = s
            else:
                hi = s
            nxt = s - f / df if df > 0 else 0.5 * (lo + hi)
            if not lo < nxt < hi:
                nxt = 0.5 * (lo + hi)
            if hi - lo <= 1e-15:
                break
            s = nxt
        if f < 0 and hi >= min(self.s_cap, self.s + self.max_gain) - 1e-15:
            raise ValueError("the wheel sinks past the reference's cap %.3f m, or by more than %g m "
                             "in a sub-step" % (self.s_cap, self.max_gain))
        return s

    # -- one sub-step --------------------------------------------------------------------------
    def substep(self, T0, T1):
        """Advances the soil points from time T0 to T1 (the tread moving at most about h)."""
        w, h, r, b = self.w, self.h, self.w.r, self.w.b
        p0, p1, pm = self.m.pose_at(T0), self.m.pose_at(T1), self.m.pose_at(0.5 * (T0 + T1))
        dt = T1 - T0
        sl, X, Y = self._local(p1)
        _, X0, Y0 = self._local_at(sl, p0)
        _, Xm, Ym = self._local_at(sl, pm)
        zp = self.zp[sl]
        jx, jy = self.jx[sl], self.jy[sl]
        kx, ky = self.kx[sl], self.ky[sl]
        s_last = self.s
        near = (np.abs(Y) < b / 2 + h) & (np.abs(X) < self._reach_bound() + h)
        Xn, Yn = X[near], Y[near]
        wy = np.clip((b / 2 - np.abs(Yn)) / h + 0.5, 0.0, 1.0)
        area = h * h * wy
        # the points pressed: every cell the tread covers in part (a cell across a rut's wall, its
        # centre outside, is pressed where it is covered: left virgin it would load again behind the
        # axle, a rear-facing stress the rut does not have)
        under = wy > 0
        X0n, Y0n = X0[near], Y0[near]
        if w.rigid:
            # the static patch as a cell mean along x too: the share of the cell inside |x| <= xs
            wx = np.clip((w.xs - np.abs(Xn)) / h + 0.5, 0.0, 1.0)
            sigma = np.where(wy > 0, w.W / (b * 2 * w.xs), 0.0) * wx
            s_new = 0.0
            centre0, centre1 = w.xs - np.abs(X0n), w.xs - np.abs(Xn)
            margin0, margin1 = centre0 + h / 2, centre1 + h / 2
        else:
            ra, rb, rc = rise(r, Xn - h / 2), rise(r, Xn + h / 2), rise(r, Xn)
            zpn = zp[near]
            # (the margins at the cell's deepest point, the one nearest the axle)
            margin0 = self._margin(s_last - rise(r, np.maximum(np.abs(X0n) - h / 2, 0.0)), zpn)
            centre0 = self._margin(s_last - rise(r, X0n), zpn)
            # Pressed on the way: the deepest the tread reached at each point during the sub-step,
            # with s linear and x linear over it (`path_max`: a point that passed under the axle,
            # and one at the back of a pit the wheel sinks in as it leaves it, peak inside the
            # sub-step). Before the balance with the last s, after it with s interpolated.
            # The balance and the path's pressing are solved together (a fixed point: the pressing
            # with the balance's s, the balance on what that pressing left, until s stands): a
            # point that passed under the axle during the sub-step is unloading at its end.
            zp_before = zpn
            s_new = s_last
            for _ in range(self.press_iterations):
                zpn = np.where(under, np.maximum(zp_before, path_max(r, s_last, s_new, X0n, Xn)), zp_before)
                s_prev, s_new = s_new, self._balance(zpn, ra, rb, rc, area)
                if abs(s_new - s_prev) <= 1e-12 * s_new:
                    break
            self.s = s_new
            self.history.append((T1, s_new))
            sigma = CellStress(w, zpn, ra, rb, rc)(s_new)[0]
            pressed = np.where(under, np.maximum(zpn, path_max(r, s_last, s_new, X0n, Xn)), zpn)
            zp[near] = pressed
            margin1 = self._margin(s_new - rise(r, np.maximum(np.abs(Xn) - h / 2, 0.0)), zp_before)
            centre1 = self._margin(s_new - rc, zp_before)
        # The shear. Each point's slip j += v_s dt over the part of the sub-step its centre is under
        # stress (v_s at the centre at mid-step, in the ground frame): the part where both its
        # margin in depth (`_margin`, linear over the sub-step, taken on the state the point had
        # over it: the pressing at its end would change the margin's scale, from z_t to the
        # rebound for virgin soil) and its margin across the width are positive, so that a point
        # enters and leaves the contact at the right time to second order in the sub-step (counted
        # from the end of the sub-step it entered in, it would enter half a sub-step late on
        # average). A cell whose centre is not under stress but some of it is (across the tread's
        # side, the pit's rim, a contact edge) carries capacity: it takes half the slip k since
        # any of it was first under stress (the same margins at its deepest point and its inner
        # side), the mean of a layer that entered at an even rate (counted as zero, such cells
        # would carry capacity without slip: 1.3 % of the K_s -> 0 limit at h = 5 mm; counted from
        # the first touch, every cell behind an entry edge would carry half a cell's slip too
        # much, first order).
        if self.slip_rule == "columns":
            # model.md section 14 (the wiring): every point of the contact's stretch along the
            # heading takes the slip, across the whole width, also one whose stress is zero (a
            # corner lifted out of the pit); beyond it soil is unsheared. The stretch: its edges
            # where the points' margins vanish, each point within a cell of its zero placing it
            # along the tread's slope (exact on virgin soil, whose margin is z_t, and over a flat
            # rut bottom), the points under stress inside it.
            if w.rigid:
                region = (-w.xs, w.xs)
            else:
                rows = np.abs(Yn) < b / 2
                slope = np.maximum(np.abs(Xn) / np.sqrt(np.maximum(r * r - Xn ** 2, 1e-300)), 1e-9)
                near_zero = rows & (np.abs(centre1) < h * slope)
                on = rows & (centre1 > 0)
                front = Xn + centre1 / slope
                rear = Xn - centre1 / slope
                lo = [float(np.min(Xn[on]))] if on.any() else []
                hi = [float(np.max(Xn[on]))] if on.any() else []
                ahead, behind = near_zero & (Xn > 0), near_zero & (Xn < 0)
                if ahead.any():
                    hi.append(float(np.max(front[ahead])))
                if behind.any():
                    lo.append(float(np.min(rear[behind])))
                region = (min(lo), max(hi)) if lo and hi else (0.0, 0.0)
            last = self.region
            in0 = np.minimum(X0n - last[0], last[1] - X0n)
            in1 = np.minimum(Xn - region[0], region[1] - Xn)
            self.region = region
            share = positive_share(in0 + h / 2, in1 + h / 2, b / 2 + h / 2 - np.abs(Y0n), b / 2 + h / 2 - np.abs(Yn))
            share_c = positive_share(in0, in1, b / 2 - np.abs(Y0n), b / 2 - np.abs(Yn))
            centre_on = (in1 > 0) & (np.abs(Yn) < b / 2)
        else:  # "stress": SCM's rule, the slip only where the point is under stress
            share = positive_share(margin0, margin1, b / 2 + h / 2 - np.abs(Y0n), b / 2 + h / 2 - np.abs(Yn))
            share_c = positive_share(centre0, centre1, b / 2 - np.abs(Y0n), b / 2 - np.abs(Yn))
            centre_on = (centre1 > 0) & (np.abs(Yn) < b / 2)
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
        # The roll over the sub-step is the mean of omega at its ends (the trapezoid: omega(t) is
        # smooth, and the end value alone would be first order in the sub-step); the first
        # sub-step, where the wheel starts rolling at once, takes the end value.
        weight = 0.5 if self.rolled else 1.0

        def path(jx0, jy0, part):
            """(a, b) with the slip at the sub-step's end a + omega b."""
            a_x = jx0 + part * (vx * dt + (1.0 - weight) * self.omega * roll * cm)
            a_y = jy0 + part * (vy * dt + (1.0 - weight) * self.omega * roll * sm)
            return a_x, a_y, weight * part * roll * cm, weight * part * roll * sm

        jax, jay, jbx, jby = path(jx[near], jy[near], share_c)
        kax, kay, kbx, kby = path(kx[near], ky[near], share)
        # the slip that carries each cell's stress: its centre's, or half its first touch's
        ax, ay = np.where(centre_on, jax, 0.5 * kax), np.where(centre_on, jay, 0.5 * kay)
        bx, by = np.where(centre_on, jbx, 0.5 * kbx), np.where(centre_on, jby, 0.5 * kby)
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

        omega = 0.0
        if not w.locked and np.any(T > 0) and dt > 0:
            omega = self._free_wheel(T, cos_t_end, ax, ay, bx, by, c1, s1, inv_K,
                                     (c1 * vCx + s1 * vCy) / r, w.K_s / (r * dt))
        self.omega = omega
        self.rolled = True
        jx[near], jy[near] = jax + omega * jbx, jay + omega * jby
        kx[near], ky[near] = kax + omega * kbx, kay + omega * kby
        if self.slip_rule == "columns":
            outside = (np.abs(Y) >= b / 2 + h / 2) | (X <= self.region[0] - h / 2) | (X >= self.region[1] + h / 2)
        else:
            # soil outside the tread's outline (beyond its reach or its sides) forgets its slip;
            # under it, not under stress, it keeps it
            reach = w.xs if w.rigid else tread_reach(r, self.s)
            outside = (np.abs(Y) > b / 2 + h / 2) | (np.abs(X) > reach + h / 2)
        for field in (jx, jy, kx, ky):
            field[outside] = 0.0
        jxw, jyw, q, g, G = fields(omega)
        Ky = w.Ky
        M_sh = float(np.sum(T * G * (Xn * jyw - (Yn - Ky) * jxw)))
        cap = float(np.sum(T))
        mobilised = float(np.sum(T * g)) / cap if cap > 0 else 0.0
        self.pose = p1
        out = Sample(s=self.s, M_sh=M_sh, mobilised=mobilised, omega=omega)
        out.cells = (Xn, Yn, T)
        out.W = float(np.sum(sigma * area))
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
            # the faces' velocities at the sub-step's end (the sample's, where it ends one): the
            # pose's backward difference over 1e-6 of the sub-step (the tanh of the faces' signs
            # is steep where a face's lateral velocity changes sign)
            eps = 1e-6 * dt
            q0 = self.m.pose_at(T1 - eps)
            ex, ey = (Cx1 - q0[0]) / eps, (Cy1 - q0[1]) / eps
            out.M_bu = self.bulldozing(-s1 * ex + c1 * ey, (psi1 - q0[2]) / eps)
        out.M = w.cos_delta * (out.M_sh + out.M_roll + out.M_bu) + w.lift_amplitude * math.sin(self.m.gamma_at(T1))
        return out

    def _free_wheel(self, T, cos_t, ax, ay, bx, by, c1, s1, inv_K, rolling_guess, scale):
        """The free wheel's omega: the root of F = sum T G(|u|) u_x cos(theta), the shear's moment
        about the axle divided by -r, with u = a + omega b (ground frame) and u_x along the end
        pose's heading: Newton on its derivative from the last sub-step's omega, inside the
        bracket it learns (bisection where Newton leaves it), to 1e-13 of the scale of omega."""
        on = T > 0
        T, cos_t = T[on], cos_t[on]
        ax, ay, bx, by = ax[on], ay[on], bx[on], by[on]
        bxw = c1 * bx + s1 * by

        def F(om):
            ux, uy = ax + om * bx, ay + om * by
            q = np.hypot(ux, uy)
            e = np.exp(-q * inv_K)
            qs = np.where(q > 0, q, 1.0)
            G = np.where(q * inv_K > 1e-8, (1.0 - e) / qs, inv_K)
            dG = np.where(q * inv_K > 1e-8, (e * inv_K - G) / qs, -0.5 * inv_K * inv_K)
            jxw = c1 * ux + s1 * uy
            dq = np.where(q > 0, (ux * bx + uy * by) / qs, 0.0)
            f = float(np.sum(T * cos_t * G * jxw))
            df = float(np.sum(T * cos_t * (G * bxw + jxw * dG * dq)))
            return f, df

        om = self.omega if self.rolled else rolling_guess
        scale = max(abs(om), abs(rolling_guess), scale, 1e-6)
        lo, hi = -math.inf, math.inf
        for _ in range(100):
            f, df = F(om)
            if f == 0.0:
                return om
            if f > 0:  # F falls as omega grows (b_x points backward)
                lo = om
            else:
                hi = om
            if hi - lo <= 1e-13 * scale:
                return 0.5 * (lo + hi)
            nxt = om - f / df if df < 0 else math.nan
            if not (lo < nxt < hi):
                if math.isfinite(lo) and math.isfinite(hi):
                    nxt = 0.5 * (lo + hi)
                else:  # no bracket yet: walk outward
                    nxt = om + (scale if f > 0 else -scale)
                    scale *= 2
            if abs(nxt - om) <= 1e-13 * max(abs(om), 1e-6):
                return nxt
            om = nxt
        raise ValueError("no free-wheel root")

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
        xg, wg = gauss_legendre(nodes)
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
        """Runs the motion from its start to the last of the samples `samples_out` (indices into its
        times; 0 is the start at rest in the pit, after its balance) and returns the Sample at each.
        Sub-steps over which the tread moves at most max_move (default h): a sample interval that
        moves it further is split, intervals that move it less are joined up to a sample that is
        asked for (the pose stays closed form per interval within a sub-step)."""
        m = self.m
        max_move = self.h if max_move is None else max_move
        want = set(samples_out)
        results = {}
        if 0 in want:
            results[0] = self.start()
        corner = self.extent
        last = max(samples_out)
        pending, start = 0.0, m.t[0]

        def advance(T0, T1, n):
            out = None
            for k in range(n):
                out = self.substep(T0 + (T1 - T0) * k / n, T0 + (T1 - T0) * (k + 1) / n)
            return out

        for i in range(1, last + 1):
            p0, p1 = m.pose(i, 0.0), m.pose(i, 1.0)
            move = math.hypot(p1[0] - p0[0], p1[1] - p0[1]) + abs(p1[2] - p0[2]) * corner
            if pending > 0 and pending + move > max_move:
                out = advance(start, m.t[i - 1], 1)
                pending, start = 0.0, m.t[i - 1]
            if move > max_move or i == 1:
                n = max(1, int(math.ceil(move / max_move)))
                if i == 1:
                    # the start: from rest to the sample's speed at once, the back of the pit
                    # unloads within a millimetre (K_e): finer sub-steps there (measured: the
                    # first sample's R 1.5 % short with one 5 mm sub-step, converged with 8)
                    n *= 8
                out = advance(start, m.t[i], n)
                pending, start = 0.0, m.t[i]
            else:
                pending += move
                if i in want or i == last:
                    out = advance(start, m.t[i], 1)
                    pending, start = 0.0, m.t[i]
            if i in want:
                results[i] = out
        return [results[i] for i in samples_out]

    def start(self):
        """The first sample: the balance in section 5's pit at rest (no shear)."""
        w = self.w
        out = Sample()
        if w.rigid:
            out.s, out.R, out.W = w.zs, w.f_r * w.W, w.W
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
        sigma = CellStress(w, zpn, ra, rb, rc)(self.s)[0]
        out.s, out.W = self.s, float(np.sum(sigma * area))
        out.R = float(np.sum(sigma * (rb - ra) * h * wy))
        return out
