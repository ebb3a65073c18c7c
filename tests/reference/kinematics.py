"""Slider-crank kinematics (model.md section 3, Eq. 3.2-3.5), statics (section 4), steering unit.

Written from Eq. 3.4 itself: the crank angle of a rod position is a bracketed root of
s(alpha) = s (scipy's brentq on the monotone branch through alpha0, not the closed-form
inverse the library uses), and ds/dalpha is Eq. 3.4 differentiated here,
-a sin(a) + (h - a sin a) a cos a / sqrt(l^2 - (h - a sin a)^2) (model.md's
a cos(alpha + beta)/sin(beta) is the same function; test_reference.py checks both against a
central difference). Double precision: a few ulp, far below the tools' printed decimals.
"""
import math
from dataclasses import dataclass

from scipy.optimize import brentq

from catalogs import RAD_PER_DEG

END_STOP_HAIR = 1e-12  # model.md section 3: a rounding hair (relative) past a stop is the stop


class Side:
    """One side's slider-crank in its own frame: A = (a cos alpha, a sin alpha), B = (s, h)."""

    def __init__(self, linkage):
        self.a, self.l, self.h, self.alpha0 = linkage.a, linkage.l, linkage.h, linkage.alpha0
        self.s0 = self.s(self.alpha0)
        # The monotone branch through alpha0: walk out until ds/dalpha changes sign or the
        # tie rod can no longer reach the cylinder axis.
        step = 1e-3
        self.lo = self._branch_end(-step)
        self.hi = self._branch_end(step)

    def _reach(self, alpha):
        return self.l ** 2 - (self.h - self.a * math.sin(alpha)) ** 2

    def _branch_end(self, step):
        sign0 = math.copysign(1.0, self.ds_dalpha(self.alpha0))
        alpha = self.alpha0
        while abs(alpha - self.alpha0) < math.pi:
            nxt = alpha + step
            if self._reach(nxt) <= 0 or math.copysign(1.0, self.ds_dalpha(nxt)) != sign0:
                return alpha
            alpha = nxt
        return alpha

    def s(self, alpha):  # Eq. 3.4
        return self.a * math.cos(alpha) + math.sqrt(self._reach(alpha))

    def ds_dalpha(self, alpha):
        q = self.h - self.a * math.sin(alpha)
        return -self.a * math.sin(alpha) + q * self.a * math.cos(alpha) / math.sqrt(self.l ** 2 - q * q)

    def beta(self, alpha):  # Eq. 3.5, the tie-rod angle from the y axis
        return math.acos((self.h - self.a * math.sin(alpha)) / self.l)

    def alpha_of_s(self, s):
        f = lambda alpha: self.s(alpha) - s
        if f(self.lo) * f(self.hi) > 0:
            raise ValueError("s = %r m is out of the linkage's reach" % s)
        return brentq(f, self.lo, self.hi, xtol=1e-15, rtol=4 * 2.220446049250313e-16, maxiter=200)


@dataclass
class AxleState:
    u: float
    gamma_R: float   # rad
    gamma_L: float
    dgR_du: float    # rad/m
    dgL_du: float
    beta_R: float    # rad
    beta_L: float


class Axle:
    """Both sides: u > 0 moves the rod toward the right wheel; s_R = s0 - u, s_L = s0 + u."""

    def __init__(self, tractor, bench):
        self.side = Side(tractor.linkage)
        self.half_stroke = bench.stroke / 2

    def state(self, u):
        side = self.side
        aR = side.alpha_of_s(side.s0 - u)
        aL = side.alpha_of_s(side.s0 + u)
        return AxleState(u=u, gamma_R=aR - side.alpha0, gamma_L=-(aL - side.alpha0),
                         dgR_du=-1.0 / side.ds_dalpha(aR), dgL_du=-1.0 / side.ds_dalpha(aL),
                         beta_R=side.beta(aR), beta_L=side.beta(aL))

    def gamma_R(self, u):
        """The right hub's angle alone (a table indexed by it needs no more)."""
        return self.side.alpha_of_s(self.side.s0 - u) - self.side.alpha0

    def u_of_gamma_R(self, gamma_R):
        return self.side.s0 - self.side.s(self.side.alpha0 + gamma_R)

    def clamp(self, u):
        """(u at the end stops, clamped?): beyond a stop by more than the hair is clamped."""
        limit = self.half_stroke
        if abs(u) <= limit:
            return u, False
        if abs(u) <= limit * (1 + END_STOP_HAIR):
            return math.copysign(limit, u), False
        return math.copysign(limit, u), True


def actuator_force(state, M_R, M_L):
    """Virtual work (model.md section 4): F = M_R dgamma_R/du + M_L dgamma_L/du, F > 0 toward +u."""
    return M_R * state.dgR_du + M_L * state.dgL_du


class SteeringUnit:
    """u = theta_w V / (2 pi A) (model.md section 3); theta_w > 0 (clockwise) gives u > 0."""

    def __init__(self, bench):
        self.m_per_rad = bench.displacement / (2 * math.pi * bench.steering_area)

    def u_of_wheel_deg(self, theta_deg):
        return theta_deg * RAD_PER_DEG * self.m_per_rad

    def wheel_deg_of_u(self, u):
        return u / self.m_per_rad / RAD_PER_DEG
