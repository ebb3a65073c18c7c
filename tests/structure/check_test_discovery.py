#!/usr/bin/python3
"""Every Catch2 test case runs under CTest, exactly once, and every CTest entry runs a case.

Usage: check_test_discovery.py --ctest CTEST --build-dir DIR --test-binary PATH

catch_discover_tests makes one CTest entry per test case, named after it; a name that CMake or
Catch2 reads as something else (a `;` splits it into several entries, a leading `#` is quoted by
the listing, `*` is a wildcard) gives entries that match no case, and Catch2 v2 exits 0 when no
test ran. So: the entries that start the test binary (`ctest --show-only=json-v1`) are asked,
with their own arguments and --list-test-names-only, which cases they run; each case of the
binary must be run by exactly one entry, each entry must run at least one case, and a
per-case entry (discovered) exactly the case it is named after. The sanitizer builds run one
entry per test file (`-# [#file]~[sweep]`); there the cases tagged [sweep] are left out on
purpose (tests/CMakeLists.txt) and must be exactly the ones no entry runs.

Prints "ok ..." or "FAIL ..." lines and exits 1 on any failure.
"""
import argparse
import json
import os
import subprocess
import sys

# A name containing one of these is not passed through CMake and Catch2's test spec intact.
UNSAFE = {";": "CMake's list separator", "\\": "an escape in Catch2's test spec",
          "\"": "a quote in Catch2's test spec"}
# Nor one that starts with one of these (a name's first character, or its last for *).
UNSAFE_FIRST = {"#": "a tag-like name (the listing quotes it)", "~": "Catch2's exclusion", "*": "a wildcard",
                "-": "an option", "[": "a tag"}


def listed(binary, args):
    """The test case names that `binary args --list-test-names-only` prints."""
    r = subprocess.run([binary] + args + ["--list-test-names-only"], capture_output=True, text=True, timeout=60)
    if r.returncode < 0:
        raise RuntimeError("%s %r died of signal %d: %s" % (binary, args, -r.returncode, r.stderr))
    return [line for line in r.stdout.splitlines() if line.strip()]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--ctest", required=True)
    parser.add_argument("--build-dir", required=True)
    parser.add_argument("--test-binary", required=True)
    o = parser.parse_args()
    binary = os.path.realpath(o.test_binary)
    failures = []

    def check(name, ok, detail=""):
        print(("ok " if ok else "FAIL ") + name + ("" if ok or not detail else ": " + detail))
        if not ok:
            failures.append(name)

    cases = listed(binary, [])
    check("the test binary lists its test cases (%d)" % len(cases), len(cases) > 0)
    check("no test case name is listed twice", len(set(cases)) == len(cases),
          repr(sorted({c for c in cases if cases.count(c) > 1})))
    for case in cases:
        bad = [why for char, why in UNSAFE.items() if char in case]
        bad += ["a leading %s: %s" % (char, why) for char, why in UNSAFE_FIRST.items() if case.startswith(char)]
        if case.endswith("*"):
            bad.append("a trailing * (a wildcard)")
        if case != case.strip():
            bad.append("leading or trailing blanks (Catch2 trims them)")
        if bad:
            check("test case name %r is safe to pass on" % case, False, ", ".join(bad))

    shown = subprocess.run([o.ctest, "--test-dir", o.build_dir, "--show-only=json-v1"], capture_output=True,
                           text=True, timeout=120)
    check("ctest --show-only=json-v1 exits 0", shown.returncode == 0, shown.stderr[:300])
    if shown.returncode != 0:
        return 1
    entries = [t for t in json.loads(shown.stdout)["tests"]
               if t.get("command") and os.path.realpath(t["command"][0]) == binary]
    check("CTest has entries that start the test binary (%d)" % len(entries), len(entries) > 0)
    per_file = any("-#" in t["command"][1:] for t in entries)
    run_by = {}
    for t in entries:
        args = t["command"][1:]
        names = listed(binary, args)
        if not names:
            check("CTest entry %r runs a test case" % t["name"], False, "its arguments %r match none" % args)
        if not per_file and names != [t["name"]]:
            check("CTest entry %r runs the test case of its name" % t["name"], False, "it runs %r" % names)
        for n in names:
            run_by.setdefault(n, []).append(t["name"])
        if "--warn" not in args or args[args.index("--warn") + 1:][:1] != ["NoTests"]:
            check("CTest entry %r fails when it runs no test (--warn NoTests)" % t["name"], False, repr(args))
    left_out = set(listed(binary, ["[sweep]"])) if per_file else set()
    for case in cases:
        entries_of = run_by.get(case, [])
        if case in left_out:
            if entries_of:
                check("[sweep] case %r is left out of the per-file run" % case, False, repr(entries_of))
        elif len(entries_of) != 1:
            check("test case %r is run by exactly one CTest entry" % case, False, "run by %r" % entries_of)
    unknown = set(run_by) - set(cases)
    check("no CTest entry runs a case the full listing lacks", not unknown, repr(sorted(unknown)))
    check("%d test cases, %d CTest entries%s: one to one" % (
        len(cases), len(entries), " (per file, %d [sweep] cases left out)" % len(left_out) if per_file else ""),
        not failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
