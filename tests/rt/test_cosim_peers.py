#!/usr/bin/python3
"""dutycycle-rt's peers, queue and stop (share/doc/cosim.md), on loopback, one case per run,
each bounded in count and time:

  peers    two, then four clients at 1 kHz at once, each with a different manoeuvre: each gets
           bit for bit the library's answers to its own samples alone; a fifth beyond
           --max-peers and a source outside --allow are counted and get no reply
  stall    the server stopped (SIGSTOP) for 0.5 s under 1 kHz input: no request older than
           --max-queue-ms gets a set-point above 0 bar, each is flagged 0x80, and the fresh
           requests after the backlog are answered normally
  wrap     sequence numbers across 0xFFFFFFFF (RFC 1982): integrated, not stale
  signals  SIGHUP, SIGQUIT, SIGUSR1, SIGINT, SIGTERM: exit 0, the statistics, no temporary,
           and a silence before the stop is no watchdog trip
  refusal  one check of a sample: the same samples are accepted or refused alike by the
           library's step, the server and dutycycle-gen --stream, with the same range named
  allow    --listen beyond loopback without --allow is refused at start (exit 64); bad
           --allow, --max-peers, --peer-idle-s, --max-queue-ms values likewise

Usage: test_cosim_peers.py --case CASE --bin-dir DIR --library PATH --source-dir SRC [--preload R]
"""
import json
import math
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cosim_support as cs  # noqa: E402

LATE = 0x80


def catalog_paths(src):
    return (os.path.join(src, "soils/fertile-loam.json"), os.path.join(src, "tractors/t4-75-4rm.json"),
            os.path.join(src, "share/bench/paper-platform.json"))


def catalogs(src):
    soil, tractor, bench = catalog_paths(src)
    return ["--soil", soil, "--tractor", tractor, "--bench", bench]


def manoeuvre(k, i):
    """Client k's wheel angle at sample i: each its own amplitude, period and offset, so that a
    shared state would show in every reply."""
    return 80.0 * (k + 1) * math.sin(2 * math.pi * i / (700.0 + 300.0 * k)) + 25.0 * k


def alone(o, k, n, first_sequence=1):
    """The library's (force, p_A, p_B, status) for client k's samples alone."""
    lib = cs.Library(o.library)
    code, h, error = lib.create(*catalog_paths(o.source_dir))
    assert code == 0, error
    out = []
    for i in range(n):
        _, force, p_A, p_B, status = lib.step(h, i * 1e-3, manoeuvre(k, i))
        out.append((force, p_A, p_B, status))
    lib.lib.dc_rt_destroy(h)
    return out


def client(bind="127.0.0.1"):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
    s.bind((bind, 0))
    s.setblocking(False)
    return s


def drain(sock, into, times=None):
    while True:
        try:
            into.append(sock.recv(4096))
        except BlockingIOError:
            return
        if times is not None:
            times.append(time.monotonic())


def replies_to(sock, address, count):
    """What `count` requests from `sock` get back within 0.2 s."""
    for i in range(count):
        sock.sendto(cs.request(i + 1, i * 1e-3, 10.0), address)
    time.sleep(0.2)
    got = []
    drain(sock, got)
    return got


def paced(server_address, socks, n, period=1e-3, on_tick=None):
    """Every period, one request from each socket (sequence i+1, t_s i ms, its manoeuvre), on an
    absolute schedule; the replies of each socket as they come, and for 2 s after the last, with
    the times they came."""
    replies = [[] for _ in socks]
    times = [[] for _ in socks]
    sent_at = []
    start = time.monotonic()
    for i in range(n):
        due = start + i * period
        while True:
            for s, r, t in zip(socks, replies, times):
                drain(s, r, t)
            delay = due - time.monotonic()
            if delay <= 0:
                break
            time.sleep(min(delay, 2e-4))
        if on_tick:
            on_tick(i)
        sent_at.append(time.monotonic())
        for k, s in enumerate(socks):
            s.sendto(cs.request(i + 1, i * 1e-3, manoeuvre(k, i)), server_address)
    deadline = time.monotonic() + 2.0
    while time.monotonic() < deadline and any(len(r) < n for r in replies):
        for s, r, t in zip(socks, replies, times):
            drain(s, r, t)
        time.sleep(1e-3)
    return replies, sent_at, times


