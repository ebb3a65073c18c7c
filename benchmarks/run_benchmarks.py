#!/usr/bin/python3
"""Runs the benchmarks and prints each figure next to its target and the accuracy reached.

Usage: benchmarks/run_benchmarks.py [--build build] [--rows 300000] [--stream-samples 100000]
                                    [--rt-seconds 60] [--only all|rt|controller] [--arm-build build-armv7]

Measured in one run on this machine (issue "Performance at the limit"):
  * contact + all torque terms per case (Google Benchmark, in-process, CPU time), with the
    largest relative deviation of θs and every torque term from the test suite's independent
    long-double reference, per shipped soil and preset (T6.180, the heavier tractor);
  * the same cases through a plain SciPy implementation of the model (benchmarks/scipy_model.py,
    Debian's python3-scipy), in the same run: the ratio of the slowest case of each, the smallest
    ratio case by case (on the rigid surface SciPy has no root to find), and SciPy's deviation
    from the library;
  * the transient contact (model.md §10, §14): one wheel's step per sample on the default grid
    (each surface, a pivot and 2 m/s; target 10 us with both fields, issue 21) and a 10 s headland
    cycle of both wheels at 1 kHz in-process (target 0.3 s), each next to the accuracy it was
    reached at: the hub torque of a like run through dutycycle-gen (a steering sine at the same
    speed, T6.180, 1 kHz) on the default shear grid against twice as many cells each way; on soil
    also the step's shear side, the step less step_sinkage alone on the same motion;
  * the sinkage field (model.md §14): step_sinkage per sample (BM_SinkageStep: fertile loam and
    moist heavy clay, T6.180 at 27.8 kN; a pivot about the contact centre and a locked pivot
    0.30 m aside at 5 deg/s, a roll at 2 m/s; dt = 1 and 5 ms), with the default grid's accuracy
    from benchmarks/sinkage_grid_study.py (which prints every resolution's accuracy and cost);
  * soil-sinkage's filter mode: rows/s of CPU time through the real executable on one core, with
    n, k_c, k_phi, c, phi and W varying per row, against the floor of reading, parsing, checking
    and formatting the same rows without the solve (dutycycle_filter_floor);
  * dutycycle-gen --stream: samples/s through a pipe, and the latency of one sample (write a line,
    wait for its row) as p50 and p99;
  * a 10 s lock-to-lock cycle at 1 kHz: process time (user + system) of dutycycle-gen;
  * co-simulation (model.md §12): the step per sample (Google Benchmark, T6.180 on moist heavy
    clay, every preset), and the round trip through dutycycle-rt on loopback at 1 kHz for
    --rt-seconds (60 by default: outside CI), one request per period, each reply awaited;
  * on the controller (README, "On the controller"): dc_rt_step through the portable C library
    per sample (CPU time, benchmarks/rt_step_cost.c: T6.180 on moist heavy clay, paper, extended
    rolling and transient driving at 1 m/s, both wheels), and its instructions per step:
    x86_64 under valgrind --tool=callgrind (the difference of two runs, 1000 and 3000 steps:
    creation and the first steps cancel), and, with --arm-build, the armel build's under
    qemu-arm-static with one instruction per translation block and its execution log (-d exec),
    counting the instructions between rt_step_cost's two markers (valgrind has no armel port).
Speed is never asserted in the test suite; this script is where it is measured. The machine is
shared: the load average is printed before and after, CPU times are the best of a few runs.
"""
import argparse
import json
import os
import random
import resource
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SOILS = ["asphalt", "standard-sandy-loam", "fertile-loam", "moist-heavy-clay"]
PRESETS = [("paper", []), ("extended-rolling", ["--model", "extended", "--wheel", "rolling"]),
           ("extended-locked", ["--model", "extended", "--wheel", "locked"])]


def row(figure, target, measured, verdict, accuracy=""):
    print("%-44s %-20s %-22s %-7s %s" % (figure, target, measured, verdict, accuracy))


def verdict(ok):
    return "met" if ok else "MISSED"


