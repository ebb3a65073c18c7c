#!/usr/bin/python3
"""The same input sequence through the C library (dc_rt_step), the UDP server (dutycycle-rt)
and dutycycle-gen --stream gives the same numbers (model.md §12).

Usage: test_cosim_equality.py --bin-dir DIR --library PATH --source-dir SRC [--preload RUNTIME]

The samples are written once as text ("%.6f"), so that all three read the same doubles.
Library against server: the reply's doubles travel as IEEE-754 bits, so each value must agree
to 1e-12 relative (in fact bit for bit). Against dutycycle-gen, which prints fixed decimals
(force 1e-6 N, set-point 1e-6 bar, rod position 1e-9 m), the library's and the server's values
printed with the tool's own format must give the tool's text exactly: the same doubles, up to
the CSV's rounding. Both static presets, and the transient one driving at a varying speed; a
sweep beyond both locks with reversals; and the rod-position input against the wheel-angle one.
"""
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cosim_support as cs  # noqa: E402


def sweep():
    """t_s and wheel angle as text: beyond the left lock to beyond the right, a reversal mid
    stroke, a sine with slow reversals (where the direction sign is regularised)."""
    rows, t = [], 0
    for i in range(1500):
        rows.append((t, -800.0 + 1600.0 * i / 1500)); t += 1
    for i in range(900):
        rows.append((t, 800.0 - 1000.0 * i / 900)); t += 1
    for i in range(2000):
        rows.append((t, -200.0 + 500.0 * math.sin(2 * math.pi * i / 1000.0))); t += 1
    return [("%.6f" % (k / 1000.0), "%.6f" % angle) for k, angle in rows]


def close(a, b, rel=1e-12):
    return a == b or abs(a - b) <= rel * max(abs(a), abs(b))


