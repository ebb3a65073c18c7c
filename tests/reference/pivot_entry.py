"""The shear moment of a pivot about the contact centre from rest, by the entry angles of the soil
(model.md sections 10 and 14), for a given capacity field: an independent check of how a field
scheme transports the slip, whatever computed the stresses.

A wheel turning about its contact centre C at V = 0 moves no ground point over the ground: the
tread slips over the point at p (wheel frame) by psi_dot z x p, so the point's slip path, since it
entered the contact's stretch, is the arc rho (psi - psi_e), rho = |p|, tangential. Model.md section
14's rule (*the wiring*): soil is sheared inside the contact's stretch along the heading, across
the whole width, whether or not its own stress is zero, and enters unsheared; for a pivot about C
the stretch is |x| <= a(psi), |y| <= b/2 with a the tread's reach into the undisturbed surface,
sqrt(s (2 r - s)) (the tread's corners cut virgin soil ahead of the rotated pit), and at rest
section 5's pit, |x| <= r sin(theta_s). So a point now at p entered at the last yaw psi_e <= psi at
which its place R(psi - psi') p lay outside the stretch of that yaw (psi_e = 0 if never), and

    M_sh = sum T (1 - exp(-rho (psi - psi_e)/K_s)) rho

over the capacity T of the contact. The entry angles come from the history of s alone (a sweep
of the past yaw at a fine step, each crossing refined by bisection); each capacity cell is split
into sub x sub points over its part inside the stretch and the width (the fresh soil's layers are
thinner than a cell at small angles).
"""
import math

import numpy as np


def entry_moment(X, Y, T, h, b, K_s, psi, yaw_history, reach_history, sub=4, step=0.05 * math.pi / 180):
    """M_sh about C (N m) for capacity cells (X, Y, T) of size h (wheel frame at yaw psi), the tread
    width b, K_s, and the stretch's half-length reach_history at the yaws yaw_history (increasing,
    from 0 to psi; linear in between)."""
    a_now = float(np.interp(psi, yaw_history, reach_history))
    o = ((np.arange(sub) + 0.5) / sub - 0.5) * h
    ox, oy = np.meshgrid(o, o, indexing="ij")
    xs = X[:, None] + ox.ravel()[None, :]
    ys = Y[:, None] + oy.ravel()[None, :]
    keep = (np.abs(ys) <= b / 2) & (np.abs(xs) <= a_now)
    empty = ~keep.any(axis=1)
    keep[empty, (sub * sub) // 2] = True  # a cell wholly outside (to a sub-point): its centre
    ts = (T / keep.sum(axis=1))[:, None] * np.ones_like(xs)
    xs, ys, ts = xs[keep], ys[keep], ts[keep]

    def outside(delta):
        """Whether each point lay outside the stretch delta before now (delta an array or scalar)."""
        a = np.interp(psi - delta, yaw_history, reach_history)
        c, s = np.cos(delta), np.sin(delta)
        xb, yb = c * xs - s * ys, s * xs + c * ys  # rotated back: the soil turns by -psi_dot in the wheel frame
        return (np.abs(xb) > a) | (np.abs(yb) > b / 2)

    entered = np.full(xs.shape, psi)  # psi - psi_e
    alive = np.ones(xs.shape, bool)
    n = max(1, int(math.ceil(psi / step)))
    last = 0.0
    for k in range(1, n + 1):
        delta = min(psi, k * psi / n)
        flipped = alive & outside(delta)
        if flipped.any():
            lo = np.full(int(flipped.sum()), last)
            hi = np.full(lo.shape, delta)
            idx = np.flatnonzero(flipped)
            for _ in range(30):  # the crossing to 1e-9 of the step
                mid = 0.5 * (lo + hi)
                a = np.interp(psi - mid, yaw_history, reach_history)
                c, s = np.cos(mid), np.sin(mid)
                xb, yb = c * xs[idx] - s * ys[idx], s * xs[idx] + c * ys[idx]
                out = (np.abs(xb) > a) | (np.abs(yb) > b / 2)
                hi = np.where(out, mid, hi)
                lo = np.where(out, lo, mid)
            entered[idx] = 0.5 * (lo + hi)
            alive &= ~flipped
        last = delta
    rho = np.hypot(xs, ys)
    return float(np.sum(ts * (-np.expm1(-rho * entered / K_s)) * rho))
