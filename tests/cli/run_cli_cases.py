#!/usr/bin/python3
"""Black-box tests of one dutycycle executable (soil-sinkage unless --tool says otherwise).

Usage: run_cli_cases.py --bin-dir DIR [--tool NAME] --source-dir SRC
                        [--specials all|none|PREFIX] [CASES.json]

--tool NAME (default soil-sinkage) is the executable in DIR that every case runs; its error
lines start with "NAME: " (TOOL below).

Each case of CASES.json runs the real executable through subprocess, in a fresh temporary
directory (the cwd), with a clean environment (LC_ALL=C, no inherited LANG/LC_*/DUTYCYCLE_*)
unless the case says otherwise, and stdin from the case (empty otherwise). Checks:

  exit             expected exit status (default 0); a death by signal is always a failure
  stderr_regex     an error (exit != 0) must print exactly one line, starting with
                   "TOOL: ", that matches this regex (re.search); required for errors.
                   On success stderr must be empty unless stderr_regex is given (then: one
                   matching line, e.g. a note)
  stdout_empty     default true for an error, no check on success
  stdout_regex     a regex or a list of them (re.search, MULTILINE) that stdout must match
  stdout_lines     number of lines on stdout
  stdout_json      list of {"pointer": "/a/b", then "equals" | "min"/"max" | "type" | "regex"}:
                   stdout must be one JSON document (no NaN, no duplicate keys)
  same_stdout_as   the name of an earlier case whose stdout must be byte-identical but for the
                   provenance's catalog "path" fields (the same catalog read from elsewhere)
  file_same_as_stdout_of   {"file": "case name"}: the file's bytes equal that case's stdout
  file_equals      {"file": "content"}: the file's content after the run
  file_mode        {"file": "0644"}: permission bits (runs use umask 022)
  creates          files the run may (and must) create; anything else new in the directory,
                   e.g. a leftover temporary file, is a failure
  no_file          files that must not exist after the run

Inputs: args (list; "{src}" is the source dir, "{tmp}" the case's directory, also in env and
stdin), stdin (string, or {"generated_by": ...} as below), env ({"NAME": "value"}, null
removes), files ({"name": content}): content is a string, {"directory": true},
{"parts": [[text, times], ...]}, {"from": "soils/x.json", "replace": [[old, new], ...]} (each old
text must occur in the file) or {"generated_by": [TOOL, ARG, ...]}; a lone surrogate
\udc80-\udcff in a content string stands for the raw byte 0x80-0xff.

{"generated_by": [TOOL, ARG, ...]} is the stdout of another tool of --bin-dir (soil-sinkage,
axle-kin, dutycycle-gen or lut-export), run at set-up in the case's directory with the clean
environment from the shipped catalogs; it must exit 0 with an empty stderr. A case that needs
one tool's output as input (soil-sinkage's JSON for dutycycle-gen --contact) gets it fresh, so
it never embeds a copy that goes stale when a catalog's bytes, and so its SHA-256, change.
timeout (s, default 20), comment (ignored).

Then the checks that need code (functions named special_*; they are soil-sinkage's, so
another tool runs with --specials none). Prints "ok NAME" or
"FAIL NAME: reason" per case and "N passed, M failed". Exit status: 1 if anything failed,
else 0. (The tools' output under a comma-decimal locale is tests/cli/test_pipes_and_locale.py's.)
"""
import argparse
import json
import math
import os
import re
import shlex
import signal
import subprocess
import sys
import tempfile
import time

TOOL = "soil-sinkage"  # the default --tool, and the tool the special_* checks are written for

CASE_FIELDS = {
    "name", "comment", "args", "stdin", "env", "files", "timeout", "exit", "stderr_regex",
    "stdout_empty", "stdout_regex", "stdout_lines", "stdout_json", "same_stdout_as",
    "file_same_as_stdout_of", "file_equals", "file_mode", "creates", "no_file",
}

CSV_HEADER = ("wheel_load_N,theta_s_rad,sinkage_m,contact_length_m,minimal_imprint,"
              "pressure_coefficient_Pa,kingpin_ground_offset_m,shear_Nm,bulldozing_Nm,rolling_Nm,"
              "lift_amplitude_Nm,tyre_mode,ground_pressure_Pa,rigid_peak_pressure_Pa,flat_patch_length_m")


