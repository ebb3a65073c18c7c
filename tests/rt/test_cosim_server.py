#!/usr/bin/python3
"""dutycycle-rt on the loopback interface (model.md §12), one case per run, each bounded in
count and time:

  protocol   the reply layout, stale and duplicate sequences, the rod input, usage errors,
             stopping by count, by time and by signal with the statistics file
  ipv6       [::1] answers (exit 77, CTest's "skipped", on a host without IPv6)
  load       10 000 requests at a 1 kHz pace (10 s) and a burst as fast as possible: no loss,
             the order kept
  bad_input  1 000 malformed datagrams mixed with 2 000 good ones: each counted by its reason,
             answered only where the header is readable, the good replies undisturbed
  watchdog   no input for the watchdog period: fail-safe, flagged, then input resumes
  replay     share/cosim/replay.py replays a bench log through the server

Usage: test_cosim_server.py --case CASE --bin-dir DIR --library PATH --source-dir SRC [--preload R]
"""
import json
import math
import os
import random
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cosim_support as cs  # noqa: E402

SKIPPED = 77  # the exit status CTest reports as a skip (SKIP_RETURN_CODE in tests/CMakeLists.txt)


def catalogs(src):
    return ["--soil", os.path.join(src, "soils/fertile-loam.json"), "--tractor",
            os.path.join(src, "tractors/t4-75-4rm.json"), "--bench", os.path.join(src, "share/bench/paper-platform.json")]


def angle(i):
    """A wheel angle that sweeps both ways within the locks."""
    return 600.0 * math.sin(2 * math.pi * i / 4000.0)


def run_tool(o, args, timeout=30):
    return subprocess.run([os.path.join(o.bin_dir, "dutycycle-rt")] + args, capture_output=True, text=True,
                          env=cs.child_env(), timeout=timeout)


def validate(check, o, stats_path, name):
    document = json.load(open(stats_path))
    try:
        import jsonschema
    except ImportError:  # a missing prerequisite fails, with its hint; the counts are checked anyway
        check("%s: the statistics file is valid against its schema" % name, False,
              "python3-jsonschema is not installed (apt install python3-jsonschema; share/quickstart.sh "
              "installs it as root)")
        return document
    schema = json.load(open(os.path.join(o.source_dir, "schemas/dutycycle-rt-stats.schema.json")))
    errors = list(jsonschema.Draft7Validator(schema).iter_errors(document))
    check("%s: the statistics file is valid against its schema" % name, not errors, [e.message for e in errors[:3]])
    return document


