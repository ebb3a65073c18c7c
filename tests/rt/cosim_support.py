"""Shared by the co-simulation tests: the C library through ctypes, the server as a process,
the datagram layouts (share/doc/cosim.md), and the sanitizer builds' runtime preload."""
import argparse
import ctypes
import os
import re
import select
import signal
import socket
import struct
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from line_reader import read_line  # noqa: E402

REQUEST = struct.Struct(">IHHIIddd")   # 40 bytes: magic, version, flags, sequence, reserved, t_s, input, v
REPLY = struct.Struct(">IHHIIddddd")   # 56 bytes: magic, version, status, sequence, reserved, force, pA, pB, u, compute_us
MAGIC, VERSION = 0x44435254, 1
NOT_INTEGRATED, WATCHDOG, END_STOP, PASSIVE, BENCH_LIMITED, VALVE_B, INPUT_ERROR = 0x1, 0x2, 0x4, 0x8, 0x10, 0x20, 0x40
assert REQUEST.size == 40 and REPLY.size == 56


def request(sequence, t_s, value, v=0.0, rod=False, flags=None, magic=MAGIC, version=VERSION, reserved=0):
    return REQUEST.pack(magic, version, (1 if rod else 0) if flags is None else flags, sequence, reserved,
                        t_s, value, v)


def reply(data):
    """The reply's fields as a dict; AssertionError if the layout is not the documented one."""
    assert len(data) == REPLY.size, "reply of %d bytes" % len(data)
    magic, version, status, sequence, reserved, force, p_A, p_B, u, compute_us = REPLY.unpack(data)
    assert magic == MAGIC and version == VERSION and reserved == 0, (hex(magic), version, reserved)
    return dict(status=status, sequence=sequence, force=force, p_A=p_A, p_B=p_B, u=u, compute_us=compute_us)


def format_fixed(value, decimals):
    """The tools' number format (core/number_format.cpp): fixed decimals, no negative zero."""
    text = "%.*f" % (decimals, value)
    if text.startswith("-") and not text.strip("-0."):
        text = text[1:]
    return text


def child_env():
    """The environment for the tools: without the sanitizer runtime preloaded for ctypes (an
    instrumented executable carries its own)."""
    env = dict(os.environ, LC_ALL="C")
    env.pop("LD_PRELOAD", None)
    # The leak check is off only in this Python process (its interpreter's allocations are not
    # ours): the tools get the caller's sanitizer options back, leak check included.
    if "DUTYCYCLE_CALLER_ASAN_OPTIONS" in env:
        env["ASAN_OPTIONS"] = env.pop("DUTYCYCLE_CALLER_ASAN_OPTIONS")
    return env


def preload_sanitizer_runtime(runtime):
    """A sanitizer build's library needs the sanitizer runtime in the process before it loads:
    re-executes this script with it preloaded (once)."""
    if not runtime or os.environ.get("LD_PRELOAD") == runtime:
        return
    env = dict(os.environ, LD_PRELOAD=runtime,
               ASAN_OPTIONS="detect_leaks=0:" + os.environ.get("ASAN_OPTIONS", ""),
               DUTYCYCLE_CALLER_ASAN_OPTIONS=os.environ.get("ASAN_OPTIONS", ""))
    os.execve(sys.executable, [sys.executable] + sys.argv, env)