def child_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def best_cpu(args, runs, **kwargs):
    """The least CPU time (user + system, s) of `runs` runs of a command."""
    best = float("inf")
    for _ in range(runs):
        stdin = kwargs.get("stdin_path")
        before = child_cpu()
        with open(stdin) if stdin else open(os.devnull) as f:
            subprocess.run(args, stdin=f, stdout=subprocess.DEVNULL, check=True, env=kwargs["env"])
        best = min(best, child_cpu() - before)
    return best


def machine():
    model = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    flags = open("/proc/cpuinfo").read() if os.path.exists("/proc/cpuinfo") else ""
    isa = "AVX-512" if " avx512f" in flags else "AVX2" if " avx2" in flags else "SSE2"
    return "%s, %s, %d cores (%s)" % (os.uname().machine, model, os.cpu_count(), isa)


def relative(value, reference):
    return abs(value - reference) / abs(reference) if reference else abs(value)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(os.path.dirname(__file__), "..", "build"))
    parser.add_argument("--rows", type=int, default=300000)
    parser.add_argument("--stream-samples", type=int, default=100000)
    parser.add_argument("--rt-seconds", type=float, default=60.0)
    parser.add_argument("--only", choices=["all", "rt", "controller"], default="all")
    parser.add_argument("--arm-build", help="an armel build (cmake/toolchain-armel.cmake): its instruction counts")
    options = parser.parse_args()
    build = os.path.abspath(options.build)
    apps = os.path.join(build, "apps")
    here = os.path.dirname(os.path.abspath(__file__))
    source = os.path.abspath(os.path.join(here, ".."))
    env = dict(os.environ, LC_ALL="C", DUTYCYCLE_DATA_DIR=source)
    print("machine: %s; load average %.1f at the start" % (machine(), os.getloadavg()[0]))
    row("figure", "target", "measured", "verdict", "accuracy")
    if options.only == "rt":
        return co_simulation(build, apps, env, options)
    if options.only == "controller":
        return controller(build, source, env, options)

    # 1. Contact + torque per case, in-process.
    out = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_benchmarks"), "--benchmark_format=json",
                          "--benchmark_min_time=0.3", "--benchmark_repetitions=3",
                          "--benchmark_filter=-BM_SinkageGrid"],  # sinkage_grid_study.py runs those
                         capture_output=True, text=True, check=True, env=env).stdout
    results = json.loads(out)["benchmarks"]
    contact = {}
    for b in results:
        if b["name"].startswith("BM_ContactAndTorque") and b.get("run_type") == "iteration":
            us = b["cpu_time"] if b["time_unit"] == "us" else b["cpu_time"] / 1000.0
            label = b["label"]
            previous = contact.get(label)
            if previous is None or us < previous[0]:  # the best repetition: the machine is shared
                contact[label] = (us, b["max_rel_error_vs_reference"])
    for label, (us, error) in contact.items():
        row("contact+torque " + label, "<= 1.5 us, <= 1e-12", "%.2f us" % us, verdict(us <= 1.5 and error <= 1e-12),
            "max rel. error %.1e" % error)
    for name, figure, unit in (("BM_LockToLockDutyCycle", "duty-cycle chain in-process (10 s, 1 kHz)", "%.2f ms"),
                               ("BM_CatalogTables", "whole catalog's tables in-process (16)", "%.0f ms")):
        times = [b["cpu_time"] for b in results if b["name"] == name and b.get("run_type") == "iteration"]
        if times:
            row(figure, "", unit % min(times), "")

    # The transient contact (model.md §10): one wheel's step per sample on the default grid, and a
    # 10 s headland cycle of both wheels in-process.
    transient, sinkage_share = {}, {}
    for b in results:
        for prefix, table in (("BM_TransientStep", transient), ("BM_TransientSinkageShare", sinkage_share)):
            if b["name"].startswith(prefix + "/") and b.get("run_type") == "iteration":
                us = b["cpu_time"] if b["time_unit"] == "us" else b["cpu_time"] / 1000.0
                table[b["label"]] = min(us, table.get(b["label"], float("inf")))
    # Targets of issue 21 (the sinkage field wired in): <= 10 us per wheel and sample with both
    # fields, <= 0.3 s for the headland cycle; each next to the shear grid's accuracy at the
    # default grid (the sinkage grid's is in the sinkage field's rows below).
    with tempfile.TemporaryDirectory() as tmp:
        for label, us in transient.items():
            soil, motion = label.split("/")[0], label.split("/")[1]
            speed = "0" if motion == "pivot" else "2"
            error = transient_grid_error(apps, env, tmp, ["--soil", soil, "--maneuver", "sine", "--cycles", "1",
                                                          "--speed-m-per-s", speed])
            row("transient step, one wheel " + label, "<= 10 us (both fields)", "%.1f us" % us, verdict(us <= 10),
                error)
            if label in sinkage_share:
                row("  of it the shear side", "", "%.1f us" % (us - sinkage_share[label]), "",
                    "the step less step_sinkage alone on the same motion (%.1f us)" % sinkage_share[label])
        cycle = [b["cpu_time"] for b in results
                 if b["name"] == "BM_TransientHeadlandCycle" and b.get("run_type") == "iteration"]
        if cycle:
            error = transient_grid_error(apps, env, tmp, ["--soil", "fertile-loam", "--maneuver", "headland",
                                                          "--speed-m-per-s", "2"])
            row("transient headland cycle 10 s at 1 kHz, both wheels", "<= 300 ms", "%.0f ms" % min(cycle),
                verdict(min(cycle) <= 300), "in-process CPU time; " + error)
    cycle = [b["cpu_time"] for b in results if b["name"] == "BM_SinkageHeadlandCycle" and b.get("run_type") == "iteration"]
    if cycle:
        row("  of it the sinkage field alone (model.md §14)", "", "%.0f ms" % min(cycle), "",
            "step_sinkage of both wheels, fertile loam, default grid")

    sinkage_field(build, results)

    with tempfile.TemporaryDirectory() as tmp:
        # 2. The same cases through the plain SciPy implementation, in this run.
        cases = []
        tractor = json.load(open(os.path.join(source, "tractors", "t6-180.json")))
        for soil_id in SOILS:
            soil = json.load(open(os.path.join(source, "soils", soil_id + ".json")))
            for name, args in PRESETS:
                W = tractor["front_axle_load_N"] * (1.0 if name == "paper" else 0.5)
                library = json.loads(subprocess.run(
                    [os.path.join(apps, "soil-sinkage"), "--soil", soil_id, "--tractor", "t6-180"] + args,
                    capture_output=True, text=True, check=True, env=env).stdout)
                cases.append({"label": soil_id + "/" + name, "soil": soil, "tractor": tractor,
                              "preset": {"paper": "paper", "extended-rolling": "rolling",
                                         "extended-locked": "locked"}[name], "W": W,
                              "library": dict(library["torque"], theta_s_rad=library["theta_s_rad"])})
        path = os.path.join(tmp, "cases.json")
        json.dump(cases, open(path, "w"))
        scipy_runs = [json.loads(line) for line in subprocess.run(
            [sys.executable, os.path.join(here, "scipy_model.py"), path], capture_output=True, text=True,
            check=True).stdout.splitlines()]
        # The ratio of the slowest case of each (the limit a study runs at), and per case.
        slowest = max(contact, key=lambda label: contact[label][0])
        scipy_slowest = max(scipy_runs, key=lambda run: run["seconds"])
        ratio = scipy_slowest["seconds"] * 1e6 / contact[slowest][0]
        smallest, smallest_label, worst_scipy_error = float("inf"), "", 0.0
        for case, run in zip(cases, scipy_runs):
            case_ratio = run["seconds"] * 1e6 / contact[case["label"]][0]
            if case_ratio < smallest:
                smallest, smallest_label = case_ratio, case["label"]
            for key, value in run["values"].items():
                if case["library"].get(key):
                    worst_scipy_error = max(worst_scipy_error, relative(value, case["library"][key]))
        row("  SciPy, slowest case against slowest case", ">= 400x", "%.0fx" % ratio, verdict(ratio >= 400),
            "%.2f ms (%s) / %.2f us (%s)" % (scipy_slowest["seconds"] * 1e3, scipy_slowest["label"],
                                            contact[slowest][0], slowest))
        row("  SciPy, case by case: the smallest ratio", "", "%.0fx" % smallest, "",
            "%s; SciPy vs the library %.0e" % (smallest_label, worst_scipy_error))

        # 3. Filter-mode throughput, and the parse + format floor under it.
        rng = random.Random(1)
        path = os.path.join(tmp, "rows.csv")
        with open(path, "w") as f:
            f.write("wheel_load_N,n,k_c,k_phi,cohesion_Pa,friction_angle_deg\n")
            for _ in range(options.rows):
                v = lambda x: x * rng.uniform(0.8, 1.2)
                f.write("%.3f,%.5f,%.4f,%.1f,%.2f,%.4f\n" % (rng.uniform(4000, 12000), v(1.01), v(60), v(5880000),
                                                             v(3100), v(29.8)))
        tool = best_cpu([os.path.join(apps, "soil-sinkage"), "--soil", "fertile-loam", "--from", "-"], 3,
                        stdin_path=path, env=env)
        floor = best_cpu([os.path.join(build, "benchmarks", "dutycycle_filter_floor")], 3, stdin_path=path, env=env)
        rate, floor_rate = options.rows / tool, options.rows / floor
        row("soil-sinkage --from - (%d rows)" % options.rows, ">= 300000 /s", "%.0f /s" % rate, verdict(rate >= 300000),
            "one core, CPU time")
        row("  parse + format floor (same rows)", "", "%.0f /s" % floor_rate, "")
        row("  filter mode / floor", "<= 2x", "%.2fx" % (tool / floor), verdict(tool <= 2 * floor),
            "the solve: %.2f us a row" % ((tool - floor) / options.rows * 1e6))

        # 4. --stream: throughput and per-sample latency.
        contact_path = os.path.join(tmp, "contact.json")
        subprocess.run([os.path.join(apps, "soil-sinkage"), "-o", contact_path], check=True, env=env)
        stream = [os.path.join(apps, "dutycycle-gen"), "--contact", contact_path, "--stream"]
        lines = "t_s,wheel_angle_deg\n" + "".join("%.6f,%.6f\n" % (i / 1000.0, 300.0 * ((i // 2000) % 2 * 2 - 1) *
                                                                    ((i % 2000) / 1000.0 - 1)) for i in range(options.stream_samples))
        start = time.monotonic()
        subprocess.run(stream, input=lines, text=True, stdout=subprocess.DEVNULL, check=True, env=env)
        throughput = options.stream_samples / (time.monotonic() - start)
        process = subprocess.Popen(stream, stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env, bufsize=0)
        fd = process.stdout.fileno()
        # The provenance and the header come with the first sample's row, not before it.
        os.write(process.stdin.fileno(), b"t_s,wheel_angle_deg\n0.000000,0.000000\n")
        pending = b""
        while pending.count(b"\n") < 4:
            pending += os.read(fd, 65536)
        latencies = []
        for i in range(1, 10001):
            start = time.perf_counter()
            os.write(process.stdin.fileno(), b"%.6f,%.6f\n" % (i / 1000.0, 0.1 * i % 600))
            data = b""
            while not data.endswith(b"\n"):
                select.select([fd], [], [], 5)
                data += os.read(fd, 65536)
            latencies.append(time.perf_counter() - start)
        process.stdin.close()
        process.wait()
        latencies.sort()
        p50 = latencies[len(latencies) // 2] * 1e6
        p99 = latencies[int(len(latencies) * 0.99)] * 1e6
        row("dutycycle-gen --stream throughput", ">= 100000 /s", "%.0f /s" % throughput, verdict(throughput >= 100000),
            "wall time through pipes")
        row("dutycycle-gen --stream latency p50 / p99", "p99 <= 40 us", "%.0f / %.0f us" % (p50, p99), verdict(p99 <= 40),
            "round trip through two pipes")

        # 5. A 10 s lock-to-lock cycle at 1 kHz, as a process.
        cpu_ms = best_cpu([os.path.join(apps, "dutycycle-gen"), "--soil", "fertile-loam", "--wheel-rate-deg-per-s",
                           "135.9147229722", "-o", os.path.join(tmp, "dc.csv")], 5, env=env) * 1000
        start_ms = best_cpu([os.path.join(apps, "dutycycle-gen"), "--soil", "fertile-loam", "--maneuver", "ramp-hold",
                             "--target-deg", "1", "--wheel-rate-deg-per-s", "50", "--hold-s", "0.002", "-o",
                             os.path.join(tmp, "short.csv")], 5, env=env) * 1000
        row("dutycycle-gen lock-to-lock 10 s at 1 kHz", "<= 20 ms CPU", "%.1f ms" % cpu_ms, verdict(cpu_ms <= 20),
            "process time; %.1f ms of it start-up" % start_ms)
    co_simulation(build, apps, env, options)
    controller(build, source, env, options)
    print("load average %.1f at the end" % os.getloadavg()[0])
    return 0


TRANSIENT_FINE_GRID = "64x32"  # twice the default shear grid (32 x 16) each way


def transient_grid_error(apps, env, tmp, args):
    """The shear grid's accuracy at the default grid for a run like a benchmark's (dutycycle-gen,
    T6.180, 1 kHz): the largest difference of the hub torque M_R against TRANSIENT_FINE_GRID's
    over the run (where the torque turns fast, a small lag is a large difference) and that of the
    peaks, both relative to the fine grid's largest |M_R|."""
    columns = []
    for grid in ([], ["--transient-grid", TRANSIENT_FINE_GRID]):
        path = os.path.join(tmp, "grid.csv")
        subprocess.run([os.path.join(apps, "dutycycle-gen"), "--model", "transient", "--tractor", "t6-180", "-o",
                        path] + args + grid, check=True, env=env)
        lines = [line for line in open(path) if not line.startswith("#")]
        index = lines[0].strip().split(",").index("M_R_Nm")
        columns.append([float(line.split(",")[index]) for line in lines[1:]])
    scale = max(abs(m) for m in columns[1])
    worst = max(abs(a - b) for a, b in zip(*columns))
    peak = abs(max(abs(m) for m in columns[0]) - scale)
    return "M vs %s shear grid: max diff %.2f %%, peak %.2f %% of max|M|" % (
        TRANSIENT_FINE_GRID, 100.0 * worst / scale, 100.0 * peak / scale)


def sinkage_field(build, results):
    """The sinkage field's step (model.md §14) per sample, each run's best repetition, next to the
    default grid's accuracy from the grid study (against a 96 x 4 grid, 5 ms samples)."""
    import sinkage_grid_study
    step = {}
    for b in results:
        if b["name"].startswith("BM_SinkageStep") and b.get("run_type") == "iteration":
            step[b["label"]] = min(b["time_per_sample"] * 1e6, step.get(b["label"], float("inf")))
    if not step:
        return
    with tempfile.TemporaryDirectory() as tmp:
        pivot_s, pivot_R, roll_s, roll_R = sinkage_grid_study.accuracy(build, tmp, [(24, 4)])[(24, 4)]
    for label, us in step.items():
        kind = (pivot_s, pivot_R) if "/pivot" in label else (roll_s, roll_R)
        # The issue's 10 us is both fields' (shear and sinkage) per wheel and sample at 1 kHz.
        row("sinkage field step, one wheel " + label, "<= 10 us (both fields)", "%.1f us" % us,
            verdict(us <= 10) if "dt=1ms" in label else "",
            "vs 96x4 grid: s %.1e, R %.1e of max|R|" % kind)


def fmu_instructions(build, env):
    # Instructions per DoStep (callgrind counts them, unlike a clock, the same on a loaded
    # machine): only inside fmu::Unit::do_step, divided by its number of calls, over one whole
    # period of the sweep (BM_FmuDoStepPeriod: 6 283 steps, run once). The same window is timed
    # natively beside it, so that the count and the time are of the same steps: the transient
    # step's cost follows the state (its first few hundred steps are its dearest), and a
    # window of a timed run under valgrind (as many steps as fit in --benchmark_min_time at
    # valgrind's speed) is not the window the native figure averages over.
    if not shutil.which("valgrind"):
        row("FMU DoStep instructions per sample", "", "not measured (no valgrind)", "")
        return
    bench = os.path.join(build, "benchmarks", "dutycycle_benchmarks")
    for arg, label in (("0", "paper"), ("1", "extended rolling"), ("2", "transient 2 m/s")):
        name = "BM_FmuDoStepPeriod/%s/iterations:6283$" % arg
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "callgrind.out")
            subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out,
                            "--toggle-collect=dutycycle::fmu::Unit::do_step(double, double)", bench,
                            "--benchmark_filter=" + name], capture_output=True, check=True, env=env)
            lines = open(out).read().splitlines()
            total = next(int(l.split()[1]) for l in lines if l.startswith("summary:"))
            # callgrind names a function once, "(id) name", and by "(id)" after that.
            ids = {l.split()[0].split("=")[1] for l in lines if "Unit::do_step" in l and "=(" in l}
            calls = sum(int(lines[i + 1].split()[0][len("calls="):]) for i, l in enumerate(lines)
                        if l.startswith("cfn=") and l.split()[0][4:] in ids and lines[i + 1].startswith("calls="))
        # The same window natively (best CPU time of 5 runs).
        ns = min(json.loads(subprocess.run([bench, "--benchmark_format=json", "--benchmark_filter=" + name],
                                           capture_output=True, text=True, check=True,
                                           env=env).stdout)["benchmarks"][0]["cpu_time"] for _ in range(5))
        row("FMU DoStep instructions per sample, " + label, "", "%.0f" % (total / calls), "",
            "callgrind, one period of the sweep (%d steps); natively %.3f us a step, %.1f instructions/ns"
            % (calls, ns / 1000.0, total / calls / ns))