def case_protocol(o, check):
    src = o.source_dir
    # Usage errors, before anything listens.
    for args, code, needle in [(["--listen", "localhost:5005"], 64, "--listen"),
                               (["--listen", "127.0.0.1:65536"], 64, "--listen"),
                               (["--listen", "127.0.0.1"], 64, "--listen"),
                               (["--listen", "::1:5005"], 64, "--listen"),
                               (["--watchdog-ms", "0"], 64, "--watchdog-ms"),
                               (["--watchdog-ms", "nan"], 64, "--watchdog-ms"),
                               (["--max-datagrams", "-3"], 64, "--max-datagrams"),
                               (["--duration-s", "-1"], 64, "--duration-s"),
                               (["--contact", "x.json", "--soil", "asphalt"], 64, "--contact"),
                               (["--soil", "no-such-soil"], 66, "no-such-soil"),
                               (["--stats", "/no/such/dir/stats.json", "--listen", "127.0.0.1:0"], 73, "/no/such/dir")]:
        r = run_tool(o, catalogs(src)[2:] + args)
        check("usage %s: exit %d naming %s" % (" ".join(args), code, needle),
              r.returncode == code and needle in r.stderr and r.stderr.count("\n") == 1, "%d %r" % (r.returncode, r.stderr))
    busy = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    busy.bind(("127.0.0.1", 0))
    r = run_tool(o, ["--listen", "127.0.0.1:%d" % busy.getsockname()[1]])
    check("a port in use: exit 69, cannot listen", r.returncode == 69 and "cannot listen" in r.stderr, r.stderr)
    busy.close()

    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.json")
        server = cs.Server(o.bin_dir, catalogs(src) + ["--stats", stats, "--watchdog-ms", "10000"])
        first = server.ask(cs.request(7, 0.0, -300.0))
        check("a reply: magic, layout 1, the sequence echoed, reserved 0", first is not None and first["sequence"] == 7)
        check("  the first sample is at rest: 0 bar on both valves", first["p_A"] == 0.0 and first["p_B"] == 0.0)
        moving = server.ask(cs.request(8, 0.001, -299.0))
        check("moving toward +u: valve A, bit 0x20 clear, valve B 0 bar",
              moving["p_A"] > 0 and moving["p_B"] == 0.0 and not moving["status"] & cs.VALVE_B, moving)
        again = server.ask(cs.request(8, 0.002, -100.0))
        check("a duplicate sequence: answered with 0x1, the outputs held",
              again["status"] == moving["status"] | cs.NOT_INTEGRATED and again["force"] == moving["force"]
              and again["p_A"] == moving["p_A"], again)
        older = server.ask(cs.request(3, 0.003, -100.0))
        check("an older sequence: 0x1 as well", older["status"] & cs.NOT_INTEGRATED and older["sequence"] == 3)
        back = server.ask(cs.request(9, 0.002, -301.0))
        check("moving toward -u (the duplicate did not enter the rate): valve B, bit 0x20",
              back["status"] == cs.VALVE_B and back["p_B"] > 0 and back["p_A"] == 0.0, back)
        same_time = server.ask(cs.request(10, 0.002, -302.0))
        check("a new sequence with a time that does not increase: 0x1", same_time["status"] & cs.NOT_INTEGRATED)
        rod = server.ask(cs.request(11, 0.003, -0.04, rod=True))
        check("flag bit 0: the input is the rod position", rod["u"] == -0.04 and not rod["status"] & cs.INPUT_ERROR, rod)
        beyond = server.ask(cs.request(12, 0.004, 0.2, rod=True))
        check("a rod position beyond the stops: 0x40|0x1, 0 bar",
              beyond["status"] == cs.INPUT_ERROR | cs.NOT_INTEGRATED and beyond["p_A"] == beyond["p_B"] == 0.0, beyond)
        code, err = server.stop(signal.SIGINT)
        check("SIGINT ends the server with exit 0 and the statistics on stderr",
              code == 0 and "8 in, 8 out" in err and "1 input errors" in err, err)
        doc = validate(check, o, stats, "SIGINT")
        d = doc["datagrams"]
        # compute_us is the model's time: 0 where the model did not run (a duplicate or older
        # sequence, an input error), above 0 where it ran (the same-time sample ran and refused),
        # and the largest of those is the statistics' exact maximum.
        timed = [first, moving, back, same_time, rod]
        check("  compute_us: exactly 0 on the replies that did not run the model",
              [r["compute_us"] for r in (again, older, beyond)] == [0.0, 0.0, 0.0],
              [r["compute_us"] for r in (again, older, beyond)])
        check("  compute_us: above 0 on the 5 that ran it, their largest the statistics' compute max",
              all(r["compute_us"] > 0 for r in timed)
              and max(r["compute_us"] for r in timed) == doc["latency_us"]["compute"]["max"],
              ([r["compute_us"] for r in timed], doc["latency_us"]["compute"]))
        check("  counts: 8 in and out, 4 integrated, 3 stale, 1 input error, stopped by signal",
              (d["in"], d["out"], d["integrated"], d["stale"], d["input_errors"], doc["stopped_by"])
              == (8, 8, 4, 3, 1, "signal"), d)
        check("  the compute latency counts the steps (the 5 new sequences)",
              doc["latency_us"]["compute"]["count"] == 5, doc["latency_us"])

        # Stopping by itself: a count, a duration.
        server = cs.Server(o.bin_dir, catalogs(src) + ["--max-datagrams", "3", "--stats", stats])
        for i in range(3):
            server.send(cs.request(i + 1, i * 1e-3, 0.0))
        code, err = server.stop(sig=None)
        doc = json.load(open(stats))
        check("--max-datagrams 3 ends after the third, exit 0", code == 0 and doc["stopped_by"] == "max_datagrams"
              and doc["datagrams"]["in"] == 3, err)
        server = cs.Server(o.bin_dir, catalogs(src) + ["--duration-s", "0.5", "--stats", stats])
        code, err = server.stop(sig=None)  # (Server.stop waits 10 s at most, then kills)
        doc = json.load(open(stats))
        check("--duration-s 0.5 ends by itself, not before its 0.5 s", code == 0 and doc["stopped_by"] == "duration"
              and doc["run_s"] >= 0.5, "%s %r" % (err, doc.get("run_s")))
        server = cs.Server(o.bin_dir, catalogs(src))
        server.ask(cs.request(1, 0.0, 0.0))
        code, err = server.stop(signal.SIGTERM)
        check("SIGTERM ends it cleanly too", code == 0 and "1 in, 1 out" in err, err)