def main():
    o = cs.parse_args(__doc__.split("\n\n")[0])
    check = cs.Checks()
    lib = cs.Library(o.library)
    src = o.source_dir
    soil, tractor, bench = (os.path.join(src, "soils/fertile-loam.json"), os.path.join(src, "tractors/t4-75-4rm.json"),
                            os.path.join(src, "share/bench/paper-platform.json"))
    samples = sweep()
    # The third: friction regularised over 200 deg/s, so that the lift makes the model ask the
    # passive generator to assist on the way back (passive-limited samples).
    # The transient preset drives (model.md §10): the speed rises from 0 to 2.5 m/s and back to
    # reversing at -1 m/s over the sequence, as the stream's v_m_per_s column and the step's V.
    n = len(samples)
    speeds = ["%.6f" % (2.5 * math.sin(math.pi * k / n) - (1.0 if k > 0.8 * n else 0.0)) for k in range(n)]
    for preset, options, flags, speed in [("paper", '{"model":"paper"}', [], None),
                                          ("extended", '{"model":"extended","wheel":"rolling"}',
                                           ["--model", "extended"], None),
                                          ("paper, omega_eps 200", '{"omega_eps_deg_per_s":200}',
                                           ["--omega-eps-deg-per-s", "200"], None),
                                          ("transient, driving", '{"model":"transient"}', ["--model", "transient"],
                                           speeds)]:
        catalogs = ["--soil", soil, "--tractor", tractor, "--bench", bench] + flags
        v_of = (lambda i: float(speed[i])) if speed else (lambda i: 0.0)
        # 1. dutycycle-gen --stream.
        if speed:
            text = "t_s,wheel_angle_deg,v_m_per_s\n" + "".join("%s,%s,%s\n" % (t, a, v) for (t, a), v in zip(samples, speed))
        else:
            text = "t_s,wheel_angle_deg\n" + "".join("%s,%s\n" % s for s in samples)
        gen = subprocess.run([os.path.join(o.bin_dir, "dutycycle-gen"), "--stream"] + catalogs, input=text.encode(),
                             capture_output=True, env=cs.child_env(), timeout=120)
        lines = [l for l in gen.stdout.decode().splitlines() if not l.startswith("#")]
        header, rows = lines[0].split(","), [dict(zip(lines[0].split(","), l.split(","))) for l in lines[1:]]
        check("%s: dutycycle-gen --stream answers every sample" % preset, gen.returncode == 0 and len(rows) == len(samples),
              "exit %d, %d rows" % (gen.returncode, len(rows)))
        # 2. The library.
        code, handle, error = lib.create(soil, tractor, bench, options)
        check("%s: dc_rt_create" % preset, code == 0, error)
        by_lib = [lib.step(handle, float(t), float(a), 0, v_of(i)) for i, (t, a) in enumerate(samples)]
        lib.lib.dc_rt_destroy(handle)
        # 3. The server, one datagram per sample.
        server = cs.Server(o.bin_dir, catalogs + ["--watchdog-ms", "10000"])
        by_server = []
        for i, (t, a) in enumerate(samples):
            by_server.append(server.ask(cs.request(i + 1, float(t), float(a), v=v_of(i))))
        exit_code, _ = server.stop()
        check("%s: the server answered every sample and ended cleanly" % preset,
              None not in by_server and exit_code == 0, "exit %d" % exit_code)
        if None in by_server or len(rows) != len(samples):
            continue
        lib_vs_server = lib_vs_gen = 0
        first_difference = ""
        for i, ((code, force, p_A, p_B, status), r, row) in enumerate(zip(by_lib, by_server, rows)):
            same = (code == 0 and close(force, r["force"]) and close(p_A, r["p_A"]) and close(p_B, r["p_B"])
                    and status == r["status"])
            lib_vs_server += same
            valve = "B" if status & cs.VALVE_B else ("A" if p_A > 0 or (row["valve"] == "A") else "-")
            p = p_B if status & cs.VALVE_B else p_A
            printed = (cs.format_fixed(force, 6) == row["force_N"] and cs.format_fixed(p, 6) == row["delta_p_bar"]
                       and cs.format_fixed(r["u"], 9) == row["u_m"]
                       and ("B" if status & cs.VALVE_B else row["valve"]) == row["valve"]
                       and (row["valve"] != "A" or p_B == 0.0) and (row["valve"] != "B" or p_A == 0.0)
                       and (row["valve"] != "-" or (p_A == 0.0 and p_B == 0.0 and not status & cs.VALVE_B))
                       and int(row["clamped"]) == bool(status & cs.END_STOP)
                       and int(row["passive_limited"]) == bool(status & cs.PASSIVE)
                       and int(row["bench_limited"]) == bool(status & cs.BENCH_LIMITED)
                       and not status & (cs.NOT_INTEGRATED | cs.INPUT_ERROR | cs.WATCHDOG))
            lib_vs_gen += printed
            if not (same and printed) and not first_difference:
                first_difference = "sample %d: lib %r server %r gen %r (valve %s)" % (i, by_lib[i], r, row, valve)
        n = len(samples)
        check("%s: library and server agree to 1e-12 on all %d samples" % (preset, n), lib_vs_server == n,
              first_difference)
        check("%s: dutycycle-gen's row is the library's numbers printed, on all %d samples" % (preset, n),
              lib_vs_gen == n, first_difference)
        stats_valves = {row["valve"] for row in rows}
        check("%s: the sequence covers both valves, rest and the end stops" % preset,
              stats_valves == {"A", "B", "-"} and any(row["clamped"] == "1" for row in rows), stats_valves)
        if "200" in preset:
            check("%s: and passive-limited samples" % preset, sum(row["passive_limited"] == "1" for row in rows) > 500)

    # The rod-position input: the rod positions dutycycle-gen printed give its forces again.
    code, handle, error = lib.create(soil, tractor, bench, None)
    gen = subprocess.run([os.path.join(o.bin_dir, "dutycycle-gen"), "--stream", "--soil", soil, "--tractor", tractor,
                          "--bench", bench], input=("t_s,wheel_angle_deg\n" + "".join("%s,%s\n" % s for s in samples)).encode(),
                         capture_output=True, env=cs.child_env(), timeout=120)
    lines = [l for l in gen.stdout.decode().splitlines() if not l.startswith("#")]
    rows = [dict(zip(lines[0].split(","), l.split(","))) for l in lines[1:]]
    worst = 0.0
    for row in rows:
        code, force, p_A, p_B, status = lib.step(handle, float(row["t_s"]), float(row["u_m"]), 1)
        # u printed to 1e-9 m moves the force by dF/du·5e-10 m (~1e-5 N), and the rate by
        # 1e-9 m / 1 ms against 25 mm/s (4e-5 relative): no change where both hubs turn faster
        # than 5 deg/s, where tanh(gamma_dot/0.5 deg/s) is saturated to 1e-8.
        moving = min(abs(float(row["gamma_dot_R_deg_per_s"])), abs(float(row["gamma_dot_L_deg_per_s"]))) > 5.0
        if row["clamped"] == "0" and moving:
            worst = max(worst, abs(force - float(row["force_N"])) / max(1.0, abs(float(row["force_N"]))))
    check("rod-position input: the printed rod positions give dutycycle-gen's forces to 1e-6 relative",
          worst <= 1e-6 and len(rows) == len(samples), "worst %.3g" % worst)
    lib.lib.dc_rt_destroy(handle)
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