CONTROLLER_PRESETS = ("paper", "extended-rolling", "transient")


def callgrind_instructions(program, args, env):
    """The instructions executed inside dc_rt_step (inclusive) in one run."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        subprocess.run(["valgrind", "--tool=callgrind", "--toggle-collect=dc_rt_step", "--callgrind-out-file=" + out,
                        program, *args], capture_output=True, check=True, env=env)
        for line in open(out):
            if line.startswith("totals:"):
                return int(line.split()[1])
    raise RuntimeError("callgrind wrote no totals")


def qemu_instructions(emulator, program, args):
    """The guest instructions qemu executes between the program's two getppid() markers: one
    instruction per translation block (-singlestep), each execution logged (-d exec,nochain),
    the markers from -strace in the same log; awk counts, the log is never stored."""
    command = " ".join([*emulator, "-singlestep", "-d", "exec,nochain", "-strace", "-D", "/dev/stderr", program, *args])
    count = subprocess.run(["sh", "-c", command + " 2>&1 >/dev/null | awk '/getppid/ {m++; next} "
                            "m == 1 && /^Trace/ {n++} END {print n + 0, m + 0}'"],
                           capture_output=True, text=True, check=True).stdout.split()
    if int(count[1]) < 2:
        raise RuntimeError("qemu's log had %s of rt_step_cost's two markers" % count[1])
    return int(count[0])


def controller(build, source, env, options):
    # 7. The portable C library on the controller: CPU time and instructions per step.
    program = os.path.join(build, "benchmarks", "rt_step_cost")
    for preset in CONTROLLER_PRESETS:
        steps = 2000 if preset == "transient" else 100000
        best = min(json.loads(subprocess.run([program, source, preset, str(steps)], capture_output=True, text=True,
                                             check=True, env=env).stdout)["cpu_us_per_step"] for _ in range(3))
        n1, n2 = (100, 300) if preset == "transient" else (1000, 3000)
        ir = (callgrind_instructions(program, [source, preset, str(n2)], env) -
              callgrind_instructions(program, [source, preset, str(n1)], env)) / (n2 - n1)
        row("dc_rt_step per sample, %s (libdutycycle_rt.so)" % preset, "", "%.3f us" % best, "",
            "x86_64: %.0f instructions per step (callgrind); T6.180, moist heavy clay" % ir)
    if options.arm_build:
        emulator = ["qemu-arm-static", "-L", "/usr/arm-linux-gnueabi", "-E", "LD_LIBRARY_PATH=/usr/arm-linux-gnueabi/lib"]
        arm_program = os.path.join(options.arm_build, "tests", "controller", "rt_step_cost")
        for preset in CONTROLLER_PRESETS:
            steps, warmup = (20, 20) if preset == "transient" else (200, 100)
            n = qemu_instructions(emulator, arm_program, [source, preset, str(steps), str(warmup)]) / steps
            # A Cortex-A9 (dual issue) retires 0.5 to 1 instruction per cycle on such code: an
            # estimate of the time on a cRIO-906x at 667 MHz, not a measurement.
            row("dc_rt_step instructions, %s, armel (ARMv7-A, VFPv3)" % preset, "", "%.0f per step" % n, "",
                "%.1f-%.1f us on a 667 MHz Cortex-A9 at 1-0.5 instructions per cycle (estimate)" %
                (n / 667.0, n / 333.5))
    return 0


def co_simulation(build, apps, env, options):
    # 6. The co-simulation step per sample, and the server's round trip at 1 kHz.
    out = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_benchmarks"), "--benchmark_format=json",
                          "--benchmark_filter=BM_RtStep", "--benchmark_min_time=0.5"], capture_output=True, text=True,
                         check=True, env=env).stdout
    for b in json.loads(out)["benchmarks"]:
        us = b["cpu_time"] / 1000.0  # ns
        row("dc_rt_step per sample, " + b["label"], "<= 5 us", "%.3f us" % us, "met" if us <= 5 else "MISSED",
            "T6.180, moist heavy clay")
    # The FMI unit's DoStep (fmu::Unit::do_step, what fmi2DoStep/fmi3DoStep call); the transient
    # preset solves each wheel's shear field, so it is held to the 1 kHz scan's budget.
    out = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_benchmarks"), "--benchmark_format=json",
                          "--benchmark_filter=BM_FmuDoStep/", "--benchmark_min_time=0.5"], capture_output=True,
                         text=True, check=True, env=env).stdout
    for b in json.loads(out)["benchmarks"]:
        us = b["cpu_time"] / 1000.0  # ns
        target = 100 if "transient" in b["label"] else 5
        row("FMU DoStep per sample, " + b["label"], "<= %d us" % target, "%.3f us" % us,
            "met" if us <= target else "MISSED", "T4.75.4RM, fertile loam")
    fmu_instructions(build, env)
    with tempfile.TemporaryDirectory() as tmp:
        stats_path = os.path.join(tmp, "stats.json")
        server = subprocess.Popen([os.path.join(apps, "dutycycle-rt"), "--listen", "127.0.0.1:0", "--stats", stats_path,
                                   "--soil", "fertile-loam"], stderr=subprocess.PIPE, env=env)
        line = server.stderr.readline().decode()
        port = line.split("listening on 127.0.0.1:")[1].split()[0]
        client = subprocess.run([os.path.join(build, "benchmarks", "rt_roundtrip"), "127.0.0.1", port,
                                 str(options.rt_seconds), "1000"], capture_output=True, text=True, check=True)
        server.send_signal(signal.SIGTERM)
        server.communicate(timeout=30)
        r = json.loads(client.stdout)
        stats = json.load(open(stats_path))
        ok = r["p99_us"] <= 100 and r["p99_9_us"] <= 250 and r["lost"] == 0 and r["out_of_order"] == 0
        row("dutycycle-rt round trip, 1 kHz, %.0f s" % options.rt_seconds, "p99 <= 100 us, p99.9 <= 250 us",
            "%.0f / %.0f / %.0f us" % (r["p50_us"], r["p99_us"], r["p99_9_us"]), "met" if ok else "MISSED",
            "p50/p99/p99.9; max %.0f us; %d sent, %d lost, %d out of order" % (r["max_us"], r["sent"], r["lost"],
                                                                              r["out_of_order"]))
        lat = stats["latency_us"]
        row("  in the server: compute / receive-to-send", "", "p99 %.1f / %.1f us" % (lat["compute"]["p99"],
                                                                                  lat["receive_to_send"]["p99"]), "",
            "p99.9 %.1f / %.1f us, max %.0f / %.0f us" % (lat["compute"]["p99_9"], lat["receive_to_send"]["p99_9"],
                                                         lat["compute"]["max"], lat["receive_to_send"]["max"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