def case_ipv6(o, check):
    """[::1] answers, where the host has IPv6; where it has not, the exit status tells CTest the
    case was skipped (SKIP_RETURN_CODE, tests/CMakeLists.txt), and .ci/run fails on a skip."""
    try:
        probe = socket.socket(socket.AF_INET6, socket.SOCK_DGRAM)
        probe.bind(("::1", 0))
        probe.close()
    except OSError as e:
        print("SKIP IPv6: cannot bind a socket to ::1 on this host (%s)" % e)
        sys.exit(SKIPPED)
    server = cs.Server(o.bin_dir, catalogs(o.source_dir), listen="[::1]:0")
    r = server.ask(cs.request(1, 0.0, 10.0))
    code, err = server.stop()
    check("IPv6: [::1] answers", server.family == socket.AF_INET6 and r is not None and code == 0, err)


def case_load(o, check):
    server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", "1000"])
    sock = server.sock
    sock.setblocking(False)
    # 10 000 requests at a 1 kHz pace: sent on an absolute schedule, replies taken as they come.
    n, period = 10000, 1e-3
    replies = []
    start = time.monotonic()
    for i in range(n):
        due = start + i * period
        while True:
            try:
                replies.append(sock.recv(4096))
            except BlockingIOError:
                pass
            delay = due - time.monotonic()
            if delay <= 0:
                break
            time.sleep(min(delay, 2e-4))
        sock.send(cs.request(i + 1, i * period, angle(i)))
    deadline = time.monotonic() + 5
    while len(replies) < n and time.monotonic() < deadline:
        try:
            replies.append(sock.recv(4096))
        except BlockingIOError:
            time.sleep(1e-3)
    elapsed = time.monotonic() - start
    sequences = [cs.reply(r)["sequence"] for r in replies]
    check("1 kHz pace: 10 000 requests, 10 000 replies (%.1f s)" % elapsed, len(replies) == n, len(replies))
    check("  in the order sent", sequences == list(range(1, n + 1)))
    check("  every one integrated", all(not cs.reply(r)["status"] & (cs.NOT_INTEGRATED | cs.INPUT_ERROR) for r in replies))
    # A burst as fast as possible, one datagram answered before the next is sent.
    sock.setblocking(True)
    sock.settimeout(2)
    lost, order_kept, base = 0, True, n
    start = time.monotonic()
    for i in range(20000):
        sock.send(cs.request(base + i + 1, (base + i) * period, angle(base + i)))
        try:
            order_kept &= cs.reply(sock.recv(4096))["sequence"] == base + i + 1
        except socket.timeout:
            lost += 1
    rate = 20000 / (time.monotonic() - start)
    check("a burst of 20 000 round trips as fast as possible (%.0f /s): none lost, order kept" % rate,
          lost == 0 and order_kept, lost)
    # A blast: 500 datagrams back to back without waiting, then their replies.
    base += 20000
    for i in range(500):
        sock.send(cs.request(base + i + 1, (base + i) * period, angle(base + i)))
    blast = []
    try:
        while len(blast) < 500:
            blast.append(cs.reply(sock.recv(4096))["sequence"])
    except socket.timeout:
        pass
    check("a blast of 500 unanswered datagrams: all answered, in order", blast == list(range(base + 1, base + 501)),
          len(blast))
    code, err = server.stop()
    check("the server counted 30 500 in and out, none lost", code == 0 and "30500 in, 30500 out, 30500 integrated" in err,
          err)


