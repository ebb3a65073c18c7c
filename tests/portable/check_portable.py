#!/usr/bin/env python3
"""Checks that ELF binaries load on a controller's older glibc (share/doc/cosim.md, "Portable
binaries"), from what readelf reads in them:
  - NEEDED: only glibc's own libraries (libc, libm, libpthread, libdl, librt, the loader);
  - version requirements: GLIBC_x.y at most --max-glibc (2.17), and none of GLIBCXX_, CXXABI_,
    GCC_ (the C++ runtime and libgcc are linked in) or GLIBC_PRIVATE;
  - RUNPATH/RPATH: no empty entry (it searches the current directory) and none relative (only
    absolute paths and $ORIGIN).
A statically linked executable needs nothing and passes the first two.
--runpath-only checks the third alone (for every target of the build, portable or not).
--expect-problem REGEX (repeatable) turns the check around, for a binary known not to be
portable: exit 0 only if every REGEX matches one of the problems found.
Exit 0 when all binaries pass, 1 otherwise (each problem printed with its binary).
"""
import argparse
import re
import subprocess
import sys

ALLOWED_NEEDED = re.compile(
    r"(libc\.so\.6|libm\.so\.6|libpthread\.so\.0|libdl\.so\.2|librt\.so\.1|ld-linux[-a-z0-9_.]*\.so\.[0-9])$")


def readelf(tool, *args):
    result = subprocess.run([tool, "--wide", *args], capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"check_portable.py: {' '.join([tool, *args])}: {result.stderr.strip()}")
    return result.stdout


def glibc_key(text):
    return tuple(int(p) for p in text.split("."))


def runpath_problems(dynamic):
    problems = []
    for kind, value in re.findall(r"\((RUNPATH|RPATH)\)\s+Library (?:runpath|rpath): \[(.*)\]", dynamic):
        entries = value.split(":")
        if "" in entries:
            problems.append(f"{kind} [{value}] has an empty entry (it searches the current directory)")
        for entry in entries:
            if entry and not (entry.startswith("/") or entry.startswith("$ORIGIN")):
                problems.append(f"{kind} [{value}] has the relative entry {entry!r}")
    return problems


def portability_problems(tool, path, max_glibc):
    dynamic = readelf(tool, "--dynamic", path)
    problems = runpath_problems(dynamic)
    for needed in re.findall(r"\(NEEDED\)\s+Shared library: \[(.*)\]", dynamic):
        if not ALLOWED_NEEDED.match(needed):
            problems.append(f"NEEDED {needed}: not one of glibc's own libraries")
    # The version needs (.gnu.version_r): "File: libc.so.6 ..." then "Name: GLIBC_2.14 ...".
    versions = readelf(tool, "--version-info", path)
    needs = re.findall(r"Name: (\S+)\s+Flags", versions)
    too_new = {}
    for name in needs:
        glibc = re.fullmatch(r"GLIBC_([0-9.]+)", name)
        if glibc:
            if glibc_key(glibc.group(1)) > glibc_key(max_glibc):
                too_new[name] = []
        else:
            problems.append(f"needs version {name} (only GLIBC_x.y up to {max_glibc} is allowed)")
    if too_new:
        # Name the symbols that need each: what to pin or avoid (lib/src/portable/glibc_compat.c).
        for line in readelf(tool, "--dyn-syms", path).splitlines():
            match = re.search(r" UND (\S+)@(GLIBC_[0-9.]+)", line)
            if match and match.group(2) in too_new:
                too_new[match.group(2)].append(match.group(1))
        for name, symbols in sorted(too_new.items()):
            problems.append(f"needs {name} > GLIBC_{max_glibc}: {', '.join(sorted(symbols)) or '(no symbol named)'}")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--readelf", default="readelf")
    parser.add_argument("--max-glibc", default="2.17")
    parser.add_argument("--runpath-only", action="store_true")
    parser.add_argument("--expect-problem", action="append", default=[])
    parser.add_argument("binaries", nargs="+")
    args = parser.parse_args()
    found = []
    for path in args.binaries:
        problems = (runpath_problems(readelf(args.readelf, "--dynamic", path)) if args.runpath_only
                    else portability_problems(args.readelf, path, args.max_glibc))
        for problem in problems:
            found.append(problem)
            print(f"{path}: {problem}")
        if not problems:
            print(f"{path}: ok")
    if args.expect_problem:
        missed = [r for r in args.expect_problem if not any(re.search(r, p) for p in found)]
        for r in missed:
            print(f"expected a problem matching {r!r}, found none")
        return 1 if missed else 0
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