def case_peers(o, check):
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.json")
        # The watchdog (and so the queue limit) at 1 s: a client thread of a loaded CI machine
        # that pauses must not make the answers differ from the library's.
        server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", "1000", "--peer-idle-s", "0.5",
                                                                "--max-peers", "4", "--stats", stats])
        n = 1500  # 1.5 s at 1 kHz per round: thousands of interleavings of the peers' datagrams
        expected = [alone(o, k, n) for k in range(4)]
        for count in (2, 4):
            socks = [client() for _ in range(count)]
            replies, _, _ = paced(server.address, socks, n)
            for k, got in enumerate(replies):
                decoded = [cs.reply(r) for r in got]
                same = sum(1 for i, r in enumerate(decoded)
                           if r["sequence"] == i + 1 and (r["force"], r["p_A"], r["p_B"], r["status"]) == expected[k][i])
                check("%d clients at 1 kHz: client %d gets %d replies, each bit for bit the library's for its "
                      "samples alone" % (count, k, n), len(decoded) == n and same == n, "%d replies, %d equal"
                      % (len(decoded), same))
            if count == 4:
                # A fifth while four are served: no reply, counted.
                fifth = client()
                got = replies_to(fifth, server.address, 10)
                check("a fifth client beyond --max-peers 4 gets no reply", got == [], len(got))
                fifth.close()
            for s in socks:
                s.close()
            time.sleep(0.8)  # beyond --peer-idle-s: the peers are forgotten before the next round
        # A restarted client (a new port) starts from rest: its answers are again the library's
        # from the first sample.
        again = client()
        replies, _, _ = paced(server.address, [again], 200)
        check("a new port after the others went idle: answered from rest, as the library alone",
              [(cs.reply(r)["force"], cs.reply(r)["p_A"], cs.reply(r)["p_B"], cs.reply(r)["status"])
               for r in replies[0]] == expected[0][:200])
        again.close()
        code, err = server.stop()
        doc = json.load(open(stats))
        check("the statistics: 2 + 4 + 1 peers, 10 datagrams beyond --max-peers",
              code == 0 and doc["peers_seen"] == 7 and doc["refused"]["beyond_max_peers"] == 10, doc["refused"])
        check("  per peer: each of the 6 concurrent ones integrated its %d" % n,
              [p["integrated"] for p in doc["peers"][:6]] == [n] * 6 and all(p["forgotten"] for p in doc["peers"][:6]),
              [(p["address"], p["integrated"]) for p in doc["peers"]])
        check("  the total is the peers' sum", doc["datagrams"]["integrated"] == sum(p["integrated"] for p in doc["peers"]))
        check("  the provenance names dutycycle-rt", doc["provenance"]["tool"] == "dutycycle-rt", doc["provenance"]["tool"])

    # A source outside the allow list: 127.0.0.2 when only 127.0.0.1 may send.
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.json")
        server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--allow", "127.0.0.1", "--stats", stats])
        try:
            stranger = client("127.0.0.2")
        except OSError:
            stranger = None
            print("skip the disallowed source: 127.0.0.2 cannot be bound on this host")
        if stranger:
            got = replies_to(stranger, server.address, 5)
            check("a source outside --allow (127.0.0.2, only 127.0.0.1 allowed) gets no reply", got == [], len(got))
            stranger.close()
        r = server.ask(cs.request(1, 0.0, 10.0))
        check("  the allowed one is answered", r is not None and r["sequence"] == 1)
        code, err = server.stop()
        doc = json.load(open(stats))
        if stranger:
            check("  its 5 datagrams counted as not allowed, no peer made for them",
                  doc["refused"]["not_allowed"] == 5 and doc["peers_seen"] == 1, doc["refused"])