class Context:
    def __init__(self, bin_dir, source_dir, tool=None):
        self.bin_dir = os.path.abspath(bin_dir)
        self.source_dir = os.path.abspath(source_dir)
        self.tool = os.path.join(self.bin_dir, tool or TOOL)
        # The name the tool calls itself: each of its error lines starts with "NAME: ".
        self.name = os.path.basename(tool or TOOL)
        self.prefix = self.name + ": "
        self.stdouts = {}  # case name -> stdout bytes, for same_stdout_as


# ---------------------------------------------------------------------------------------------
# Running the tool

def clean_env(overrides=None, tmp="", src=""):
    env = {k: v for k, v in os.environ.items()
           if not (k.startswith("LC_") or k in ("LANG", "LANGUAGE", "LOCPATH")
                   or k.startswith("DUTYCYCLE_"))}
    env["LC_ALL"] = "C"
    for key, value in (overrides or {}).items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = expand(str(value), tmp, src)
    return env


def expand(text, tmp, src):
    return text.replace("{src}", src).replace("{tmp}", tmp)


def run_tool(ctx, args, cwd, env=None, stdin=b"", timeout=20, stdout=None):
    """Runs the tool; returns (exit, stdout bytes, stderr bytes). exit < 0: killed by a signal."""
    kwargs = {}
    if stdout is not None:
        kwargs["stdout"] = stdout
    else:
        kwargs["stdout"] = subprocess.PIPE
    proc = subprocess.run([ctx.tool] + list(args), cwd=cwd, env=env or clean_env(),
                          input=stdin, stderr=subprocess.PIPE, timeout=timeout, **kwargs)
    return proc.returncode, proc.stdout if stdout is None else b"", proc.stderr


CATALOG_PATH = re.compile(rb'"path": ?"[^"]*"')


def without_paths(data):
    """The output with the provenance's catalog paths blanked: where a catalog was read from."""
    return CATALOG_PATH.sub(b'"path":""', data)


def describe_exit(code):
    if code < 0:
        try:
            return "killed by %s" % signal.Signals(-code).name
        except ValueError:
            return "killed by signal %d" % -code
    return "exit %d" % code


def short(data, limit=300):
    text = data.decode("utf-8", "replace") if isinstance(data, bytes) else str(data)
    return text if len(text) <= limit else text[:limit] + "...(%d chars)" % len(text)


def check_error_stderr(ctx, stderr, regex):
    """An error's stderr: exactly one line, "TOOL: ..." (ctx.prefix), matching regex."""
    text = stderr.decode("utf-8", "replace")
    if not text:
        return ["stderr is empty, expected one error line"]
    if not text.endswith("\n") or text.count("\n") != 1:
        return ["stderr is %d lines, expected exactly one: %r" % (text.count("\n") + (not text.endswith("\n")), short(text))]
    line = text[:-1]
    problems = []
    if not line.startswith(ctx.prefix):
        problems.append("stderr does not start with %r: %r" % (ctx.prefix, line))
    if regex is not None and not re.search(regex, line):
        problems.append("stderr %r does not match /%s/" % (line, regex))
    return problems


# ---------------------------------------------------------------------------------------------
# Data-driven cases

def strict_json(data):
    def no_constant(name):
        raise ValueError("non-JSON number %s" % name)

    def no_duplicates(pairs):
        seen = {}
        for key, value in pairs:
            if key in seen:
                raise ValueError("duplicate key %r" % key)
            seen[key] = value
        return seen

    return json.loads(data.decode("utf-8"), parse_constant=no_constant,
                      object_pairs_hook=no_duplicates)


def resolve_pointer(document, pointer):
    if pointer in ("", "/"):
        return document
    value = document
    for token in pointer.lstrip("/").split("/"):
        token = token.replace("~1", "/").replace("~0", "~")
        if isinstance(value, list):
            value = value[int(token)]
        elif isinstance(value, dict):
            value = value[token]
        else:
            raise KeyError(pointer)
    return value


JSON_TYPES = {"number": (int, float), "string": str, "boolean": bool, "null": type(None),
              "object": dict, "array": list}


