#!/usr/bin/python3
"""Replays a bench log through the co-simulation server (dutycycle-rt) and writes its replies.

Usage: replay.py [--server 127.0.0.1:5005] [--input LOG] [--output REPLIES.csv] [--fast]
                 [--timeout-ms 100] [--version]

The log is a CSV with columns t_s and wheel_angle_deg (or u_m: the rod position in m), and an
optional v_m_per_s; other columns are ignored, as are '#' and blank lines. Each row becomes one
request datagram (share/doc/cosim.md), sent at the log's own pace (the first row at once, each
next one t_s later, as the DAQ would) or, with --fast, each as soon as the previous reply is
back. The output has one row per log row:

  sequence,t_s,input,status,force_N,p_A_bar,p_B_bar,u_m,compute_us,round_trip_us

numbers printed exactly (Python's shortest round-trip form); a request whose reply did not come
back within --timeout-ms has empty reply columns. Exit status: 0 when every request was
answered, 1 when some were lost, 64 usage (an unknown option too), 65 a bad log line, 66 an
unreadable log.
Python's standard library only (socket, struct).
"""
import argparse
import csv
import re
import select
import socket
import struct
import sys
import time

REQUEST = struct.Struct(">IHHIIddd")
REPLY = struct.Struct(">IHHIIddddd")
MAGIC, VERSION, ROD = 0x44435254, 1, 0x1


# The project's version (CMakeLists.txt's project(); tests/cli/test_bad_input_matrix.py checks
# that they agree).
PROJECT_VERSION = "0.1.0"
# The tools' number grammar: an optional sign, digits, a point, an exponent (no inf, nan, hex).
DECIMAL = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")


class LogError(Exception):
    pass


class Parser(argparse.ArgumentParser):
    """argparse with the tools' usage exit status, 64 (argparse's own is 2)."""

    def error(self, message):
        self.print_usage(sys.stderr)
        print("replay.py: %s" % message, file=sys.stderr)
        sys.exit(64)


def decimal(text):
    if not DECIMAL.match(text):
        raise argparse.ArgumentTypeError("%r is not a finite decimal number" % text)
    return float(text)


def read_log(stream, name):
    """[(t_s, input, v)] and whether the input is the rod position."""
    lines = (line for line in stream)
    header, number = None, 0
    rows = []
    for number, line in enumerate(lines, 1):
        line = line.lstrip("\ufeff").rstrip("\r\n")
        if not line.strip() or line.startswith("#"):
            continue
        fields = next(csv.reader([line]))
        if header is None:
            header = [f.strip() for f in fields]
            rod = "u_m" in header and "wheel_angle_deg" not in header
            need = ["t_s", "u_m" if rod else "wheel_angle_deg"]
            if any(c not in header for c in need):
                raise LogError("%s:%d: the header needs columns t_s and wheel_angle_deg (or u_m), found %s"
                               % (name, number, ",".join(header)))
            columns = [header.index(c) for c in need] + ([header.index("v_m_per_s")] if "v_m_per_s" in header else [])
            continue
        try:
            texts = [fields[c].strip() for c in columns]
            if not all(DECIMAL.match(t) for t in texts):  # float() would take "1_0" and "inf"
                raise ValueError(texts)
            values = [float(t) for t in texts]
        except (ValueError, IndexError):
            raise LogError("%s:%d: expected numbers in columns %s: %r" % (name, number, ",".join(need), line))
        if any(v != v or v in (float("inf"), float("-inf")) for v in values):
            raise LogError("%s:%d: not a finite number: %r" % (name, number, line))
        if rows and not values[0] > rows[-1][0]:
            raise LogError("%s:%d: t_s = %r does not increase (previous %r)" % (name, number, values[0], rows[-1][0]))
        rows.append((values[0], values[1], values[2] if len(values) > 2 else 0.0))
    if header is None:
        raise LogError("%s: no header line" % name)
    return rows, rod


