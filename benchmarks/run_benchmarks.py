#!/usr/bin/python3
"""Runs the benchmarks and prints each figure next to its target and the accuracy reached.

Usage: benchmarks/run_benchmarks.py [--build build] [--rows 1000000] [--stream-samples 100000]
                                    [--rt-seconds 60] [--only all|rt]

Measured in one run on this machine:
  * contact + all torque terms per case (Google Benchmark, in-process), with the largest
    relative deviation of θs and every torque term from the test suite's independent
    long-double reference, per shipped soil and preset (T6.180, the heavier case);
  * soil-sinkage filter mode: rows/s through the real executable on one core, random wheel
    loads and soil parameters (±20 % around fertile loam);
  * dutycycle-gen --stream: samples/s through a pipe, and the latency of one sample (write a
    line, wait for its row) as p50 and p99;
  * a 10 s lock-to-lock cycle at 1 kHz: process time (user + system) of dutycycle-gen;
  * co-simulation (model.md §12): the step per sample (Google Benchmark, T6.180 on moist heavy
    clay, every preset), and the round trip through dutycycle-rt on loopback at 1 kHz for
    --rt-seconds (60 by default: outside CI), one request per period, each reply awaited.
Speed is never asserted in the test suite; this script is where it is measured.
"""
import argparse
import json
import os
import random
import resource
import select
import signal
import statistics
import subprocess
import sys
import tempfile
import time


def row(figure, target, measured, verdict, accuracy=""):
    print("%-46s %-16s %-18s %-8s %s" % (figure, target, measured, verdict, accuracy))


