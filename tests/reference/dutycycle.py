"""Manoeuvres, the duty-cycle row and the load generator (README "dutycycle-gen", model.md
sections 0, 3, 6, 7; the manoeuvre definitions are the ones the README and dutycycle-gen --help
state).

Each manoeuvre is a list of samples (t_s, wheel angle in deg, wheel rate in deg/s). Conventions
at the corners of the analytic manoeuvres, where a piecewise-linear angle has no derivative:
the sample on which a sweep arrives at rest (the end stop of a one-way lock-to-lock, the turning
point of a return trip, the end of a ramp) has rate 0; the last sample of a return trip keeps
the return's rate. These are what dutycycle-gen prints; the README does not spell them out.
"""
import bisect
import math
from dataclasses import dataclass

from catalogs import PA_PER_BAR, RAD_PER_DEG
from kinematics import actuator_force
from terramechanics import hub_torque


@dataclass
class Sample:
    t: float
    theta: float       # steering-wheel angle, deg
    theta_dot: float   # deg/s


def whole_samples(duration, sample_rate):
    """The number of sample periods nearest to a duration (the rate adjustment of lock-to-lock
    and ramp-hold: less than half a sample over the sweep)."""
    return max(1, int(math.floor(duration * sample_rate + 0.5)))


def lock_to_lock(lock_deg, rate, return_trip, start_positive, sample_rate):
    """From one end stop to the other at a constant rate adjusted so that the sweep lasts a whole
    number N of sample periods, and back again with return_trip."""
    N = whole_samples(2 * lock_deg / rate, sample_rate)
    adjusted = 2 * lock_deg * sample_rate / N
    sign = -1.0 if start_positive else 1.0  # the direction of the first sweep
    samples = []
    for k in range(N + 1):
        samples.append(Sample(k / sample_rate, -sign * lock_deg + sign * 2 * lock_deg * k / N,
                              sign * adjusted if k < N else 0.0))
    if return_trip:
        for k in range(1, N + 1):
            samples.append(Sample((N + k) / sample_rate, sign * lock_deg - sign * 2 * lock_deg * k / N,
                                  -sign * adjusted))
    return samples, adjusted


def periods_within(duration, sample_rate):
    """The sample periods that fit in a duration (its last sample at most at its end, up to the
    rounding of duration * rate): an unadjusted manoeuvre is sampled at k/fs <= duration."""
    return int(math.floor(duration * sample_rate * (1 + 1e-12)))


def sine(amplitude, frequency, cycles, sample_rate):
    N = periods_within(cycles / frequency, sample_rate)
    w = 2 * math.pi * frequency
    return [Sample(k / sample_rate, amplitude * math.sin(w * k / sample_rate),
                   amplitude * w * math.cos(w * k / sample_rate)) for k in range(N + 1)]


def ramp_hold(target, rate, hold, sample_rate):
    samples = []
    if target != 0:
        N = whole_samples(abs(target) / rate, sample_rate)
        adjusted = target * sample_rate / N
        samples = [Sample(k / sample_rate, target * k / N, adjusted if k < N else 0.0) for k in range(N + 1)]
    else:
        samples = [Sample(0.0, 0.0, 0.0)]
    start = len(samples) - 1
    for k in range(1, periods_within(hold, sample_rate) + 1):
        samples.append(Sample((start + k) / sample_rate, target, 0.0))
    return samples


def from_log(times, angles, sample_rate, k_values):
    """A logged (t, angle) table resampled at t0 + k/fs by linear interpolation; the rate is the
    slope of the segment the sample falls in. Only samples strictly inside a segment are asked
    for (at a knot the segment is a matter of rounding)."""
    out = []
    for k in k_values:
        t = times[0] + k / sample_rate
        i = bisect.bisect_right(times, t) - 1
        if not (times[i] < t < times[i + 1]):
            raise ValueError("sample %d at t = %r is on a knot or outside the log" % (k, t))
        slope = (angles[i + 1] - angles[i]) / (times[i + 1] - times[i])
        out.append(Sample(k / sample_rate, angles[i] + slope * (t - times[i]), slope))
    return out