def check_json_value(document, check):
    pointer = check["pointer"]
    try:
        value = resolve_pointer(document, pointer)
    except (KeyError, IndexError, ValueError):
        return ["stdout JSON has no %s" % pointer]
    problems = []
    if "equals" in check:
        expected = check["equals"]
        if not (value == expected and isinstance(value, bool) == isinstance(expected, bool)):
            problems.append("%s = %r, expected %r" % (pointer, value, expected))
    if "type" in check:
        expected = JSON_TYPES[check["type"]]
        if not isinstance(value, expected) or (check["type"] == "number" and isinstance(value, bool)):
            problems.append("%s = %r is not a %s" % (pointer, value, check["type"]))
    for bound in ("min", "max"):
        if bound in check:
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
                problems.append("%s = %r is not a finite number" % (pointer, value))
            elif (bound == "min" and value < check[bound]) or (bound == "max" and value > check[bound]):
                problems.append("%s = %r, expected %s %r" % (pointer, value,
                                                             ">=" if bound == "min" else "<=",
                                                             check[bound]))
    if "regex" in check and not (isinstance(value, str) and re.search(check["regex"], value)):
        problems.append("%s = %r does not match /%s/" % (pointer, value, check["regex"]))
    return problems


GENERATORS = ("soil-sinkage", "axle-kin", "dutycycle-gen", "lut-export")


def generated(ctx, tmp, spec):
    """{"generated_by": [TOOL, ARG, ...]}: TOOL's stdout, run now (see the module docstring)."""
    if set(spec) != {"generated_by"} or not spec["generated_by"] or spec["generated_by"][0] not in GENERATORS:
        raise ValueError("generated_by must be [TOOL, ARG, ...] with TOOL one of %s: %r"
                         % (", ".join(GENERATORS), spec))
    tool, args = spec["generated_by"][0], [expand(a, tmp, ctx.source_dir) for a in spec["generated_by"][1:]]
    proc = subprocess.run([os.path.join(ctx.bin_dir, tool)] + args, cwd=tmp,
                          env=clean_env(None, tmp, ctx.source_dir), capture_output=True, timeout=20)
    if proc.returncode != 0 or proc.stderr:
        raise ValueError("generated_by %s: %s, stderr %r" % (" ".join([tool] + args), describe_exit(proc.returncode),
                                                             short(proc.stderr)))
    return proc.stdout


