#!/usr/bin/python3
"""Deliberate breakage as a habit: each of our own single-formula mutations (mutations.json next
to this file) applied in turn to a scratch copy of the source, rebuilt incrementally, and the
tests it names run; prints whether a test caught it, and which.

Usage: run_mutations.py [--source SRC] [--scratch DIR] [--jobs 2] [--only ID ...] [--list]
                        [--prepare | --check]

The scratch copy (DIR/src, default /tmp/dutycycle-mutation) is the source tree's files as git
lists them (tracked and untracked, not ignored), kept in step with their times, so only
what changed since the last run is rebuilt. Its build (DIR/build) is a file-by-file one
(-DCMAKE_UNITY_BUILD=OFF: a mutation recompiles one file, not a batch), Release, no
benchmarks, configured once and reused across mutations and runs. --prepare only makes and
builds the copy (the first build is the long part); --check only checks, in seconds and
without building, that every entry still applies to SRC and that every .cpp file of the
physics folders and their subfolders has an entry.

For each mutation: its file must contain the search text exactly once, else it "does not
apply" (the code moved on: the entry must be updated, never silently counted as caught);
then the copy is edited, built (a mutation that does not compile is reported as such), the
mutation's tests run (`ctest -R/-L ...` from its entry, with a timeout per test), and the file
restored. Before the first mutation the tests of every selection run once unmutated and
must pass: a test that fails anyway would catch everything.

An entry may say why it survives ("survives_because": an equivalent mutant, which no output
can tell from the original, or the test that will catch it): it is then reported as
"survived, known" with that reason, and still as "caught" once a test catches it.

Output: one line per mutation, "caught", "SURVIVED", "survived, known", "does not apply" or
"does not build", with the failing tests; a summary; DIR/results.tsv. Exit status 0 when
every mutation applied and was caught or survived for its stated reason, 1 otherwise. Not part of CI (tens of minutes on two cores).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TEST_TIMEOUT_S = 600  # per test: a mutation that makes a solver loop is caught by the timeout


def sh(command, **kw):
    return subprocess.run(command, capture_output=True, text=True, **kw)


def load(path):
    with open(path, encoding="utf-8") as f:
        entries = json.load(f)["mutations"]
    ids = [e["id"] for e in entries]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise SystemExit("run_mutations: duplicate ids in %s: %s" % (path, ", ".join(duplicates)))
    for e in entries:
        missing = [k for k in ("id", "file", "find", "replace", "tests", "what") if k not in e]
        unknown = sorted(set(e) - {"id", "file", "find", "replace", "tests", "what", "survives_because"})
        if unknown:
            raise SystemExit("run_mutations: entry %r: unknown keys %s" % (e.get("id"), ", ".join(unknown)))
        if missing or e["find"] == e["replace"]:
            raise SystemExit("run_mutations: entry %r: %s" % (e.get("id"), "missing " + ", ".join(missing)
                                                             if missing else "find and replace are the same"))
    return entries


def sync(source, scratch):
    """DIR/src := the source's files as git lists them, and nothing else. A file is copied only
    where its bytes differ, and then gets a new time, so that the build redoes exactly what
    changed (also a copy a killed run left mutated)."""
    listed = sh(["git", "-C", source, "ls-files", "-co", "--exclude-standard", "-z"])
    if listed.returncode != 0:
        raise SystemExit("run_mutations: git ls-files in %s failed: %s" % (source, listed.stderr))
    files = {f for f in listed.stdout.split("\0") if f and os.path.isfile(os.path.join(source, f))}
    copy = os.path.join(scratch, "src")
    for f in files:
        a, b = os.path.join(source, f), os.path.join(copy, f)
        if os.path.exists(b):
            with open(a, "rb") as fa, open(b, "rb") as fb:
                if fa.read() == fb.read():
                    continue
        os.makedirs(os.path.dirname(b), exist_ok=True)
        shutil.copyfile(a, b)
        shutil.copymode(a, b)
    for root, _, names in os.walk(copy):
        for n in names:
            path = os.path.join(root, n)
            if os.path.relpath(path, copy) not in files:
                os.remove(path)


def build(scratch, jobs):
    src, out = os.path.join(scratch, "src"), os.path.join(scratch, "build")
    if not os.path.exists(os.path.join(out, "CMakeCache.txt")):
        r = sh(["cmake", "-S", src, "-B", out, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_UNITY_BUILD=OFF",
                "-DDUTYCYCLE_BUILD_BENCHMARKS=OFF", "-DDUTYCYCLE_WERROR=OFF"])
        if r.returncode != 0:
            return False, r.stdout[-2000:] + r.stderr[-2000:]
    r = sh(["nice", "cmake", "--build", out, "-j", str(jobs)])
    return r.returncode == 0, (r.stdout + r.stderr)[-3000:]


def run_tests(scratch, selection, jobs):
    """(passed, failing test names, summary line) of `ctest <selection>` in the scratch build."""
    r = sh(["nice", "ctest", "--test-dir", os.path.join(scratch, "build"), "-j", str(jobs), "--timeout",
            str(TEST_TIMEOUT_S)] + selection)
    # ctest's closing lists ("The following tests FAILED:" / "did not run:"): "  N - name (why)".
    failed = re.findall(r"^\s*\d+ - (.*) \(([^()]*)\)\s*$", r.stdout, re.M)
    failed = [name for name, _ in failed]
    ran = re.search(r"(\d+)% tests passed, (\d+) tests? failed out of (\d+)", r.stdout)
    if ran is None or int(ran.group(3)) == 0:
        return False, ["(no test matched %s)" % " ".join(selection)], "no tests"
    return r.returncode == 0 and not failed, failed, ran.group(0)


PHYSICS = ("terramechanics", "kinematics", "chain", "tables", "rt")  # lib/src/<folder>/**/*.cpp


def physics_files(source):
    """Every .cpp file of the physics folders, their subfolders (terramechanics/transient/) too."""
    found = []
    for folder in PHYSICS:
        top = os.path.join(source, "lib", "src", folder)
        for root, dirs, names in os.walk(top):
            dirs.sort()
            found += [os.path.relpath(os.path.join(root, n), source) for n in sorted(names) if n.endswith(".cpp")]
    return found


def check_list(source, entries):
    """Every entry's text occurs once in its file; every physics source file has an entry."""
    problems = []
    for e in entries:
        path = os.path.join(source, e["file"])
        count = open(path, encoding="utf-8").read().count(e["find"]) if os.path.isfile(path) else -1
        if count != 1:
            problems.append("%s does not apply: %s" % (e["id"], "no file " + e["file"] if count < 0 else
                                                       "its text occurs %d times in %s" % (count, e["file"])))
    covered = {e["file"] for e in entries}
    for rel in physics_files(source):
        if rel not in covered:
            problems.append("%s has no mutation" % rel)
    for p in problems:
        print("run_mutations: " + p)
    print("# %d mutations, %d problems" % (len(entries), len(problems)))
    return 1 if problems else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--source", default=os.path.dirname(os.path.dirname(HERE)))
    parser.add_argument("--scratch", default="/tmp/dutycycle-mutation")
    parser.add_argument("--mutations", default=os.path.join(HERE, "mutations.json"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--only", nargs="*", default=None, help="run these ids only")
    parser.add_argument("--list", action="store_true", help="list the mutations and exit")
    parser.add_argument("--prepare", action="store_true", help="only make and build the scratch copy")
    parser.add_argument("--check", action="store_true",
                        help="only check, without building, that every mutation applies to SRC and that "
                             "every physics file has one")
    o = parser.parse_args()
    entries = load(o.mutations)
    if o.only:
        unknown = set(o.only) - {e["id"] for e in entries}
        if unknown:
            raise SystemExit("run_mutations: no mutation %s" % ", ".join(sorted(unknown)))
        entries = [e for e in entries if e["id"] in o.only]
    if o.list:
        for e in entries:
            print("%-28s %-44s %s" % (e["id"], e["file"], e["what"]))
        print("%d mutations" % len(entries))
        return 0
    if o.check:
        return check_list(os.path.abspath(o.source), entries)
    scratch = os.path.abspath(o.scratch)
    started = time.monotonic()
    sync(os.path.abspath(o.source), scratch)
    ok, log = build(scratch, o.jobs)
    if not ok:
        print("run_mutations: the unmutated scratch copy does not build:\n" + log)
        return 1
    print("# scratch copy built in %.0f s" % (time.monotonic() - started))
    if o.prepare:
        return 0
    src = os.path.join(scratch, "src")
    selections = sorted({tuple(e["tests"]) for e in entries})
    if all(len(sel) == 2 and sel[0] == "-R" for sel in selections):  # one run of their union
        # (CMake's regular expressions allow few groups: the alternatives joined flat, once each)
        alternatives = sorted({a for sel in selections for a in sel[1].split("|")})
        selections = [("-R", "|".join(alternatives))]
    for selection in selections:
        passed, failing, summary = run_tests(scratch, list(selection), o.jobs)
        if not passed:
            print("run_mutations: unmutated, `ctest %s` does not pass (%s: %s): fix that first"
                  % (" ".join(selection), summary, ", ".join(failing)))
            return 1
    print("# every test selection passes unmutated (%.0f s)" % (time.monotonic() - started))
    results = []
    for e in entries:
        path = os.path.join(src, e["file"])
        t0 = time.monotonic()
        original = open(path, encoding="utf-8").read() if os.path.isfile(path) else None
        count = original.count(e["find"]) if original is not None else 0
        if count != 1:
            why = "no file %s" % e["file"] if original is None else "the search text occurs %d times in %s" % (
                count, e["file"])
            results.append((e, "does not apply", why))
        else:
            try:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(original.replace(e["find"], e["replace"]))
                built, log = build(scratch, o.jobs)
                if not built:
                    results.append((e, "does not build", log.strip().splitlines()[-1] if log.strip() else ""))
                else:
                    passed, failing, summary = run_tests(scratch, e["tests"], o.jobs)
                    if passed and e.get("survives_because"):  # an equivalent mutant, or a test still to come
                        results.append((e, "survived, known", e["survives_because"]))
                    else:
                        results.append((e, "SURVIVED" if passed else "caught",
                                        summary if passed else "by " + "; ".join(failing)))
            finally:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(original)
        e, verdict, detail = results[-1]
        print("%-15s %-28s %s [%.0f s]" % (verdict, e["id"], detail, time.monotonic() - t0))
        sys.stdout.flush()
    build(scratch, o.jobs)  # leave the copy built unmutated
    counts = {}
    for _, verdict, _ in results:
        counts[verdict] = counts.get(verdict, 0) + 1
    with open(os.path.join(scratch, "results.tsv"), "w", encoding="utf-8") as f:
        f.write("id\tfile\tverdict\tdetail\twhat\n")
        for e, verdict, detail in results:
            f.write("\t".join([e["id"], e["file"], verdict, detail, e["what"]]) + "\n")
    print("# %d mutations: %s (%.0f min); results in %s" % (
        len(results), ", ".join("%d %s" % (n, v) for v, n in sorted(counts.items())),
        (time.monotonic() - started) / 60, os.path.join(scratch, "results.tsv")))
    return 0 if counts.get("caught", 0) + counts.get("survived, known", 0) == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
