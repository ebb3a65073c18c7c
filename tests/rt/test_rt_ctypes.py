#!/usr/bin/python3
"""libdutycycle_rt.so from Python through ctypes (dutycycle_rt.h's prototypes): only the API is
exported, the error codes and messages, handles stepped concurrently from two threads give
the bits a sequential run gives, and the last error of a NULL handle is per thread.

Usage: test_rt_ctypes.py --bin-dir DIR --library PATH --source-dir SRC [--preload RUNTIME]
"""
import math
import os
import re
import struct
import subprocess
import sys
import threading

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cosim_support as cs  # noqa: E402

API = {"dc_rt_create", "dc_rt_step", "dc_rt_reset", "dc_rt_destroy", "dc_rt_last_error", "dc_rt_version"}


def main():
    o = cs.parse_args(__doc__.split("\n\n")[0])
    check = cs.Checks()
    src = o.source_dir

    nm = subprocess.run(["nm", "-D", "--defined-only", o.library], capture_output=True, text=True, check=True)
    exported = {line.split()[-1] for line in nm.stdout.splitlines() if line.strip()}
    check("the library exports exactly the six API functions", exported == API, sorted(exported - API))
    header = open(os.path.join(src, "lib/include/dutycycle_rt.h"), encoding="utf-8").read()
    declared = set(re.findall(r"^DC_RT_API [^(]*?\b(dc_rt_\w+)\(", header, re.M))
    check("the header declares exactly those", declared == API, sorted(declared))

    lib = cs.Library(o.library)
    check("dc_rt_version", lib.lib.dc_rt_version().decode() == re.search(
        r"project\(dutycycle VERSION ([0-9.]+)", open(os.path.join(src, "CMakeLists.txt")).read()).group(1))
    os.environ["DUTYCYCLE_DATA_DIR"] = src  # catalog ids resolve there
    code, h, error = lib.create("fertile-loam", "t4-75-4rm", "paper-platform", None)
    check("catalog ids resolve in $DUTYCYCLE_DATA_DIR", code == 0, error)
    lib.lib.dc_rt_destroy(h)
    for args, expected, needle in [
            (("no-such-soil", None, None, None), -66, "no-such-soil"),
            ((None, None, None, '{"wheel_load_N": -1}'), -64, "wheel_load_N: -1"),
            ((None, None, None, '{"model": "extended", "wheel": "skidding"}'), -64, "wheel: \"skidding\""),
            ((None, None, None, "[]"), -64, "expected a JSON object"),
            ((os.path.join(src, "tractors/t6-180.json"), None, None, None), -65, "t6-180.json"),
            (("asphalt", None, None, '{"sinkage_m": 0.05}'), -64, "sinkage_m")]:
        code, h, error = lib.create(*args)
        check("dc_rt_create%r: %d naming the problem" % (args, expected), code == expected and h is None and needle in error,
              "%d %r" % (code, error))

    # Two handles stepped concurrently (ctypes releases the GIL in the call) against one run alone.
    samples = [(i * 1e-3, 750.0 * math.sin(i * 2e-3)) for i in range(20000)]

    def run(options, out):
        code, h, _ = lib.create(None, None, None, options)
        for t, a in samples:
            out.append(lib.step(h, t, a))
        lib.lib.dc_rt_destroy(h)

    alone, first, second = [], [], []
    run('{"model":"extended"}', alone)
    threads = [threading.Thread(target=run, args=('{"model":"extended"}', first)),
               threading.Thread(target=run, args=('{"model":"extended"}', second))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    bits = lambda rows: [struct.pack("<iddd", r[0], r[1], r[2], r[3]) + struct.pack("<I", r[4]) for r in rows]
    check("two handles in two threads give the bits of one run alone (20000 samples)",
          bits(first) == bits(alone) and bits(second) == bits(alone))
    check("  which moved both valves", any(r[2] > 0 for r in alone) and any(r[3] > 0 for r in alone))

    # The last error of a NULL handle is per thread.
    messages = {}

    def fail(name):
        lib.create(name, None, None, None)
        for _ in range(200):  # interleave with the other thread
            lib.create(name, None, None, None)
        messages[name] = lib.last_error(None)

    threads = [threading.Thread(target=fail, args=("soil-of-thread-%d" % i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    check("each thread reads its own last error", all(name in msg for name, msg in messages.items()) and len(messages) == 2,
          messages)
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