def malformed_datagrams(rng):
    """1 000 bad datagrams: (bytes, reason, answered); every reason the server counts, each
    non-finite or out-of-range field (time, input, speed) on its own."""
    good = cs.request(1, 0.0, 0.0)
    bad = []
    for k in range(1000):
        kind = k % 15
        if kind == 0:  # random bytes of a random length (never the right size)
            length = rng.choice([n for n in range(0, 120) if n != 40])
            bad.append((bytes(rng.getrandbits(8) for _ in range(length)), "wrong_size", False))
        elif kind == 1:  # truncated
            bad.append((good[:rng.randrange(0, 40)], "wrong_size", False))
        elif kind == 2:  # oversized, up to a jumbo datagram
            bad.append((good + bytes(rng.randrange(1, 1500)), "wrong_size", False))
        elif kind == 3:  # random 40 bytes (a valid magic by chance has odds 2^-32)
            data = bytes(rng.getrandbits(8) for _ in range(40))
            bad.append((data, "wrong_magic" if data[:4] != b"DCRT" else None, False))
        elif kind == 4:
            bad.append((cs.request(1, 0.0, 0.0, magic=0x44435255), "wrong_magic", False))
        elif kind == 5:  # the whole datagram little-endian, as a sender that flattens the wrong way
            bad.append((struct.pack("<IHHIIddd", cs.MAGIC, 1, 0, 5, 0, 0.1, 10.0, 0.0), "byte_swapped", False))
        elif kind == 6:
            bad.append((cs.request(1, 0.0, 0.0, version=rng.choice([0, 2, 256, 65535])), "wrong_version", False))
        elif kind == 7:
            bad.append((cs.request(1, rng.choice([math.nan, math.inf]), 0.0), "not_finite", True))
        elif kind == 8:
            bad.append((cs.request(1, 1.0, rng.choice([math.nan, -math.inf]), v=0.0), "not_finite", True))
        elif kind == 9:  # huge but finite values: out of range, answered with the fail-safe
            bad.append((cs.request(1, rng.choice([1e300, -1e20]), 0.0) if k % 2 else cs.request(1, 1.0, 1e300),
                        "out_of_range", True))  # (an old sequence too: an input error comes first)
        elif kind == 10:
            bad.append((cs.request(1, 1.0, 0.0, flags=rng.choice([2, 0x8000, 3])), "unknown_flags", True))
        elif kind == 11:  # the speed alone not a number
            bad.append((cs.request(1, 1.0, 0.0, v=rng.choice([math.nan, math.inf, -math.inf])), "not_finite", True))
        elif kind == 12:  # the speed alone beyond its range (50 m/s, model.md §12), and a rod beyond the stops
            bad.append((cs.request(1, 1.0, 0.0, v=rng.choice([50.5, -1e3])) if k % 2
                        else cs.request(1, 1.0, rng.choice([0.2, -1.0]), rod=True), "out_of_range", True))
        elif kind == 13:  # a wheel angle beyond its range
            bad.append((cs.request(1, 1.0, rng.choice([36000.5, -1e5])), "out_of_range", True))
        else:
            bad.append((cs.request(1, 1.0, 0.0, reserved=rng.randrange(1, 2 ** 32)), "reserved_not_zero", True))
    return bad