def child_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(os.path.dirname(__file__), "..", "build"))
    parser.add_argument("--rows", type=int, default=1000000)
    parser.add_argument("--stream-samples", type=int, default=100000)
    parser.add_argument("--rt-seconds", type=float, default=60.0)
    parser.add_argument("--only", choices=["all", "rt"], default="all")
    options = parser.parse_args()
    build = os.path.abspath(options.build)
    apps = os.path.join(build, "apps")
    source = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
    env = dict(os.environ, LC_ALL="C", DUTYCYCLE_DATA_DIR=source)
    print("machine: %s, %d cores" % (os.uname().machine, os.cpu_count()))
    row("figure", "target", "measured", "verdict", "accuracy")

    if options.only == "rt":
        return co_simulation(build, apps, env, options)
    # 1. Contact + torque per case.
    out = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_benchmarks"), "--benchmark_format=json",
                          "--benchmark_min_time=0.3"], capture_output=True, text=True, check=True, env=env).stdout
    results = json.loads(out)["benchmarks"]
    contact = [b for b in results if b["name"].startswith("BM_ContactAndTorque")]
    for b in contact:
        us = b["cpu_time"] if b["time_unit"] == "us" else b["cpu_time"] / 1000.0
        error = b["max_rel_error_vs_reference"]
        ok = us <= 5.0 and error <= 1e-10
        row("contact+torque " + b["label"], "<= 5 us, 1e-10", "%.2f us" % us, "met" if ok else "MISSED",
            "max rel. error %.1e" % error)
    worst = max(b["cpu_time"] for b in contact)
    row("  slowest case against the SciPy 0.8 ms", "several 100x", "%.0fx" % (800.0 / worst), "", "")
    for b in results:
        if b["name"] == "BM_LockToLockDutyCycle":
            row("duty-cycle chain in-process (10 s, 1 kHz)", "", "%.2f ms" % b["cpu_time"], "", "")
        if b["name"] == "BM_CatalogTables":
            row("whole catalog's tables in-process (16)", "", "%.0f ms" % b["cpu_time"], "", "")

    with tempfile.TemporaryDirectory() as tmp:
        # 2. Filter-mode throughput.
        rng = random.Random(1)
        path = os.path.join(tmp, "rows.csv")
        with open(path, "w") as f:
            f.write("wheel_load_N,n,k_c,k_phi,cohesion_Pa,friction_angle_deg\n")
            for _ in range(options.rows):
                v = lambda x: x * rng.uniform(0.8, 1.2)
                f.write("%.3f,%.5f,%.4f,%.1f,%.2f,%.4f\n" % (rng.uniform(4000, 12000), v(1.01), v(60), v(5880000),
                                                             v(3100), v(29.8)))
        before = child_cpu()
        start = time.monotonic()
        with open(path) as f:
            subprocess.run([os.path.join(apps, "soil-sinkage"), "--soil", "fertile-loam", "--from", "-"], stdin=f,
                           stdout=subprocess.DEVNULL, check=True, env=env)
        wall = time.monotonic() - start
        cpu = child_cpu() - before
        rate = options.rows / cpu
        row("soil-sinkage --from - (%d rows)" % options.rows, ">= 200000 /s", "%.0f /s" % rate,
            "met" if rate >= 200000 else "MISSED", "one core, %.1f s wall" % wall)

        # 3. --stream: throughput and per-sample latency.
        contact = os.path.join(tmp, "contact.json")
        subprocess.run([os.path.join(apps, "soil-sinkage"), "-o", contact], check=True, env=env)
        stream = [os.path.join(apps, "dutycycle-gen"), "--contact", contact, "--stream"]
        lines = "t_s,wheel_angle_deg\n" + "".join("%.6f,%.6f\n" % (i / 1000.0, 300.0 * ((i // 2000) % 2 * 2 - 1) *
                                                                    ((i % 2000) / 1000.0 - 1)) for i in range(options.stream_samples))
        start = time.monotonic()
        subprocess.run(stream, input=lines, text=True, stdout=subprocess.DEVNULL, check=True, env=env)
        throughput = options.stream_samples / (time.monotonic() - start)
        process = subprocess.Popen(stream, stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env, bufsize=0)
        fd = process.stdout.fileno()
        os.write(process.stdin.fileno(), b"t_s,wheel_angle_deg\n")
        pending = b""
        header_lines = 0
        while header_lines < 3:
            pending += os.read(fd, 65536)
            header_lines = pending.count(b"\n")
        latencies = []
        for i in range(10000):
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
        row("dutycycle-gen --stream throughput", ">= 100000 /s", "%.0f /s" % throughput,
            "met" if throughput >= 100000 else "MISSED", "")
        row("dutycycle-gen --stream latency p50 / p99", "p99 <= 50 us", "%.0f / %.0f us" % (p50, p99),
            "met" if p99 <= 50 else "MISSED", "round trip through two pipes")

        # 4. A 10 s lock-to-lock cycle at 1 kHz, as a process.
        before = child_cpu()
        subprocess.run([os.path.join(apps, "dutycycle-gen"), "--soil", "fertile-loam", "--wheel-rate-deg-per-s",
                        "135.9147229722", "-o", os.path.join(tmp, "dc.csv")], check=True, env=env)
        cpu_ms = (child_cpu() - before) * 1000
        row("dutycycle-gen lock-to-lock 10 s at 1 kHz", "< 50 ms CPU", "%.1f ms" % cpu_ms,
            "met" if cpu_ms < 50 else "MISSED", "process time, user + system")
    return co_simulation(build, apps, env, options)


def co_simulation(build, apps, env, options):
    # 5. The co-simulation step per sample, and the server's round trip at 1 kHz.
    out = subprocess.run([os.path.join(build, "benchmarks", "dutycycle_benchmarks"), "--benchmark_format=json",
                          "--benchmark_filter=BM_RtStep", "--benchmark_min_time=0.5"], capture_output=True, text=True,
                         check=True, env=env).stdout
    for b in json.loads(out)["benchmarks"]:
        us = b["cpu_time"] / 1000.0  # ns
        row("dc_rt_step per sample, " + b["label"], "<= 5 us", "%.3f us" % us, "met" if us <= 5 else "MISSED",
            "T6.180, moist heavy clay")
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