def server_address(text):
    host, _, port = text.rpartition(":")
    if host.startswith("[") and host.endswith("]"):
        return socket.AF_INET6, (host[1:-1], int(port))
    return socket.AF_INET, (host, int(port))


def main():
    parser = Parser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--version", action="version", version="replay.py " + PROJECT_VERSION)
    parser.add_argument("--server", default="127.0.0.1:5005", help="ADDRESS:PORT, [IPv6]:PORT for IPv6")
    parser.add_argument("--input", default="-", help="the bench log (default stdin)")
    parser.add_argument("--output", default="-", help="the replies as CSV (default stdout)")
    parser.add_argument("--fast", action="store_true", help="as fast as possible instead of the log's pace")
    parser.add_argument("--timeout-ms", type=decimal, default=100.0, help="a reply later than this is lost")
    o = parser.parse_args()
    try:
        family, address = server_address(o.server)
    except ValueError:
        print("replay.py: --server %r: expected ADDRESS:PORT" % o.server, file=sys.stderr)
        return 64
    name = "<stdin>" if o.input == "-" else o.input
    try:
        stream = sys.stdin if o.input == "-" else open(o.input, encoding="utf-8", newline="")
        with stream:
            rows, rod = read_log(stream, name)
    except OSError as e:
        print("replay.py: %s: %s" % (name, e.strerror), file=sys.stderr)
        return 66
    except LogError as e:
        print("replay.py: %s" % e, file=sys.stderr)
        return 65
    sock = socket.socket(family, socket.SOCK_DGRAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
    sock.connect(address)
    sent_at, replies = {}, {}
    timeout = o.timeout_ms / 1000.0

    def take(until):
        """Reads replies until the monotonic time `until`."""
        while True:
            left = until - time.monotonic()
            ready, _, _ = select.select([sock], [], [], max(left, 0.0))
            if not ready:
                return
            try:
                data = sock.recv(4096)
            except ConnectionRefusedError:  # nothing listens there (ICMP port unreachable)
                continue
            now = time.monotonic()
            if len(data) != REPLY.size:
                continue
            magic, version, status, sequence, _, force, p_A, p_B, u, compute_us = REPLY.unpack(data)
            if magic == MAGIC and version == VERSION and sequence in sent_at and sequence not in replies:
                replies[sequence] = (status, force, p_A, p_B, u, compute_us, (now - sent_at[sequence]) * 1e6)
                if o.fast and len(replies) == len(sent_at):
                    return

    start = time.monotonic()
    for i, (t, value, v) in enumerate(rows):
        sequence = i + 1
        if not o.fast:
            take(start + (t - rows[0][0]))
        sent_at[sequence] = time.monotonic()
        try:
            sock.send(REQUEST.pack(MAGIC, VERSION, ROD if rod else 0, sequence, 0, t, value, v))
        except ConnectionRefusedError:
            pass  # counted as lost
        if o.fast:
            take(sent_at[sequence] + timeout)
    take(time.monotonic() + timeout)
    out = sys.stdout if o.output == "-" else open(o.output, "w", encoding="utf-8")
    with out:
        out.write("sequence,t_s,input,status,force_N,p_A_bar,p_B_bar,u_m,compute_us,round_trip_us\n")
        for i, (t, value, v) in enumerate(rows):
            r = replies.get(i + 1)
            fields = [str(i + 1), repr(t), repr(value)]
            fields += [str(r[0])] + [repr(x) for x in r[1:5]] + ["%.3f" % r[5], "%.1f" % r[6]] if r else [""] * 7
            out.write(",".join(fields) + "\n")
    lost = len(rows) - len(replies)
    elapsed = time.monotonic() - start
    print("replay.py: %d sent, %d answered, %d lost in %.3f s" % (len(rows), len(replies), lost, elapsed),
          file=sys.stderr)
    return 1 if lost else 0


if __name__ == "__main__":
    sys.exit(main())