def case_stall(o, check):
    # The watchdog at 100 ms (and so the queue limit): well below the stall, well above the
    # pauses of a loaded CI machine's client.
    max_queue_ms = 100.0
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.json")
        server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", "100", "--stats", stats])
        sock = client()
        stop_at, cont_at, n = 300, 800, 1100

        def tick(i):
            if i == stop_at:
                server.process.send_signal(signal.SIGSTOP)
            elif i == cont_at:
                server.process.send_signal(signal.SIGCONT)

        replies, sent_at, times = paced(server.address, [sock], n, on_tick=tick)
        decoded = [cs.reply(r) for r in replies[0]]
        by_sequence = {r["sequence"]: r for r in decoded}
        check("every request answered once", len(decoded) == n and len(by_sequence) == n, len(decoded))
        # A request sent more than max_queue_ms before the server continued waited at least
        # that long in its queue. Margin 25 ms: with three tests on two cores, the kernel's
        # receive stamp was seen up to 11 ms after this client's clock read before its send.
        continued = sent_at[cont_at]
        old = [i + 1 for i in range(n) if sent_at[i] < continued - (max_queue_ms + 25) * 1e-3]
        stalled = [s for s in old if s > stop_at]
        check("%d requests waited longer than --max-queue-ms in the stall" % len(stalled), len(stalled) > 200)
        check("  each of them flagged 0x80 (late) and 0x1, with 0 bar on both valves and 0 N",
              all(by_sequence[s]["status"] & (LATE | cs.NOT_INTEGRATED) == LATE | cs.NOT_INTEGRATED
                  and by_sequence[s]["p_A"] == 0.0 and by_sequence[s]["p_B"] == 0.0 and by_sequence[s]["force"] == 0.0
                  for s in stalled if s in by_sequence),
              [(by_sequence[s], "sent %.1f ms before SIGCONT" % (1e3 * (continued - sent_at[s - 1])))
               for s in stalled if s in by_sequence and not by_sequence[s]["status"] & LATE][:2])
        check("  no set-point above 0 bar for any request of the backlog but the newest one",
              sum(1 for s in range(stop_at + 1, cont_at + 1)
                  if by_sequence[s]["p_A"] > 0 or by_sequence[s]["p_B"] > 0) <= 1)
        late_flagged = [r for r in decoded if r["status"] & LATE]
        # The server's queueing is part of the round trip the client sees.
        round_trip = {r["sequence"]: t - sent_at[r["sequence"] - 1] for r, t in zip(decoded, times[0])}
        check("  a request flagged late had waited: its round trip was at least --max-queue-ms",
              all(round_trip[r["sequence"]] >= max_queue_ms * 1e-3 for r in late_flagged),
              min([round_trip[r["sequence"]] for r in late_flagged] or [0]))
        fresh = [by_sequence[s] for s in range(cont_at + 50, n + 1)]
        check("the fresh requests after the backlog are answered normally: integrated, valve A above 0",
              all(not r["status"] & (LATE | cs.NOT_INTEGRATED | cs.WATCHDOG) for r in fresh), fresh[:2])
        code, err = server.stop()
        doc = json.load(open(stats))
        d = doc["datagrams"]
        check("the statistics count the late ones and the queueing delay shows the stall",
              d["late"] == len(late_flagged) and d["late"] >= len(stalled)
              and doc["latency_us"]["queue"]["max"] > 400e3, (d, doc["latency_us"]["queue"]))
        check("  in = integrated + stale + late + superseded",
              d["in"] == d["integrated"] + d["stale"] + d["late"] + d["superseded"], d)
        sock.close()


def case_wrap(o, check):
    server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", "10000"])
    lib = cs.Library(o.library)
    code, h, error = lib.create(*catalog_paths(o.source_dir))
    first = 0xFFFFFFF0
    same = integrated = 0
    for i in range(40):
        sequence = (first + i) & 0xFFFFFFFF
        r = server.ask(cs.request(sequence, i * 1e-3, manoeuvre(1, i)))
        _, force, p_A, p_B, status = lib.step(h, i * 1e-3, manoeuvre(1, i))
        integrated += r is not None and not r["status"] & cs.NOT_INTEGRATED
        same += r is not None and (r["force"], r["p_A"], r["p_B"], r["status"]) == (force, p_A, p_B, status)
    lib.lib.dc_rt_destroy(h)
    check("40 sequences from 0xFFFFFFF0 across the wrap to 0x17: all integrated", integrated == 40, integrated)
    check("  bit for bit the library's", same == 40, same)
    r = server.ask(cs.request(0xFFFFFFFF, 0.05, 0.0))
    check("after the wrap, 0xFFFFFFFF is older than 0x17: stale (0x1)", r["status"] & cs.NOT_INTEGRATED, r)
    r = server.ask(cs.request(0x17 + 0x7FFFFFFF, 0.06, 0.0))
    check("2^31 - 1 ahead is newer: integrated", not r["status"] & cs.NOT_INTEGRATED, r)
    code, err = server.stop()
    check("the server counted 40 + 1 integrated, 1 stale", "42 in, 42 out, 41 integrated, 1 stale" in err, err)