def parse_args(description, extra=None):
    """The options every co-simulation test takes (CMake passes them), and the sanitizer
    runtime preloaded where the build needs it; `extra(parser)` adds a test's own."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--library", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--preload", default="")
    if extra:
        extra(parser)
    options = parser.parse_args()
    preload_sanitizer_runtime(options.preload)
    return options


class Library:
    """libdutycycle_rt.so through ctypes, with the prototypes of dutycycle_rt.h."""

    def __init__(self, path):
        self.lib = ctypes.CDLL(path)
        d, p = ctypes.c_double, ctypes.POINTER
        self.lib.dc_rt_create.argtypes = [ctypes.c_char_p] * 4 + [p(ctypes.c_void_p)]
        self.lib.dc_rt_create.restype = ctypes.c_int
        self.lib.dc_rt_step.argtypes = [ctypes.c_void_p, d, d, ctypes.c_int32, d, p(d), p(d), p(d), p(ctypes.c_uint32)]
        self.lib.dc_rt_step.restype = ctypes.c_int
        self.lib.dc_rt_reset.argtypes = [ctypes.c_void_p]
        self.lib.dc_rt_reset.restype = ctypes.c_int
        self.lib.dc_rt_destroy.argtypes = [ctypes.c_void_p]
        self.lib.dc_rt_destroy.restype = None
        self.lib.dc_rt_last_error.argtypes = [ctypes.c_void_p]
        self.lib.dc_rt_last_error.restype = ctypes.c_char_p
        self.lib.dc_rt_version.argtypes = []
        self.lib.dc_rt_version.restype = ctypes.c_char_p

    def create(self, soil=None, tractor=None, bench=None, options=None):
        """(code, handle or None, last error text)."""
        handle = ctypes.c_void_p()
        enc = lambda s: s.encode() if s is not None else None
        code = self.lib.dc_rt_create(enc(soil), enc(tractor), enc(bench), enc(options), ctypes.byref(handle))
        return code, handle if code == 0 else None, self.lib.dc_rt_last_error(None).decode()

    def step(self, handle, t_s, value, kind=0, v=0.0):
        """(code, force, p_A, p_B, status)."""
        f, a, b, s = ctypes.c_double(), ctypes.c_double(), ctypes.c_double(), ctypes.c_uint32()
        code = self.lib.dc_rt_step(handle, t_s, value, kind, v, ctypes.byref(f), ctypes.byref(a), ctypes.byref(b),
                                   ctypes.byref(s))
        return code, f.value, a.value, b.value, s.value

    def last_error(self, handle):
        return self.lib.dc_rt_last_error(handle).decode()


class Server:
    """dutycycle-rt as a process on a loopback address and a free port."""

    def __init__(self, bin_dir, args, listen="127.0.0.1:0"):
        self.process = subprocess.Popen([os.path.join(bin_dir, "dutycycle-rt"), "--listen", listen] + args,
                                        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                        env=child_env())
        line = self._stderr_line(timeout_s=30)
        m = re.match(r"dutycycle-rt: listening on (\[(.*)\]|([0-9.]+)):([0-9]+) ", line or "")
        if not m:
            self.process.kill()
            raise RuntimeError("dutycycle-rt did not start: %r %r" % (line, self.process.stderr.read()))
        host = m.group(2) or m.group(3)
        self.family = socket.AF_INET6 if m.group(2) else socket.AF_INET
        self.address = (host, int(m.group(4)))
        self.sock = socket.socket(self.family, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
        self.sock.connect(self.address)

    def _stderr_line(self, timeout_s):
        return read_line(self.process.stderr, timeout_s)

    def send(self, data):
        self.sock.send(data)

    def receive(self, timeout_s=2.0):
        """One reply datagram's bytes, or None after the timeout."""
        ready, _, _ = select.select([self.sock], [], [], timeout_s)
        return self.sock.recv(4096) if ready else None

    def ask(self, data, timeout_s=2.0):
        self.send(data)
        got = self.receive(timeout_s)
        return reply(got) if got is not None else None

    def stop(self, sig=signal.SIGTERM, timeout_s=10):
        """Ends the server with a signal (None: wait for it to end by itself); (exit code, stderr)."""
        if sig is not None and self.process.poll() is None:
            self.process.send_signal(sig)
        try:
            _, err = self.process.communicate(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            self.process.kill()
            _, err = self.process.communicate()
        self.sock.close()
        return self.process.returncode, err.decode()


class Checks:
    def __init__(self):
        self.passed = self.failed = 0

    def __call__(self, name, ok, detail=""):
        if ok:
            self.passed += 1
            print("ok", name)
        else:
            self.failed += 1
            print("FAIL", name, detail)
        sys.stdout.flush()
        return ok

    def finish(self):
        print("%d passed, %d failed" % (self.passed, self.failed))
        return 1 if self.failed else 0
