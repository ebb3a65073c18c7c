#!/usr/bin/python3
"""The co-simulation's forces against the independent reference model (tests/reference), over a
lock-to-lock and back (model.md §12 on §3, §4, §6, §7).

Usage: test_rt_reference.py --bin-dir DIR --library PATH --source-dir SRC [--preload RUNTIME]

The other co-simulation tests hold the library, the server and dutycycle-gen --stream to each
other, and those share every line of the chain; here each reply is compared with what
tests/reference computes from the catalog files alone (its own JSON reading, mpmath contact
integrals, brentq slider-crank, its own stream differences and load generator): the actuator
force, the set-point on each valve, the rod position (server) and the status bits (valve B,
passive-limited, bench-limited, end-stop clamp). The sweep starts beyond one lock, crosses to
beyond the other and returns at 1 kHz, so it holds clamped samples at both stops and reversals.
Both static presets, both wheels of the extended one, the paper preset with a wide friction
regularisation (ω_ε = 200 deg/s: the lift beats the shear on the way back, passive-limited
samples), a T6.180 stuck in clay (bench-limited samples), other tractors and soils; the server with one of them, over UDP on 127.0.0.1.

Tolerance: 1e-10 of each value's error scale (the reference's: the sum of the magnitudes that
make up a hub torque, times |dγ/du| for the force, over the load area for the set-point), as
tests/cli/test_physics_columns.py uses for dutycycle-gen's rows: both sides solve the contact
integrals of model.md §8 to 1e-10 relative, and the rest (kinematics to a few ulp, the backward
difference of u over 1 ms) is far below that. The rod position: 1e-12 m (a brentq root against
the library's closed form, both to a few ulp of a 0.1 m stroke). Flags and valves: exact.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "reference"))
import cosim_support as cs  # noqa: E402
import dutycycle  # noqa: E402
from catalogs import PA_PER_BAR  # noqa: E402
from model import Reference  # noqa: E402

REL = 1e-10       # of the reference's error scale (the contact integrals, model.md §8)
U_TOL_M = 1e-12   # the rod position: both to a few ulp of the stroke


def lock_to_lock(lock_deg, rate_hz=1000.0):
    """(t_s, wheel angle) from 10 % beyond one lock to 10 % beyond the other in 1.5 s, and back."""
    n = 1500
    out = []
    for k in range(n + 1):
        out.append(-1.1 * lock_deg + 2.2 * lock_deg * k / n)
    for k in range(1, n + 1):
        out.append(1.1 * lock_deg - 2.2 * lock_deg * k / n)
    return [(k / rate_hz, a) for k, a in enumerate(out)]


def expected_status(row):
    status = 0
    if row["valve"][0] == "B":
        status |= cs.VALVE_B
    if row["passive_limited"][0]:
        status |= cs.PASSIVE
    if row["bench_limited"][0]:
        status |= cs.BENCH_LIMITED
    if row["clamped"][0]:
        status |= cs.END_STOP
    return status


class Comparison:
    def __init__(self, label):
        self.label, self.misses, self.compared = label, [], 0
        self.counts = {"clamped": 0, "valve B": 0, "passive": 0, "limited": 0}

    def number(self, i, name, got, value, tol):
        self.compared += 1
        if not (math.isfinite(got) and abs(got - value) <= tol):
            self.misses.append("sample %d %s: %.17g, reference %.17g (|diff| %.3g > %.3g)"
                               % (i, name, got, value, abs(got - value), tol))

    def row(self, i, force, p_A, p_B, status, row, u=None):
        F, sF = row["force_N"]
        bar, s_bar = row["delta_p_bar"]
        valve = row["valve"][0]
        self.number(i, "force_N", force, F, REL * sF)
        self.number(i, "p_A_bar", p_A, bar if valve == "A" else 0.0, REL * s_bar)
        self.number(i, "p_B_bar", p_B, bar if valve == "B" else 0.0, REL * s_bar)
        if u is not None:
            self.number(i, "u_m", u, row["u_m"][0], U_TOL_M)
        self.compared += 1
        if status != expected_status(row):
            self.misses.append("sample %d status 0x%x, reference 0x%x" % (i, status, expected_status(row)))
        self.counts["clamped"] += row["clamped"][0]
        self.counts["valve B"] += valve == "B"
        self.counts["passive"] += row["passive_limited"][0]
        self.counts["limited"] += row["bench_limited"][0]

    def report(self, check, need=()):
        check("%s: %d values as the reference's (%s)" % (
            self.label, self.compared, ", ".join("%s %d" % kv for kv in self.counts.items())),
            self.compared > 0 and not self.misses, "; ".join(self.misses[:5]))
        for what in need:  # the sweep reaches the regime it is there for
            check("  %s: the sweep has %s samples" % (self.label, what), self.counts[what] > 0, self.counts)


def main():
    o = cs.parse_args(__doc__.split("\n\n")[0])
    check = cs.Checks()
    src = o.source_dir
    ref = Reference(src)
    lib = cs.Library(o.library)
    bench = os.path.join(src, "share/bench/paper-platform.json")
    cases = [  # label, soil, tractor, options JSON, the reference's case, regimes the sweep must reach
        ("paper, fertile loam, T4.75", "fertile-loam", "t4-75-4rm", '{"model":"paper"}',
         dict(), ("clamped", "valve B")),
        ("extended rolling, sandy loam, T6.180", "standard-sandy-loam", "t6-180",
         '{"model":"extended","wheel":"rolling"}', dict(preset="extended", wheel="rolling"), ("clamped", "valve B")),
        ("extended locked, clay, T4.75", "moist-heavy-clay", "t4-75-4rm", '{"model":"extended","wheel":"locked"}',
         dict(preset="extended", wheel="locked"), ("clamped", "valve B")),
        ("paper, omega_eps 200 deg/s, fertile loam, T4.75", "fertile-loam", "t4-75-4rm",
         '{"omega_eps_deg_per_s":200}', dict(omega_eps=200.0), ("clamped", "passive")),
        ("paper, clay, T6.180 stuck at 0.3 m sinkage", "moist-heavy-clay", "t6-180", '{"sinkage_m":0.3}',
         dict(sinkage=0.3), ("clamped", "limited")),
    ]
    for label, soil, tractor, options, reference_options, need in cases:
        case = ref.duty_case(soil, tractor, **reference_options)
        samples = lock_to_lock(ref.lock_deg(tractor))
        rows = dutycycle.stream_rows(case, samples)
        code, handle, error = lib.create(os.path.join(src, "soils", soil + ".json"),
                                         os.path.join(src, "tractors", tractor + ".json"), bench, options)
        if not check("%s: dc_rt_create" % label, code == 0, error):
            continue
        m = Comparison("dc_rt_step, " + label)
        for i, ((t, angle), row) in enumerate(zip(samples, rows)):
            step_code, force, p_A, p_B, status = lib.step(handle, t, angle)
            m.row(i, force, p_A, p_B, status if step_code == 0 else -1, row)
        lib.lib.dc_rt_destroy(handle)
        m.report(check, need)

    # The server: one datagram per sample, the reply's doubles as IEEE-754 bits, the rod position too.
    soil, tractor = "standard-sandy-loam", "t4-75-4rm"
    case = ref.duty_case(soil, tractor, "extended", "rolling")
    samples = lock_to_lock(ref.lock_deg(tractor))
    server = cs.Server(o.bin_dir, ["--soil", os.path.join(src, "soils", soil + ".json"), "--tractor",
                                   os.path.join(src, "tractors", tractor + ".json"), "--bench", bench,
                                   "--model", "extended", "--wheel", "rolling", "--watchdog-ms", "10000"])
    m = Comparison("dutycycle-rt, extended rolling, sandy loam, T4.75")
    for i, ((t, angle), row) in enumerate(zip(samples, dutycycle.stream_rows(case, samples))):
        r = server.ask(cs.request(i + 1, t, angle))
        if r is None:
            m.misses.append("sample %d: no reply" % i)
            break
        m.row(i, r["force"], r["p_A"], r["p_B"], r["status"], row, u=r["u"])
    code, err = server.stop()
    m.report(check, ("clamped", "valve B"))
    check("dutycycle-rt: exit 0 after the sweep", code == 0, err)
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