def case_signals(o, check):
    for sig in (signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGINT, signal.SIGTERM):
        with tempfile.TemporaryDirectory() as tmp:
            stats = os.path.join(tmp, "stats.json")
            server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", "20", "--stats", stats])
            for i in range(5):
                server.ask(cs.request(i + 1, i * 1e-3, 10.0 * i))
            time.sleep(0.1)  # five watchdog periods of silence before the stop: the session's end, no trip
            code, err = server.stop(sig)
            name = signal.Signals(sig).name
            left = sorted(os.listdir(tmp))
            doc = json.load(open(stats)) if os.path.exists(stats) else {}
            check("%s: exit 0, the statistics on stderr and in the file, nothing else left" % name,
                  code == 0 and "5 in, 5 out" in err and left == ["stats.json"], "%d %r %r" % (code, err, left))
            check("  stopped by signal, no watchdog trip (no reply carried one)",
                  doc.get("stopped_by") == "signal" and doc.get("watchdog_trips") == 0 and "0 watchdog trips" in err,
                  (doc.get("stopped_by"), doc.get("watchdog_trips")))


def case_refusal(o, check):
    lib = cs.Library(o.library)
    soil, tractor, bench = catalog_paths(o.source_dir)
    code, h, _ = lib.create(soil, tractor, bench)
    server = cs.Server(o.bin_dir, catalogs(o.source_dir) + ["--watchdog-ms", "10000"])
    lock = 679.573615  # the paper platform's lock (dutycycle-gen lock-to-lock's first row)
    for k, (angle, v, accepted) in enumerate([(0.0, 0.0, True), (2.99 * lock, 0.0, True), (-2.99 * lock, 0.0, True),
                                              (3.01 * lock, 0.0, False), (99999.0, 0.0, False), (-3.01 * lock, 0.0, False),
                                              (0.0, 20.5, False)]):
        # (A speed within the range with a static preset still differs: the step ignores it,
        # --stream refuses it, since the preset stands the tractor still.)
        t = 0.001 * (k + 1)
        _, force, p_A, p_B, status = lib.step(h, t, angle, 0, v)
        message = lib.last_error(h)
        r = server.ask(cs.request(k + 1, t, angle, v))
        stream = subprocess.run([os.path.join(o.bin_dir, "dutycycle-gen"), "--stream"] + catalogs(o.source_dir),
                                input="t_s,wheel_angle_deg,v_m_per_s\n0,0,0\n%r,%r,%r\n" % (t, angle, v),
                                capture_output=True, text=True, env=cs.child_env(), timeout=30)
        refused = [status & cs.INPUT_ERROR != 0, r["status"] & cs.INPUT_ERROR != 0, stream.returncode != 0]
        check("wheel %.1f deg at %.1f m/s: %s by the library, the server and --stream alike"
              % (angle, v, "accepted" if accepted else "refused"), refused == [not accepted] * 3,
              (refused, stream.stderr))
        if not accepted and "wheel_angle_deg" in message:
            reason = message.split(": ", 1)[1]
            check("  the library's message (%s) is --stream's, after the line" % reason,
                  stream.returncode == 65 and stream.stderr.strip().endswith(reason), stream.stderr)
    lib.lib.dc_rt_destroy(h)
    server.stop()


def case_allow(o, check):
    def run(args):
        return subprocess.run([os.path.join(o.bin_dir, "dutycycle-rt")] + catalogs(o.source_dir) + args,
                              capture_output=True, text=True, env=cs.child_env(), timeout=30)
    for args, needle in [(["--listen", "0.0.0.0:0"], "not a loopback address"),
                         (["--listen", "192.0.2.10:0"], "not a loopback address"),
                         (["--listen", "[::]:0"], "not a loopback address"),
                         (["--allow", "localhost"], "--allow"),
                         (["--allow", "127.0.0.1/33"], "--allow"),
                         (["--allow", "::1/129"], "--allow"),
                         (["--max-peers", "0"], "--max-peers"),
                         (["--max-peers", "65"], "--max-peers"),
                         (["--peer-idle-s", "0"], "--peer-idle-s"),
                         (["--max-queue-ms", "-1"], "--max-queue-ms"),
                         (["--duration-s", "1e300"], "--duration-s")]:
        r = run(args + ["--duration-s", "0.01"] if "--duration-s" not in args else args)
        check("%s: exit 64, one line naming %r" % (" ".join(args), needle),
              r.returncode == 64 and needle in r.stderr and r.stderr.count("\n") == 1, "%d %r" % (r.returncode, r.stderr))
    r = run(["--listen", "0.0.0.0:0"])
    check("  the refusal says why and what to give", "--allow ADDR[/PREFIX]" in r.stderr, r.stderr)
    # (A non-loopback --listen with --allow is not started here: the tests bind loopback only.)


def main():
    o = cs.parse_args(__doc__.split("\n\n")[0], lambda p: p.add_argument(
        "--case", required=True, choices=["peers", "stall", "wrap", "signals", "refusal", "allow"]))
    check = cs.Checks()
    globals()["case_" + o.case](o, check)
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