def case_bad_input(o, check):
    rng = random.Random(15)
    bad = malformed_datagrams(rng)
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.json")
        server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--stats", stats, "--watchdog-ms", "10000"])
        good_replies, unexpected, missing, sequence = [], 0, 0, 0
        for k in range(3000):
            if k % 3 == 1:  # one bad datagram between two good ones
                data, reason, answered = bad[k // 3]
                server.send(data)
                if answered:  # the reply echoes whatever sequence the header carried
                    r = server.receive(2.0)
                    if r is None or cs.reply(r)["status"] != cs.INPUT_ERROR | cs.NOT_INTEGRATED \
                            or cs.reply(r)["p_A"] != 0.0 or cs.reply(r)["p_B"] != 0.0:
                        missing += 1
                continue
            sequence += 1
            r = server.ask(cs.request(sequence, sequence * 1e-3, angle(sequence)))
            # A reply to a dropped datagram would arrive first and show here as a wrong sequence.
            if r is None or r["sequence"] != sequence:
                unexpected += 1
            good_replies.append(r)
        code, err = server.stop()
        check("the server survived 1 000 bad datagrams among 2 000 good ones (exit 0)", code == 0, err)
        check("every good one answered in turn, no reply to a dropped one", unexpected == 0, unexpected)
        check("every readable bad one answered with 0x40|0x1 and 0 bar", missing == 0, missing)
        doc = validate(check, o, stats, "bad input")
        counts = {}
        for _, reason, _ in bad:
            counts[reason] = counts.get(reason, 0) + 1
        got = dict(doc["malformed"], **doc["input_errors"])
        check("each bad datagram counted by its reason", all(got.get(r, 0) == c for r, c in counts.items()),
              "sent %r counted %r" % (counts, got))
        check("  every reason the server counts was sent", set(got) - {"ok"} <= set(counts),
              "never sent: %r" % sorted(set(got) - {"ok"} - set(counts)))
        check("  malformed + input errors = 1 000", doc["datagrams"]["malformed"] + doc["datagrams"]["input_errors"] == 1000,
              doc["datagrams"])
        check("  2 000 integrated", doc["datagrams"]["integrated"] == 2000, doc["datagrams"])
    # The good replies are those of the library given the good samples alone.
    lib = cs.Library(o.library)
    src = o.source_dir
    code, h, error = lib.create(os.path.join(src, "soils/fertile-loam.json"), os.path.join(src, "tractors/t4-75-4rm.json"),
                                os.path.join(src, "share/bench/paper-platform.json"), None)
    same = 0
    for i, r in enumerate(good_replies):
        _, force, p_A, p_B, status = lib.step(h, (i + 1) * 1e-3, angle(i + 1))
        same += r is not None and (force, p_A, p_B, status) == (r["force"], r["p_A"], r["p_B"], r["status"])
    lib.lib.dc_rt_destroy(h)
    check("the good replies are bit for bit the library's on the good samples alone", same == 2000, same)


def case_watchdog(o, check):
    watchdog_ms = 150
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.json")
        server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", str(watchdog_ms), "--stats", stats])
        time.sleep(2.5 * watchdog_ms / 1000)  # no input yet: nothing to trip

        def drive(first_sequence, count):
            """Round trips at about 1 kHz; the largest gap between two sends (s) and the replies."""
            replies, gap, last = [], 0.0, None
            for i in range(count):
                now = time.monotonic()
                gap = max(gap, now - last) if last else gap
                last = now
                s = first_sequence + i
                replies.append(server.ask(cs.request(s, s * 1e-3, 40.0 * s * 1e-3)))  # steering at 40 deg/s
                time.sleep(1e-3)
            return replies, gap

        before, gap1 = drive(1, 300)
        check("while input flows: valve A at a set-point above 0, no watchdog bit",
              all(r and r["p_A"] > 0 and not r["status"] & cs.WATCHDOG for r in before[1:]))
        time.sleep(4 * watchdog_ms / 1000)  # silence: the watchdog trips
        bad = server.ask(cs.request(300, 0.3, math.nan))
        check("in fail-safe, an input error gets 0x40|0x2|0x1 and 0 bar on both valves",
              bad["status"] == cs.INPUT_ERROR | cs.WATCHDOG | cs.NOT_INTEGRATED and bad["p_A"] == 0.0
              and bad["p_B"] == 0.0, bad)
        # A DAQ that restarted counts from 1 again: accepted, since the fail-safe forgets the sequence.
        after, gap2 = drive(1, 300)
        check("the first sample after the silence is integrated, flagged 0x2, at rest (rates restart)",
              after[0]["status"] & (cs.WATCHDOG | cs.NOT_INTEGRATED) == cs.WATCHDOG and after[0]["p_A"] == 0.0
              and after[0]["p_B"] == 0.0, after[0])
        check("then input has resumed: no 0x2, valve A above 0 again",
              all(r and not r["status"] & cs.WATCHDOG and r["p_A"] > 0 for r in after[1:]))
        time.sleep(4 * watchdog_ms / 1000)
        code, err = server.stop()
        doc = json.load(open(stats))
        # A trip is one that a reply carried (0x2): the first silence, which input resumed after;
        # the second ends the session, and is none. On a loaded machine this client may itself
        # pause longer than the period while driving: each such pause is a real trip too, so the
        # exact count is checked only without one.
        expected = 1 if max(gap1, gap2) < 0.8 * watchdog_ms / 1000 else None
        check("two silences, one watchdog trip: the one input resumed after (none before the first input)",
              code == 0 and (doc["watchdog_trips"] == expected if expected else doc["watchdog_trips"] >= 1),
              "%r, largest client gap %.0f ms" % (doc["watchdog_trips"], 1000 * max(gap1, gap2)))


def case_replay(o, check):
    replay = os.path.join(o.source_dir, "share/cosim/replay.py")
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "bench.csv")
        with open(log, "w") as f:
            f.write("t_s,wheel_angle_deg,v_m_per_s\n")
            for i in range(400):
                f.write("%.3f,%.6f,0\n" % (i * 2e-3, angle(i * 10)))
        out = os.path.join(tmp, "replies.csv")
        server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", "1000"])
        host, port = server.address
        start = time.monotonic()
        r = subprocess.run([sys.executable, replay, "--server", "%s:%d" % (host, port), "--input", log, "--output", out],
                           capture_output=True, text=True, env=cs.child_env(), timeout=60)
        elapsed = time.monotonic() - start
        # Each row is sent no sooner than its t_s after the first: the whole replay takes the log's
        # 0.798 s at least (no upper bound here: that is the machine's speed, not the tool's).
        check("replay.py at the log's rate: exit 0, not faster than the log", r.returncode == 0 and elapsed >= 0.798,
              "%d %r %.3f s" % (r.returncode, r.stderr, elapsed))
        rows = open(out).read().splitlines()
        check("  one reply row per log row", len(rows) == 401 and rows[0].startswith("sequence,t_s,"), rows[:2])
        server.stop()
        server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", "1000"])
        host, port = server.address
        again = os.path.join(tmp, "again.csv")
        r = subprocess.run([sys.executable, replay, "--server", "%s:%d" % (host, port), "--input", log, "--output", again,
                            "--fast"], capture_output=True, text=True, env=cs.child_env(), timeout=60)
        server.stop()
        check("replay.py --fast: exit 0", r.returncode == 0, r.stderr)
        columns = lambda row: row.split(",")[:8]  # everything but the timings
        check("  real rate and as fast as possible give the same replies",
              [columns(a) for a in rows] == [columns(b) for b in open(again).read().splitlines()])
        lib = cs.Library(o.library)
        src = o.source_dir
        code, h, _ = lib.create(os.path.join(src, "soils/fertile-loam.json"), os.path.join(src, "tractors/t4-75-4rm.json"),
                                os.path.join(src, "share/bench/paper-platform.json"), None)
        header = rows[0].split(",")
        same = 0
        for i, row in enumerate(rows[1:]):
            values = dict(zip(header, row.split(",")))
            _, force, p_A, p_B, status = lib.step(h, float("%.3f" % (i * 2e-3)), float("%.6f" % angle(i * 10)))
            same += (repr(force), repr(p_A), repr(p_B), str(status)) == (values["force_N"], values["p_A_bar"],
                                                                        values["p_B_bar"], values["status"])
        lib.lib.dc_rt_destroy(h)
        check("  the replies are the library's numbers, printed round-trip exact", same == 400, same)
        bad_log = os.path.join(tmp, "bad.csv")
        open(bad_log, "w").write("t_s,wheel_angle_deg\n0,1\nx,2\n")
        r = subprocess.run([sys.executable, replay, "--server", "127.0.0.1:9", "--input", bad_log, "--output",
                            os.path.join(tmp, "none.csv")], capture_output=True, text=True, env=cs.child_env(), timeout=60)
        check("replay.py names the bad line of a log, exit 65", r.returncode == 65 and "bad.csv:3" in r.stderr, r.stderr)


def main():
    o = cs.parse_args(__doc__.split("\n\n")[0], lambda p: p.add_argument(
        "--case", required=True, choices=["protocol", "ipv6", "load", "bad_input", "watchdog", "replay"]))
    check = cs.Checks()
    globals()["case_" + o.case](o, check)
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