@dataclass
class Case:
    """What a duty cycle is computed from."""
    axle: object
    unit: object          # SteeringUnit
    bench: object
    torques: object       # terramechanics.Torques
    contact: object       # terramechanics.Contact
    preset: str
    omega_eps: float = 0.5  # deg/s


COLUMNS = ["t_s", "wheel_angle_deg", "u_m", "u_dot_m_per_s", "gamma_R_deg", "gamma_L_deg",
           "gamma_dot_R_deg_per_s", "gamma_dot_L_deg_per_s", "M_R_Nm", "M_L_Nm", "force_N",
           "delta_p_bar", "valve", "passive_limited", "bench_limited", "clamped"]


def load_generator(bench, u_dot, force):
    """model.md section 7: valve A toward +u, B toward -u, none at rest; Delta p = F_resist/A_load,
    0 and flagged where the model asks the passive generator to assist, clamped and flagged
    above the bench's limit. Returns (valve, delta_p_bar, passive, limited)."""
    if u_dot == 0:
        return "-", 0.0, 0, 0
    resist = force if u_dot > 0 else -force
    valve = "A" if u_dot > 0 else "B"
    if resist < 0:
        return valve, 0.0, 1, 0
    bar = resist / bench.load_area / PA_PER_BAR
    limit = bench.pressure_limit / PA_PER_BAR
    if bar > limit:
        return valve, limit, 0, 1
    return valve, bar, 0, 0


def row(case, t, theta, u, u_dot, clamped):
    """One duty-cycle row: a dict column -> (value, error scale)."""
    st = case.axle.state(u)
    gdR = st.dgR_du * u_dot / RAD_PER_DEG
    gdL = st.dgL_du * u_dot / RAD_PER_DEG
    MR, sR = hub_torque(case.torques, case.contact, case.preset, st.gamma_R, gdR, case.omega_eps)
    ML, sL = hub_torque(case.torques, case.contact, case.preset, st.gamma_L, gdL, case.omega_eps)
    F = actuator_force(st, MR, ML)
    sF = sR * abs(st.dgR_du) + sL * abs(st.dgL_du)
    valve, bar, passive, limited = load_generator(case.bench, u_dot, F)
    return {
        "t_s": (t, abs(t)), "wheel_angle_deg": (theta, abs(theta)), "u_m": (u, abs(u)),
        "u_dot_m_per_s": (u_dot, abs(u_dot)),
        "gamma_R_deg": (st.gamma_R / RAD_PER_DEG, abs(st.gamma_R) / RAD_PER_DEG),
        "gamma_L_deg": (st.gamma_L / RAD_PER_DEG, abs(st.gamma_L) / RAD_PER_DEG),
        "gamma_dot_R_deg_per_s": (gdR, abs(gdR)), "gamma_dot_L_deg_per_s": (gdL, abs(gdL)),
        "M_R_Nm": (MR, sR), "M_L_Nm": (ML, sL), "force_N": (F, sF),
        "delta_p_bar": (bar, sF / case.bench.load_area / PA_PER_BAR),
        "valve": (valve, None), "passive_limited": (passive, None),
        "bench_limited": (limited, None), "clamped": (1 if clamped else 0, None),
    }, st


def analytic_row(case, sample):
    """A row of an analytic or file manoeuvre: the rod at rest while clamped at a stop."""
    u, clamped = case.axle.clamp(case.unit.u_of_wheel_deg(sample.theta))
    u_dot = 0.0 if clamped else case.unit.u_of_wheel_deg(sample.theta_dot)
    return row(case, sample.t, sample.theta, u, u_dot, clamped)[0]


def stream_rows(case, samples):
    """--stream: each line answered at once. The rod's rate is the backward difference of its
    (clamped) position; the hub rates follow from it through dgamma/du at the current sample,
    gamma_dot = dgamma/du * u_dot as in every other row. The first sample has no rate."""
    out, previous = [], None
    for t, theta in samples:
        u, clamped = case.axle.clamp(case.unit.u_of_wheel_deg(theta))
        u_dot = 0.0 if previous is None else (u - previous[1]) / (t - previous[0])
        out.append(row(case, t, theta, u, u_dot, clamped)[0])
        previous = (t, u)
    return out