def make_file(ctx, tmp, name, spec):
    path = os.path.join(tmp, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if isinstance(spec, str):
        content = spec.encode("utf-8", "surrogateescape")
    elif isinstance(spec, dict) and spec.get("directory"):
        os.makedirs(path, exist_ok=True)
        return
    elif isinstance(spec, dict) and "parts" in spec:
        content = "".join(text * times for text, times in spec["parts"]).encode("utf-8", "surrogateescape")
    elif isinstance(spec, dict) and "generated_by" in spec:
        content = generated(ctx, tmp, spec)
    elif isinstance(spec, dict) and "from" in spec:
        with open(os.path.join(ctx.source_dir, spec["from"]), encoding="utf-8") as f:
            text = f.read()
        for old, new in spec.get("replace", []):
            if old not in text:
                raise ValueError("file %s: %r does not occur in %s (the catalog changed?)"
                                 % (name, old, spec["from"]))
            text = text.replace(old, new)
        content = text.encode("utf-8", "surrogateescape")
    else:
        raise ValueError("file %s: unknown content spec %r" % (name, spec))
    with open(path, "wb") as f:
        f.write(content)


def snapshot(tmp):
    entries = set()
    for root, dirs, files in os.walk(tmp):
        for n in dirs + files:
            entries.add(os.path.relpath(os.path.join(root, n), tmp))
    return entries


def run_case(ctx, case):
    """Returns a list of failure reasons (empty: passed)."""
    unknown = set(case) - CASE_FIELDS
    if unknown:
        return ["unknown case field(s) %s" % ", ".join(sorted(unknown))]
    expected_exit = case.get("exit", 0)
    if expected_exit != 0 and "stderr_regex" not in case:
        return ["an error case needs a stderr_regex"]
    with tempfile.TemporaryDirectory(prefix=ctx.name + "-case-") as tmp:
        tmp = os.path.realpath(tmp)
        stdin = case.get("stdin", "")
        try:
            for name, spec in case.get("files", {}).items():
                make_file(ctx, tmp, name, spec)
            stdin = (generated(ctx, tmp, stdin) if isinstance(stdin, dict)
                     else expand(stdin, tmp, ctx.source_dir).encode("utf-8"))
        except (OSError, ValueError, subprocess.TimeoutExpired) as e:
            return ["case set-up: %s" % e]
        before = snapshot(tmp)
        args = [expand(a, tmp, ctx.source_dir) for a in case.get("args", [])]
        env = clean_env(case.get("env"), tmp, ctx.source_dir)
        try:
            code, out, err = run_tool(ctx, args, tmp, env, stdin, case.get("timeout", 20))
        except subprocess.TimeoutExpired:
            return ["timed out after %ss" % case.get("timeout", 20)]
        ctx.stdouts[case["name"]] = out
        problems = []
        if code != expected_exit:
            problems.append("%s, expected exit %d (stderr: %r)" % (describe_exit(code), expected_exit, short(err)))

        if expected_exit != 0 or code != 0:
            problems += check_error_stderr(ctx, err, case.get("stderr_regex"))
        elif "stderr_regex" in case:
            problems += check_error_stderr(ctx, err, case["stderr_regex"])
        elif err:
            problems.append("stderr not empty on success: %r" % short(err))

        if case.get("stdout_empty", expected_exit != 0) and out:
            problems.append("stdout not empty: %r" % short(out))
        regexes = case.get("stdout_regex", [])
        for regex in [regexes] if isinstance(regexes, str) else regexes:
            if not re.search(regex, out.decode("utf-8", "replace"), re.MULTILINE):
                problems.append("stdout does not match /%s/: %r" % (regex, short(out)))
        if "stdout_lines" in case:
            lines = out.decode("utf-8", "replace").splitlines()
            if len(lines) != case["stdout_lines"] or (out and not out.endswith(b"\n")):
                problems.append("stdout has %d lines, expected %d (newline-terminated)"
                                % (len(lines), case["stdout_lines"]))
        if "stdout_json" in case:
            try:
                document = strict_json(out)
            except ValueError as e:
                problems.append("stdout is not one JSON document (%s): %r" % (e, short(out)))
            else:
                for check in case["stdout_json"]:
                    problems += check_json_value(document, check)
        if "same_stdout_as" in case:
            other = case["same_stdout_as"]
            if other not in ctx.stdouts:
                problems.append("same_stdout_as: no earlier case %r" % other)
            elif without_paths(ctx.stdouts[other]) != without_paths(out):
                problems.append("stdout differs from case %r's" % other)

        after = snapshot(tmp)
        allowed = set(case.get("creates", []))
        stray = sorted(after - before - allowed
                       - {os.path.dirname(p) for p in allowed if os.path.dirname(p)})
        if stray:
            problems.append("left behind in the directory: %s" % ", ".join(stray))
        for name in case.get("creates", []):
            if name not in after:
                problems.append("%s was not created" % name)
        for name in case.get("no_file", []):
            if os.path.lexists(os.path.join(tmp, name)):
                problems.append("%s exists after the run" % name)
        for name, content in case.get("file_equals", {}).items():
            try:
                with open(os.path.join(tmp, name), "rb") as f:
                    actual = f.read()
            except OSError as e:
                problems.append("%s: %s" % (name, e))
                continue
            if actual != content.encode("utf-8"):
                problems.append("%s changed: %r, expected %r" % (name, short(actual), content))
        for name, other in case.get("file_same_as_stdout_of", {}).items():
            try:
                with open(os.path.join(tmp, name), "rb") as f:
                    actual = f.read()
            except OSError as e:
                problems.append("%s: %s" % (name, e))
                continue
            if other not in ctx.stdouts:
                problems.append("file_same_as_stdout_of: no earlier case %r" % other)
            elif not ctx.stdouts[other]:
                problems.append("case %r has an empty stdout to compare with" % other)
            elif actual != ctx.stdouts[other]:
                problems.append("%s (%d bytes) differs from case %r's stdout (%d bytes)"
                                % (name, len(actual), other, len(ctx.stdouts[other])))
        for name, mode in case.get("file_mode", {}).items():
            try:
                actual = os.stat(os.path.join(tmp, name)).st_mode & 0o7777
            except OSError as e:
                problems.append("%s: %s" % (name, e))
                continue
            if actual != int(mode, 8):
                problems.append("%s has mode %04o, expected %s" % (name, actual, mode))
        return problems


# ---------------------------------------------------------------------------------------------
# Checks that need code

SPECIALS = []


def special(name):
    def register(function):
        SPECIALS.append((name, function))
        return function
    return register


def load_rows(n, first=1000.0):
    return "wheel_load_N\n" + "".join("%.1f\n" % (first + (i % 5000)) for i in range(n))


@special("pipe: --format csv --from - | head -1 prints no message")
def special_head(ctx, tmp):
    stdin_path = os.path.join(tmp, "rows.csv")
    with open(stdin_path, "w") as f:
        f.write(load_rows(20000))  # ~2.4 MB of output: far more than the pipe holds
    command = "%s --format csv --from - | head -1" % shlex.quote(ctx.tool)
    with open(stdin_path, "rb") as stdin:
        # restore_signals (the default) gives bash and the tool the default SIGPIPE action.
        proc = subprocess.run(["bash", "-c", command], cwd=tmp, env=clean_env(), stdin=stdin,
                              capture_output=True, timeout=20)
    problems = []
    if proc.returncode != 0:
        problems.append("pipeline %s" % describe_exit(proc.returncode))
    if proc.stderr:
        problems.append("stderr not empty: %r" % short(proc.stderr))
    if proc.stdout.decode("utf-8", "replace") != CSV_HEADER + "\n":
        problems.append("stdout is not the CSV header line: %r" % short(proc.stdout))
    return problems


def dev_full_check(ctx, tmp, args, stdin=b""):
    with open("/dev/full", "wb") as full:
        code, _, err = run_tool(ctx, args, tmp, stdin=stdin, stdout=full)
    problems = []
    if code != 74:
        problems.append("%s, expected exit 74" % describe_exit(code))
    problems += check_error_stderr(ctx, err, r"standard output|/dev/full")
    return problems


@special("stdout > /dev/full: JSON run exits 74 with one message")
def special_dev_full_json(ctx, tmp):
    return dev_full_check(ctx, tmp, [])


@special("stdout > /dev/full: CSV run exits 74 with one message")
def special_dev_full_csv(ctx, tmp):
    return dev_full_check(ctx, tmp, ["--format", "csv"])


@special("stdout > /dev/full: filter of 3000 rows exits 74 with one message")
def special_dev_full_filter(ctx, tmp):
    # The output (~360 kB) overflows the stdio buffer, so the write fails while rows stream.
    return dev_full_check(ctx, tmp, ["--from", "-"], stdin=load_rows(3000).encode())


@special("stdout > /dev/full: --version exits 74 with one message")
def special_dev_full_version(ctx, tmp):
    return dev_full_check(ctx, tmp, ["--version"])


def project_version(source_dir):
    with open(os.path.join(source_dir, "CMakeLists.txt"), encoding="utf-8") as f:
        match = re.search(r"project\s*\(\s*dutycycle\s+VERSION\s+([0-9][0-9.]*)", f.read())
    if not match:
        raise ValueError("no project(dutycycle VERSION ...) in CMakeLists.txt")
    return match.group(1)


@special("--version prints exactly 'soil-sinkage <version>'")
def special_version(ctx, tmp):
    version = project_version(ctx.source_dir)
    code, out, err = run_tool(ctx, ["--version"], tmp)
    problems = []
    if code != 0:
        problems.append(describe_exit(code))
    if out != ("%s %s\n" % (TOOL, version)).encode():
        problems.append("stdout %r, expected %r" % (short(out), "%s %s\n" % (TOOL, version)))
    if err:
        problems.append("stderr not empty: %r" % short(err))
    code, out, _ = run_tool(ctx, [], tmp)
    try:
        reported = strict_json(out)["provenance"]["version"]
    except (ValueError, KeyError, TypeError):
        reported = None
    if reported != version:
        problems.append("JSON provenance.version is %r, expected %r" % (reported, version))
    return problems


HELP_OPTIONS = ["-h", "--help", "--soil", "--tractor", "--model", "--wheel", "--wheel-load",
                "--wheel-load-fraction", "--sinkage", "--tyre", "--inflation-bar", "--format", "-o",
                "--output", "--from", "--version"]


@special("--help exits 0 and mentions every option and exit status")
def special_help(ctx, tmp):
    code, out, err = run_tool(ctx, ["--help"], tmp)
    text = out.decode("utf-8", "replace")
    problems = []
    if code != 0:
        problems.append(describe_exit(code))
    if err:
        problems.append("stderr not empty: %r" % short(err))
    for option in HELP_OPTIONS:
        if not re.search(r"(?<![\w-])%s(?![\w-])" % re.escape(option), text):
            problems.append("help does not mention %s" % option)
    # Every option the help lists (lines "  -o,--output TEXT ...") is one this test knows.
    for group in re.findall(r"^\s+(-[-\w]+(?:,-[-\w]+)*)", text, re.MULTILINE):
        for option in group.split(","):
            if option not in HELP_OPTIONS:
                problems.append("help lists %s, which this test does not know" % option)
    for status in ("64", "65", "66", "70", "73", "74"):
        if not re.search(r"\b%s\b" % status, text):
            problems.append("help does not explain exit status %s" % status)
    code_h, out_h, _ = run_tool(ctx, ["-h"], tmp)
    if (code_h, out_h) != (code, out):
        problems.append("-h differs from --help")
    return problems


FILTER_INPUT = "wheel_load_N,n,k_c\n8000,1.01,60\n9000,0.9,100\n10000,1.1,50\n"


def csv_rows(text):
    return [line.split(",") for line in text.splitlines()]


@special("filter: wheel_load_N,n,k_c with 3 rows gives a header and 3 rows")
def special_filter_good(ctx, tmp):
    code, out, err = run_tool(ctx, ["--from", "-"], tmp, stdin=FILTER_INPUT.encode())
    problems = []
    if code != 0 or err:
        return ["%s, stderr %r" % (describe_exit(code), short(err))]
    lines = out.decode().splitlines()
    if not out.endswith(b"\n"):
        problems.append("stdout does not end with a newline")
    if not lines or lines[0] != CSV_HEADER:
        problems.append("first line is not the CSV header: %r" % (lines[:1],))
    rows = lines[1:]
    if len(rows) != FILTER_INPUT.count("\n") - 1:
        problems.append("%d result rows for %d input rows" % (len(rows), FILTER_INPUT.count("\n") - 1))
    width = len(CSV_HEADER.split(","))
    for i, row in enumerate(rows, 2):
        fields = row.split(",")
        if len(fields) != width:
            problems.append("row %d has %d fields, expected %d" % (i, len(fields), width))
            continue
        # The rigid tyre's row: numbers, then tyre_mode "rigid", no ground pressure, the rigid
        # wheel's peak pressure, no flat patch.
        numeric, tyre_mode, ground, peak, flat = fields[:11] + fields[13:14], fields[11], fields[12], None, fields[14]
        if tyre_mode != "rigid" or ground != "" or flat != "":
            problems.append("row %d: tyre columns %r, expected rigid,,PEAK," % (i, fields[11:]))
        try:
            values = [float(x) for x in numeric]
        except ValueError:
            problems.append("row %d is not all numbers: %r" % (i, row))
            continue
        if not all(math.isfinite(v) for v in values):
            problems.append("row %d has a non-finite value: %r" % (i, row))
    # The wheel_load_N column echoes the input loads, in order.
    loads = [float(r.split(",")[0]) for r in rows if r]
    if loads != [8000.0, 9000.0, 10000.0]:
        problems.append("wheel_load_N column %r, expected the input loads" % loads)
    # Each row equals a single run with the same parameters as a catalog edit.
    for row, (W, n, kc) in zip(rows, [("8000", "1.01", "60"), ("9000", "0.9", "100"), ("10000", "1.1", "50")]):
        soil_path = os.path.join(tmp, "soil-%s.json" % W)
        with open(os.path.join(ctx.source_dir, "soils", "fertile-loam.json")) as f:
            text = f.read()
        text = text.replace('"n": 1.01', '"n": %s' % n).replace('"k_c": 60,', '"k_c": %s,' % kc)
        with open(soil_path, "w") as f:
            f.write(text)
        c, single, e = run_tool(ctx, ["--soil", soil_path, "--wheel-load", W, "--format", "csv"], tmp)
        single_lines = single.decode().splitlines()
        if c != 0 or len(single_lines) != 2 or single_lines[1] != row:
            problems.append("row for W=%s differs from the single run with the same soil: %r vs %r"
                            % (W, row, single_lines[1:] or short(e)))
    # Comments and blank lines are skipped; the rows still count.
    code2, out2, err2 = run_tool(ctx, ["--from", "-"], tmp,
                                 stdin=("# loads\n\n" + FILTER_INPUT.replace("\n", "\r\n")).encode())
    if code2 != 0 or out2 != out:
        problems.append("CRLF input with a comment and a blank line: %s, stdout differs: %r"
                        % (describe_exit(code2), short(err2)))
    return problems


FILTER_ERRORS = [
    # (label, extra args, stdin, line, regex that must follow "<stdin>:LINE: ")
    ("a non-number", [], "wheel_load_N,n,k_c\n8000,1.01,60\n9000,abc,100\n10000,1.1,50\n", 3,
     r'column n: "abc" is not a finite number'),
    ("the wrong field count", [], "wheel_load_N,n,k_c\n8000,1.01,60\n9000,100\n", 3,
     r"2 fields, expected 3"),
    ("too many fields", [], "wheel_load_N,n,k_c\n8000,1.01,60\n9000,0.9,100,7\n", 3,
     r"4 fields, expected 3"),
    ("an unknown column", [], "wheel_load_N,n,kc\n8000,1.01,60\n", 1,
     r'unknown column "kc" \(expected .*k_c'),
    ("NaN", [], "wheel_load_N,n,k_c\n8000,1.01,60\n9000,1.01,NaN\n", 3,
     r'column k_c: "NaN" is not a finite number'),
    ("inf", [], "wheel_load_N,n,k_c\n8000,1.01,60\ninf,1.01,60\n", 3,
     r'column wheel_load_N: "inf" is not a finite number'),
    ("a negative n", [], "wheel_load_N,n,k_c\n8000,1.01,60\n9000,-1,60\n", 3,
     r"n = -1: expected .*\[0, 2\]"),
    ("a negative wheel load", [], "wheel_load_N,n,k_c\n8000,1.01,60\n-5,1.01,60\n", 3,
     r"wheel load -5 N: expected a positive"),
    ("a load the soil cannot carry", [], "wheel_load_N,n,k_c\n8000,1.01,60\n1e9,1.01,60\n", 3,
     r"wheel load 1000000000 N exceeds"),
    ("a rigid surface given k_c", ["--soil", "asphalt"], "wheel_load_N,k_c\n8000,60\n", 1,
     r'column "k_c": the rigid surface "asphalt" has no soil parameters'),
    ("a line number after comments", [], "# loads\n\nwheel_load_N,n,k_c\n8000,1.01,60\n\n9000,x,1\n", 6,
     r'column n: "x" is not a finite number'),
    ("a negative inflation pressure", [], "inflation_pressure_Pa\n100000\n-1e5\n", 3,
     r"inflation_pressure_Pa = -100000: expected a pressure in \(0, 1e\+06\] Pa"),
    ("a zero inflation pressure", [], "inflation_pressure_Pa\n100000\n0\n", 3,
     r"inflation_pressure_Pa = 0: expected a pressure in"),
    ("a NaN inflation pressure", [], "inflation_pressure_Pa\n100000\nnan\n", 3,
     r'column inflation_pressure_Pa: "nan" is not a finite number'),
    ("an absurd inflation pressure (20 bar)", [], "inflation_pressure_Pa\n100000\n2e6\n", 3,
     r"inflation_pressure_Pa = 2000000: expected a pressure in \(0, 1e\+06\] Pa, i\.e\. above 0 and at most 10 bar"),
    ("an inflation pressure with the rigid tyre", ["--tyre", "rigid"], "inflation_pressure_Pa\n100000\n", 1,
     r'column "inflation_pressure_Pa": the tyre model was set to rigid'),
    ("a pressure so low the patch outgrows the tyre", [], "inflation_pressure_Pa\n100000\n1000\n", 3,
     r"the ground pressure p_g = 31000 Pa spreads the wheel load 8829 N over a flat patch "
     r"L_f = W/\(b p_g\) = 1\.\d+ m, not shorter than the tyre's diameter 2r = 0\.9 m"),
]


@special("filter: bad rows fail with exit 65 naming <stdin>:LINE")
def special_filter_errors(ctx, tmp):
    _, good, _ = run_tool(ctx, ["--from", "-"], tmp, stdin=FILTER_INPUT.encode())
    good_lines = good.decode().splitlines(keepends=True)
    problems = []
    for label, extra, stdin, line, regex in FILTER_ERRORS:
        code, out, err = run_tool(ctx, ["--from", "-"] + extra, tmp, stdin=stdin.encode())
        if code != 65:
            problems.append("%s: %s, expected 65 (stderr %r)" % (label, describe_exit(code), short(err)))
        for p in check_error_stderr(ctx, err, r"^soil-sinkage: <stdin>:%d: %s" % (line, regex)):
            problems.append("%s: %s" % (label, p))
        # Streamed: what came out before the bad row is the header and the good rows only.
        if line == 1 and out:
            problems.append("%s: stdout not empty for a bad header: %r" % (label, short(out)))
        elif line > 1 and extra == [] and "8000,1.01,60\n" in stdin:
            if out and out.decode() != "".join(good_lines[:len(out.decode().splitlines())]):
                problems.append("%s: stdout before the error is not a prefix of the good output: %r"
                                % (label, short(out)))
    return problems


@special("filter -o: a bad row leaves no output file and no temporary file")
def special_filter_output(ctx, tmp):
    code, out, err = run_tool(ctx, ["--from", "-", "-o", "table.csv"], tmp,
                              stdin=(FILTER_INPUT + "1,2\n").encode())
    problems = []
    if code != 65:
        problems.append("%s, expected 65" % describe_exit(code))
    problems += check_error_stderr(ctx, err, r"<stdin>:5: 2 fields, expected 3")
    if out:
        problems.append("stdout not empty: %r" % short(out))
    left = sorted(os.listdir(tmp))
    if left:
        problems.append("left behind: %s" % ", ".join(left))
    return problems


# ---------------------------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--tool", default=TOOL, help="executable in --bin-dir the cases run")
    parser.add_argument("--specials", default="all",
                        help="which coded checks (soil-sinkage's) to run: all, none, or a "
                             "name prefix such as 'filter'")
    parser.add_argument("cases", nargs="?")
    options = parser.parse_args()
    os.umask(0o022)
    ctx = Context(options.bin_dir, options.source_dir, options.tool)
    if not os.access(ctx.tool, os.X_OK):
        print("FAIL setup: %s is not an executable" % ctx.tool)
        print("0 passed, 1 failed")
        return 1
    cases = []
    if options.cases:
        with open(options.cases, encoding="utf-8") as f:
            cases = json.load(f)
    if isinstance(cases, dict):
        cases = cases["cases"]

    passed = failed = 0
    started = time.monotonic()
    names = set()

    def report(name, problems):
        nonlocal passed, failed
        if problems:
            failed += 1
            print("FAIL %s: %s" % (name, "; ".join(problems)))
        else:
            passed += 1
            print("ok %s" % name)
        sys.stdout.flush()

    for case in cases:
        name = case.get("name", "(unnamed)")
        if name in names:
            report(name, ["duplicate case name"])
            continue
        names.add(name)
        try:
            problems = run_case(ctx, case)
        except Exception as e:  # a broken case is a failure, never a crash of the runner
            problems = ["runner error: %r" % e]
        report(name, problems)

    for name, function in SPECIALS:
        if options.specials == "none" or (options.specials != "all" and not name.startswith(options.specials)):
            continue
        with tempfile.TemporaryDirectory(prefix=ctx.name + "-special-") as tmp:
            try:
                problems = function(ctx, tmp)
            except Exception as e:
                problems = ["runner error: %r" % e]
        report(name, problems)

    print("# %.1f s" % (time.monotonic() - started))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
