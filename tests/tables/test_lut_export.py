#!/usr/bin/python3
"""Black-box tests of lut-export, the look-up-table exporter for the bench's DAQ.

Usage: test_lut_export.py --bin-dir DIR --source-dir SRC

DIR holds the built dutycycle-gen and lut-export, SRC is the repository (catalogs, schemas).
Every run goes through the real executables in a fresh temporary directory, with a clean
environment (LC_ALL=C, no inherited LANG/LC_*/DUTYCYCLE_*, DUTYCYCLE_DATA_DIR=SRC).  Tables are
read back independently: tsv/csv by a strict parser here, json with python3-jsonschema
(Draft7Validator), tdms with read_tdms.py next to this file, written from NI's format
description and not from the project's writer.

What is checked (share/doc/model.md section 8, README "lut-export", /work/shared/DAQ.md):
  * read_tdms.py itself, on hand-built files: several segments, raw-data indexes 0xFFFFFFFF and
    0x00000000, a segment without metadata, chunks, every property type, and refusals;
  * the tdms table equals the tsv table of the same inputs column by column (within half a unit
    of the tsv's last printed decimal), names, units, wf_start_offset/wf_increment = x0/dx and
    the provenance in the file property "dutycycle_metadata";
  * byte-identical tables and sidecars for the same inputs, twice, and under de_DE.UTF-8 (from
    `locale -a`, else built with localedef under the scratch directory; tests/support/comma_locale.py);
  * the tsv/csv layout, the json table and the sidecars against their schemas;
  * --check: accepts fresh tables, rejects each corruption with exit 65 and a one-line reason;
  * the bench's pressure limit, passive limiting, --points, --tolerance-N (against an
    interpolation written here), --from/--to coverage, --constant-pressure,
    --valve-calibration, and bad input with its exit status.

Prints "ok NAME" or "FAIL NAME: reason" per check (nothing is skipped: a missing prerequisite
fails with its install hint), then "N passed, M failed"; exits 1 if anything failed.  Takes a few seconds.
"""
import argparse
import bisect
import hashlib
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import read_tdms  # noqa: E402  (the independent reader next to this file)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "support"))
from comma_locale import comma_locale  # noqa: E402

try:
    from jsonschema import Draft7Validator
except ImportError:  # pragma: no cover
    Draft7Validator = None

TOOL = "lut-export"
PA_PER_BAR = 1e5
NUMBER = re.compile(r"^-?[0-9]+(\.[0-9]+)?$")
NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
VALUE_COLUMNS = ["force_pos_N", "force_neg_N", "p_A_bar", "p_B_bar",
                 "passive_pos", "passive_neg", "limited_A", "limited_B"]
FLAG_COLUMNS = ["passive_pos", "passive_neg", "limited_A", "limited_B"]
SUMMARY_RE = re.compile(r"passive-limited \+u (\d+) -u (\d+); pressure-limited A (\d+) B (\d+)")


class Failure(Exception):
    """A check failed; the message is the reason."""


def require(condition, reason):
    if not condition:
        raise Failure(reason)


class Suite:
    def __init__(self):
        self.passed = self.failed = 0

    def run(self, name, function, *args):
        """Runs one check: it passes unless it raises (Failure: its reason; else a traceback)."""
        try:
            function(*args)
        except Failure as failure:
            self.failed += 1
            print("FAIL %s: %s" % (name, failure))
        except Exception:  # a bug in the test or a crash reading the output: a failure too
            self.failed += 1
            print("FAIL %s: %s" % (name, traceback.format_exc(limit=3).strip().replace("\n", " | ")))
        else:
            self.passed += 1
            print("ok %s" % name)
        sys.stdout.flush()


# ---------------------------------------------------------------------------------------------
# Running the tools

class Result:
    def __init__(self, args, code, stdout, stderr):
        self.args, self.code, self.stdout, self.stderr = args, code, stdout, stderr

    @property
    def err(self):
        return self.stderr.decode("utf-8", "replace")

    def describe(self):
        return "`%s` exit %s, stderr %r" % (" ".join(self.args), self.code, self.err.strip()[:300])


class Tools:
    def __init__(self, bin_dir, source_dir, work):
        self.bin_dir = os.path.abspath(bin_dir)
        self.src = os.path.abspath(source_dir)
        self.work = work
        self.counter = 0
        env = {k: v for k, v in os.environ.items()
               if not (k == "LANG" or k.startswith("LC_") or k.startswith("DUTYCYCLE_"))}
        env["LC_ALL"] = "C"
        env["DUTYCYCLE_DATA_DIR"] = self.src
        self.env = env

    def path(self, *parts):
        return os.path.join(self.src, *parts)

    def bench(self):
        return self.path("share", "bench", "paper-platform.json")

    def fresh_dir(self, label="run"):
        self.counter += 1
        directory = os.path.join(self.work, "%03d-%s" % (self.counter, label))
        os.makedirs(directory)
        return directory

    def run(self, tool, args, cwd=None, stdin=b"", env=None, timeout=20):
        command = [os.path.join(self.bin_dir, tool)] + list(args)
        environment = dict(self.env)
        environment.update(env or {})
        completed = subprocess.run(command, input=stdin, cwd=cwd or self.work, env=environment,
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
        shown = [tool] + [a.replace(self.work + os.sep, "") for a in args]
        return Result(shown, completed.returncode, completed.stdout, completed.stderr)

    def dutycycle(self, name, soil, tractor="t4-75-4rm", extra=("--return",)):
        """dutycycle-gen's CSV for a soil (an id in SRC/soils or a path) and tractor, as a file."""
        soil_path = soil if os.path.sep in soil else self.path("soils", soil + ".json")
        result = self.run("dutycycle-gen", ["--soil", soil_path,
                                            "--tractor", self.path("tractors", tractor + ".json"),
                                            "--bench", self.bench()] + list(extra))
        if result.code != 0:
            raise RuntimeError("cannot make the duty cycle %s: %s" % (name, result.describe()))
        path = os.path.join(self.work, name + ".csv")
        with open(path, "wb") as stream:
            stream.write(result.stdout)
        return path

    def lut(self, args, cwd=None, **kwargs):
        """lut-export with the repository's bench catalog, unless args name another."""
        # --check reads the bench from the table's metadata: it takes no --bench.
        bench = [] if "--bench" in args or "--check" in args else ["--bench", self.bench()]
        return self.run(TOOL, bench + list(args), cwd=cwd, **kwargs)


def expect_ok(result):
    require(result.code == 0, "expected exit 0: " + result.describe())
    return result


def expect_error(result, code, pattern, file_name=None):
    """Exit `code`, nothing on stdout, one stderr line 'lut-export: ...' matching `pattern`."""
    require(result.code == code, "expected exit %d: %s" % (code, result.describe()))
    require(result.stdout == b"", "stdout not empty on error: %r" % result.stdout[:200])
    lines = result.err.splitlines()
    require(len(lines) == 1 and result.err.endswith("\n"),
            "expected exactly one stderr line, got %d: %r" % (len(lines), result.err[:400]))
    require(lines[0].startswith(TOOL + ": "), "stderr does not start with %r: %r" % (TOOL + ": ", lines[0]))
    require(re.search(pattern, lines[0], re.IGNORECASE),
            "reason does not match /%s/: %r (command: %s)" % (pattern, lines[0], " ".join(result.args)))
    if file_name:
        require(file_name in lines[0], "reason does not name the file %s: %r" % (file_name, lines[0]))
    return lines[0]


def summary_counts(result):
    match = SUMMARY_RE.search(result.err)
    require(match, "no flag summary on stderr: %r" % result.err)
    return tuple(int(group) for group in match.groups())


# ---------------------------------------------------------------------------------------------
# Reading tables back

class Table:
    """A text table: header names, columns of floats, and the printed decimals per column."""

    def __init__(self, names, columns, decimals, text):
        self.names, self.columns, self.decimals, self.text = names, columns, decimals, text

    def half_unit(self, name):
        return 0.5 * 10.0 ** -self.decimals[name]

    def __len__(self):
        return len(self.columns[self.names[0]])


def parse_text_table(data, separator):
    """Strict reader of the tsv/csv layout LabVIEW needs; raises Failure naming the offence."""
    require(isinstance(data, bytes), "internal: bytes expected")
    require(not data.startswith(b"\xef\xbb\xbf"), "starts with a byte-order mark")
    require(b"\r" not in data, "contains a carriage return")
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError:
        raise Failure("not plain ASCII") from None
    require(text.endswith("\n"), "last line has no newline")
    lines = text[:-1].split("\n")
    other = "," if separator == "\t" else "\t"
    names = lines[0].split(separator)
    require(all(NAME.match(name) for name in names),
            "header line is not %r-separated column names: %r" % (separator, lines[0]))
    require(len(set(names)) == len(names), "duplicate column names: %r" % lines[0])
    require(len(lines) >= 3, "fewer than two data rows")
    columns = {name: [] for name in names}
    decimals = {}
    for number, line in enumerate(lines[1:], start=2):
        require(other not in line, "line %d contains %r: %r" % (number, other, line))
        cells = line.split(separator)
        require(len(cells) == len(names), "line %d has %d fields, the header %d: %r"
                % (number, len(cells), len(names), line))
        for name, cell in zip(names, cells):
            require(NUMBER.match(cell), "line %d column %s: %r is not a plain '.'-decimal number"
                    % (number, name, cell))
            places = len(cell.split(".")[1]) if "." in cell else 0
            if name in decimals:
                require(places == decimals[name], "line %d column %s: %r has %d decimals, earlier "
                        "rows %d (fixed precision expected)" % (number, name, cell, places, decimals[name]))
            decimals[name] = places
            columns[name].append(float(cell))
    return Table(names, columns, decimals, text)


def read_file(path):
    with open(path, "rb") as stream:
        return stream.read()


def sha256_hex(data):
    return hashlib.sha256(data).hexdigest()


def load_schema(tools, name):
    with open(tools.path("schemas", name)) as stream:
        return json.load(stream)


def schema_errors(schema, document):
    if Draft7Validator is None:
        raise Failure("python3-jsonschema is not installed (apt install python3-jsonschema; "
                      "share/quickstart.sh installs it as root)")
    return ["%s: %s" % ("/" + "/".join(str(p) for p in error.absolute_path), error.message)
            for error in sorted(Draft7Validator(schema).iter_errors(document), key=str)]


def tdms_table(path):
    """read_tdms of the file, then its one group 'lut' (raises Failure with the reader's reason)."""
    try:
        content = read_tdms.read_tdms(path)
    except read_tdms.TdmsError as error:
        raise Failure("read_tdms refuses %s: %s" % (os.path.basename(path), error)) from None
    require(list(content["groups"]) == ["lut"], "expected one group 'lut', found %r" % list(content["groups"]))
    return content, content["groups"]["lut"]


def read_duty_cycle(path):
    """dutycycle-gen's CSV: the comment lines' provenance and the columns as floats (valve kept)."""
    provenance = None
    header = None
    rows = []
    with open(path) as stream:
        for line in stream:
            line = line.rstrip("\n")
            if line.startswith("# provenance: "):
                provenance = json.loads(line[len("# provenance: "):])
                continue
            if line.startswith("#"):
                continue
            cells = line.split(",")
            if header is None:
                header = cells
                continue
            rows.append(cells)
    index = {name: i for i, name in enumerate(header)}
    return provenance, index, rows


INDEX_SOURCE = {"u_mm": ("u_m", 1000.0), "hub_angle_deg": ("gamma_R_deg", 1.0),
                "wheel_angle_deg": ("wheel_angle_deg", 1.0)}


def direction_samples(path, index_column="u_mm"):
    """Per direction (+1, -1): sorted (x, signed resisting force) of the duty cycle's rows.

    The resisting force is force_N while u_dot > 0 and -force_N while u_dot < 0 (share/doc/model.md
    section 7); rows with u_dot = 0 (the turning point) belong to neither direction."""
    _, index, rows = read_duty_cycle(path)
    source, scale = INDEX_SOURCE[index_column]
    samples = {+1: [], -1: []}
    for cells in rows:
        u_dot = float(cells[index["u_dot_m_per_s"]])
        if u_dot == 0:
            continue
        sign = 1 if u_dot > 0 else -1
        samples[sign].append((float(cells[index[source]]) * scale, sign * float(cells[index["force_N"]])))
    for sign in samples:
        samples[sign].sort()
    return samples


def interpolate(xs, ys, x):
    """Linear interpolation in sorted xs; outside, the end value (as Interpolate 1D Array)."""
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    i = bisect.bisect_right(xs, x) - 1
    i = min(i, len(xs) - 2)
    t = (x - xs[i]) / (xs[i + 1] - xs[i])
    return ys[i] + (ys[i + 1] - ys[i]) * t


def lookup(values, x0, dx, x):
    """LabVIEW's Interpolate 1D Array at the fractional index (x - x0)/dx; no extrapolation."""
    f = (x - x0) / dx
    if f <= 0:
        return values[0]
    if f >= len(values) - 1:
        return values[-1]
    i = min(int(math.floor(f)), len(values) - 2)
    return values[i] + (values[i + 1] - values[i]) * (f - i)


# ---------------------------------------------------------------------------------------------
# The fixture: duty cycles and tables made once

class Fixture:
    def __init__(self, tools):
        self.tools = tools
        work = tools.work
        self.dc = tools.dutycycle("fertile-loam", "fertile-loam")
        self.dc_one_way = tools.dutycycle("one-way", "fertile-loam", extra=())
        self.dc_limited = tools.dutycycle("clay-limited", "moist-heavy-clay", "t6-180",
                                          extra=("--sinkage", "0.3", "--return"))
        with open(tools.path("soils", "asphalt.json")) as stream:
            slippery = json.load(stream)
        slippery["friction_coefficient"] = 0.01
        self.slippery_soil = os.path.join(work, "asphalt-slippery.json")
        with open(self.slippery_soil, "w") as stream:
            json.dump(slippery, stream, indent=2)
        self.dc_passive = tools.dutycycle("asphalt-slippery", self.slippery_soil)
        self.calibration = write_calibration(work, "synthetic-calibration")
        self.tables = {}

    def table(self, key, dc, fmt, extra=()):
        """Writes `key`.fmt (and its sidecar) for duty cycle `dc` once; returns its directory."""
        name = (key, fmt)
        if name not in self.tables:
            directory = self.tools.fresh_dir("%s-%s" % (key, fmt))
            result = self.tools.lut(["--input", dc, "--format", fmt, "-o", "table." + fmt] + list(extra),
                                    cwd=directory)
            self.tables[name] = (directory, result)
        directory, result = self.tables[name]
        expect_ok(result)
        return os.path.join(directory, "table." + fmt), result


# ---------------------------------------------------------------------------------------------
# read_tdms.py on hand-built files (so that the reader is known to read what the format allows)

def _s(text):
    raw = text.encode("utf-8")
    return struct.pack("<I", len(raw)) + raw


def _prop(name, code, value):
    out = _s(name) + struct.pack("<I", code)
    if code == 0x20:
        return out + _s(value)
    if code == 0x44:
        return out + struct.pack("<Qq", value[1], value[0])
    if code in (0x08000C, 0x10000D):
        fmt = "<ff" if code == 0x08000C else "<dd"
        return out + struct.pack(fmt, value.real, value.imag)
    fmt = {1: "b", 2: "h", 3: "i", 4: "q", 5: "B", 6: "H", 7: "I", 8: "Q", 9: "f", 10: "d",
           0x19: "f", 0x1A: "d", 0x21: "B"}[code]
    return out + struct.pack("<" + fmt, value)


def _obj(path, index, properties=()):
    if index is None:
        out = _s(path) + struct.pack("<I", 0xFFFFFFFF)
    elif index == "same":
        out = _s(path) + struct.pack("<I", 0)
    elif index[0] == 0x20:
        out = _s(path) + struct.pack("<IIIQQ", 28, index[0], 1, index[1], index[2])
    else:
        out = _s(path) + struct.pack("<IIIQ", 20, index[0], 1, index[1])
    out += struct.pack("<I", len(properties))
    for prop in properties:
        out += _prop(*prop)
    return out


def _segment(toc, objects, raw, version=4713):
    meta = b"" if objects is None else struct.pack("<I", len(objects)) + b"".join(objects)
    lead = b"TDSm" + struct.pack("<IIQQ", toc, version, len(meta) + len(raw), len(meta))
    return lead + meta + raw


ALL_PROPERTIES = [("i8", 1, -8), ("i16", 2, -16), ("i32", 3, -32), ("i64", 4, -2 ** 40),
                  ("u8", 5, 8), ("u16", 6, 16), ("u32", 7, 2 ** 31), ("u64", 8, 2 ** 60),
                  ("sgl", 9, 0.5), ("dbl", 10, -1.25), ("sgl_unit", 0x19, 2.5), ("dbl_unit", 0x1A, 1e-300),
                  ("text", 0x20, "Grüße 'quoted'"), ("flag", 0x21, 1), ("when", 0x44, (3786825600, 2 ** 63)),
                  ("csgl", 0x08000C, complex(1.5, -2.0)), ("cdbl", 0x10000D, complex(0.1, 0.2))]


def synthetic_tdms():
    """Three segments: new list with root/group/3 channels; an appended channel with indexes
    0x00000000 and 0xFFFFFFFF; no metadata (previous list reused) with two chunks."""
    a, b, c, d = "/'g''s'/'a'", "/'g''s'/'b'", "/'g''s'/'c'", "/'g''s'/'d'"
    seg1 = _segment(0x0E, [_obj("/", None, ALL_PROPERTIES), _obj("/'g''s'", None, [("p", 3, 7)]),
                           _obj(a, (10, 3), [("unit_string", 0x20, "N")]), _obj(b, (3, 2)),
                           _obj(c, (0x20, 2, 4 * 2 + 5))],
                    struct.pack("<3d", 1.0, 2.0, 3.0) + struct.pack("<2i", -1, 2)
                    + struct.pack("<2I", 2, 5) + b"hiabc")
    # c is listed again with a new index; an unlisted object would keep its old one
    seg2 = _segment(0x0A, [_obj(a, "same", [("unit_string", 0x20, "kN")]), _obj(b, None),
                           _obj(c, (0x20, 2, 4 * 2 + 2)), _obj(d, (0x21, 1))],
                    struct.pack("<3d", 4.0, 5.0, 6.0) + struct.pack("<2I", 1, 2) + b"xy" + b"\x01")
    seg3 = _segment(0x08, None,
                    (struct.pack("<3d", 7.0, 8.0, 9.0) + struct.pack("<2I", 0, 2) + b"zz" + b"\x00") * 2,
                    version=4712)
    return seg1 + seg2 + seg3


def test_reader_synthetic(tools):
    data = synthetic_tdms()
    content = read_tdms.read_tdms(data)
    props = content["properties"]
    for name, code, value in ALL_PROPERTIES:
        got = props.get(name)
        if code == 0x21:
            value = True
        elif code == 0x44:
            value = read_tdms.Timestamp(*value)
        elif code in (9, 0x19, 0x08000C):
            got = got if got is None else (complex(got) if code == 0x08000C else float(got))
        require(got == value, "property %s (type 0x%X): %r, expected %r" % (name, code, got, value))
    group = content["groups"].get("g's")
    require(group is not None, "group with a doubled quote: %r" % list(content["groups"]))
    require(group["properties"] == {"p": 7}, "group properties %r" % group["properties"])
    channels = group["channels"]
    require(list(channels) == ["a", "b", "c", "d"], "channels %r" % list(channels))
    require(channels["a"]["values"] == [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 7.0, 8.0, 9.0],
            "a %r" % channels["a"]["values"])
    require(channels["a"]["properties"] == {"unit_string": "kN"}, "a's later property %r"
            % channels["a"]["properties"])
    require(channels["b"]["values"] == [-1, 2], "b %r" % channels["b"]["values"])
    require(channels["c"]["values"] == ["hi", "abc", "x", "y", "", "zz", "", "zz"], "c %r" % channels["c"]["values"])
    require(channels["d"]["values"] == [True, False, False], "d %r" % channels["d"]["values"])
    require([s["chunks"] for s in content["segments"]] == [1, 1, 2], "chunks %r" % content["segments"])


def test_reader_refusals(tools):
    good = synthetic_tdms()
    first = struct.unpack_from("<Q", good, 12)[0] + 28
    cases = {
        "trailing byte": (good + b"\x00", r"trailing"),
        "truncated": (good[:-1], r"past the end"),
        "truncated lead-in": (good[:20], r"trailing|lead-in"),
        "bad tag": (b"TDSh" + good[4:], r"tag"),
        "bad version": (good[:8] + struct.pack("<I", 4711) + good[12:], r"version"),
        "big-endian": (good[:4] + struct.pack("<I", 0x4E) + good[8:], r"big-endian"),
        "interleaved": (good[:4] + struct.pack("<I", 0x2E) + good[8:], r"interleaved"),
        "DAQmx": (good[:4] + struct.pack("<I", 0x8E) + good[8:], r"DAQmx"),
        "unclosed": (good[:12] + struct.pack("<Q", 2 ** 64 - 1) + good[20:], r"not close"),
        "raw-data offset off by one": (good[:20] + struct.pack("<Q", struct.unpack_from("<Q", good, 20)[0] - 1)
                                       + good[28:], r"metadata|raw"),
        "not whole chunks": (_segment(0x0E, [_obj("/", None), _obj("/'g'", None), _obj("/'g'/'x'", (10, 2))],
                                      b"\x00" * 24), r"chunk"),
        "no group object": (_segment(0x0E, [_obj("/", None), _obj("/'g'/'x'", (10, 1))], b"\x00" * 8), r"group"),
        "no root": (_segment(0x0E, [_obj("/'g'", None)], b""), r"root"),
        "same index without a previous one": (_segment(0x0E, [_obj("/", None), _obj("/'g'", None),
                                                              _obj("/'g'/'x'", "same")], b""), r"0x00000000|earlier"),
        "bad path": (_segment(0x0E, [_obj("/", None), _obj("/g", None)], b""), r"path"),
        "raw data without the flag": (_segment(0x06, [_obj("/", None), _obj("/'g'", None),
                                                      _obj("/'g'/'x'", (10, 1))], b"\x00" * 8), r"raw data"),
        "type changes": (good[:first] + _segment(0x0A, [_obj("/'g''s'/'a'", (9, 1))], b"\x00" * 4), r"type"),
    }
    for label, (data, pattern) in cases.items():
        try:
            read_tdms.read_tdms(data)
        except read_tdms.TdmsError as error:
            require(re.search(pattern, str(error), re.IGNORECASE),
                    "%s: refused, but the reason %r does not match /%s/" % (label, str(error), pattern))
        else:
            raise Failure("%s: accepted" % label)


# ---------------------------------------------------------------------------------------------
# tdms against tsv

EXPECTED_UNITS = (("_N", "N"), ("_bar", "bar"), ("_mm", "mm"), ("_deg", "deg"), ("_mA", "mA"),
                  ("_duty_percent", "%"))


def expected_unit(name):
    for suffix, unit in EXPECTED_UNITS:
        if name.endswith(suffix):
            return unit
    return None


def compare_tdms_with_tsv(fixture, key, dc, extra=()):
    tsv_path, _ = fixture.table(key, dc, "tsv", extra)
    tdms_path, _ = fixture.table(key, dc, "tdms", extra)
    tsv = parse_text_table(read_file(tsv_path), "\t")
    with open(tsv_path + ".json") as stream:
        sidecar = json.load(stream)
    content, group = tdms_table(tdms_path)
    channels = group["channels"]
    require(list(channels) == tsv.names, "channels %r, tsv header %r" % (list(channels), tsv.names))
    x0, dx, points = sidecar["index"]["x0"], sidecar["index"]["dx"], sidecar["index"]["points"]
    require(tsv.names[0] == sidecar["index"]["column"], "first column %s, sidecar index %s"
            % (tsv.names[0], sidecar["index"]["column"]))
    for name in tsv.names:
        channel = channels[name]
        values = channel["values"]
        require(channel["data_type"] == 10, "%s: data type %s, expected DBL"
                % (name, read_tdms.type_name(channel["data_type"])))
        require(len(values) == len(tsv) == points, "%s: %d values in tdms, %d rows in tsv, sidecar %d points"
                % (name, len(values), len(tsv), points))
        half = tsv.half_unit(name) if tsv.decimals[name] else 0.0
        for row, (got, printed) in enumerate(zip(values, tsv.columns[name])):
            require(math.isfinite(got) and abs(got - printed) <= half * (1 + 1e-9) + 1e-12 * abs(printed),
                    "%s row %d: tdms %r, tsv %r (allowed %g)" % (name, row + 1, got, printed, half))
        props = channel["properties"]
        require("unit_string" in props, "%s has no unit_string" % name)
        unit = expected_unit(name)
        if unit is not None:
            require(props["unit_string"] == unit, "%s: unit_string %r, expected %r" % (name, props["unit_string"], unit))
        types = channel["property_types"]
        require(types["unit_string"] == read_tdms.TYPE_STRING, "%s: unit_string is not a string" % name)
        if name != tsv.names[0]:
            require(props.get("wf_start_offset") == x0 and props.get("wf_increment") == dx,
                    "%s: wf_start_offset %r / wf_increment %r, sidecar x0 %r / dx %r"
                    % (name, props.get("wf_start_offset"), props.get("wf_increment"), x0, dx))
            require(types["wf_start_offset"] == 10 and types["wf_increment"] == 10,
                    "%s: wf_start_offset/wf_increment are %s/%s, LabVIEW's waveform properties are DBL"
                    % (name, read_tdms.type_name(types["wf_start_offset"]), read_tdms.type_name(types["wf_increment"])))
    raw = content["properties"].get("dutycycle_metadata")
    require(isinstance(raw, str), "no string file property dutycycle_metadata: %r" % sorted(content["properties"]))
    metadata = json.loads(raw)
    require(metadata.get("provenance") == sidecar["provenance"], "provenance differs from the sidecar's")
    for part in ("index", "grid", "bench", "summary", "command_unit"):
        require(metadata.get(part) == sidecar[part], "dutycycle_metadata %s %r, sidecar %r"
                % (part, metadata.get(part), sidecar[part]))


# ---------------------------------------------------------------------------------------------
# Determinism and layout

def write_twice(fixture, fmt, env=None):
    """The same table written into two fresh directories (the second with `env`)."""
    tools = fixture.tools
    runs = []
    for environment in (None, env):
        directory = tools.fresh_dir("determinism-%s" % fmt)
        result = expect_ok(tools.lut(["--input", fixture.dc, "--format", fmt, "-o", "table." + fmt],
                                     cwd=directory, env=environment))
        runs.append((directory, result))
    (first, first_result), (second, second_result) = runs
    names = sorted(os.listdir(first))
    expected = sorted(["table." + fmt] + (["table.%s.json" % fmt] if fmt in ("tsv", "csv") else []))
    require(names == expected, "-o table.%s created %r, expected %r" % (fmt, names, expected))
    require(sorted(os.listdir(second)) == names, "different files: %r vs %r" % (os.listdir(second), names))
    for name in names:
        require(read_file(os.path.join(first, name)) == read_file(os.path.join(second, name)),
                "%s differs between the runs" % name)
    require(first_result.stderr == second_result.stderr,
            "stderr differs: %r vs %r" % (first_result.err, second_result.err))
    return os.path.join(first, "table." + fmt)


def test_deterministic(fixture, fmt):
    path = write_twice(fixture, fmt)
    result = expect_ok(fixture.tools.lut(["--input", fixture.dc, "--format", fmt]))
    require(result.stdout == read_file(path), "stdout without -o differs from the -o file")


_german = []


def german_locale(tools):
    """de_DE.UTF-8's environment, installed or built once under the scratch directory (a failure
    with the install hint where neither works, never a skip)."""
    if not _german:
        try:
            _german.append(comma_locale(tools.fresh_dir("locale"))[0])
        except RuntimeError as e:
            raise Failure(str(e))
    return _german[0]


def test_deterministic_locale(fixture, fmt):
    write_twice(fixture, fmt, env=german_locale(fixture.tools))


def test_text_layout(fixture, fmt):
    separator = "\t" if fmt == "tsv" else ","
    for key, dc in (("default", fixture.dc), ("limited", fixture.dc_limited), ("passive", fixture.dc_passive)):
        path, _ = fixture.table(key, dc, fmt)
        table = parse_text_table(read_file(path), separator)
        require(table.names == ["u_mm"] + VALUE_COLUMNS, "%s header %r" % (key, table.names))
        for name in FLAG_COLUMNS:
            require(table.decimals[name] == 0, "%s: flags printed with decimals" % name)


def test_schemas(fixture):
    tools = fixture.tools
    lut_schema = load_schema(tools, "lut.schema.json")
    sidecar_schema = load_schema(tools, "lut-sidecar.schema.json")
    for key, dc in (("default", fixture.dc), ("limited", fixture.dc_limited), ("passive", fixture.dc_passive)):
        path, _ = fixture.table(key, dc, "json")
        with open(path) as stream:
            document = json.load(stream)
        errors = schema_errors(lut_schema, document)
        require(not errors, "%s json: %s" % (key, "; ".join(errors[:3])))
        require(document["$schema"] == "lut.schema.json", "$schema %r" % document["$schema"])
        require(list(document["columns"]) == ["u_mm"] + VALUE_COLUMNS, "columns %r" % list(document["columns"]))
        tsv_path, _ = fixture.table(key, dc, "tsv")
        tsv = parse_text_table(read_file(tsv_path), "\t")
        for name in tsv.names:
            half = tsv.half_unit(name) if tsv.decimals[name] else 0.0
            for got, printed in zip(document["columns"][name], tsv.columns[name]):
                require(abs(got - printed) <= half * (1 + 1e-9) + 1e-12 * abs(printed),
                        "json %s %r vs tsv %r" % (name, got, printed))
        for fmt in ("tsv", "csv"):
            table_path, _ = fixture.table(key, dc, fmt)
            with open(table_path + ".json") as stream:
                sidecar = json.load(stream)
            errors = schema_errors(sidecar_schema, sidecar)
            require(not errors, "%s %s sidecar: %s" % (key, fmt, "; ".join(errors[:3])))
            require(sidecar["table"] == {"file": "table." + fmt, "format": fmt,
                                         "sha256": sha256_hex(read_file(table_path))},
                    "%s sidecar table entry %r does not describe the file" % (fmt, sidecar["table"]))
            for part in ("index", "grid", "bench", "summary", "command_unit", "provenance"):
                require(sidecar[part] == document[part], "%s sidecar %s differs from the json table's" % (fmt, part))


def test_provenance(fixture):
    path, _ = fixture.table("default", fixture.dc, "tsv")
    with open(path + ".json") as stream:
        sidecar = json.load(stream)
    source, _, _ = read_duty_cycle(fixture.dc)
    inputs = sidecar["provenance"]["inputs"]
    by_role = {entry["role"]: entry for entry in inputs}
    for entry in source["inputs"]:
        require(by_role.get(entry["role"]) == entry, "input %s of the duty cycle missing or changed: %r"
                % (entry["role"], by_role.get(entry["role"])))
    duty = by_role.get("duty-cycle")
    require(duty is not None and duty["sha256"] == sha256_hex(read_file(fixture.dc)),
            "duty-cycle input %r is not the SHA-256 of the CSV read" % duty)
    require(sidecar["provenance"]["tool"] == TOOL, "provenance tool %r" % sidecar["provenance"]["tool"])
    result = expect_ok(fixture.tools.run(TOOL, ["--version"]))
    require(result.stdout.decode().split() == [TOOL, sidecar["provenance"]["version"]],
            "--version %r, provenance version %r" % (result.stdout, sidecar["provenance"]["version"]))


# ---------------------------------------------------------------------------------------------
# --check

def test_check_accepts(fixture):
    tools = fixture.tools
    calibration = fixture.calibration
    for key, dc, extra in (("default", fixture.dc, ()), ("limited", fixture.dc_limited, ()),
                           ("passive", fixture.dc_passive, ()),
                           ("calibrated", fixture.dc, ("--valve-calibration", calibration))):
        for fmt in ("tsv", "csv", "json", "tdms"):
            path, _ = fixture.table(key, dc, fmt, extra)
            result = tools.lut(["--check", path])
            require(result.code == 0 and result.stderr == b"",
                    "--check refuses the fresh %s %s table: %s" % (key, fmt, result.describe()))


class Corrupter:
    """A copy of the fresh tsv table with one change, and its sidecar (rehashed or not)."""

    def __init__(self, fixture):
        self.tools = fixture.tools
        path, _ = fixture.table("default", fixture.dc, "tsv")
        self.lines = read_file(path).decode().split("\n")[:-1]
        with open(path + ".json") as stream:
            self.sidecar = json.load(stream)
        self.area = self.sidecar["bench"]["load_cylinder_area_m2"]
        self.names = self.lines[0].split("\t")

    def set(self, lines, row, column, text):
        cells = lines[row].split("\t")
        cells[self.names.index(column)] = text
        lines[row] = "\t".join(cells)

    def check(self, label, lines, rehash=True, sidecar=True):
        directory = self.tools.fresh_dir("corrupt-" + label)
        name = label + ".tsv"
        data = ("\n".join(lines) + "\n").encode()
        with open(os.path.join(directory, name), "wb") as stream:
            stream.write(data)
        if sidecar:
            document = json.loads(json.dumps(self.sidecar))
            document["table"]["file"] = name
            if rehash:
                document["table"]["sha256"] = sha256_hex(data)
            with open(os.path.join(directory, name + ".json"), "w") as stream:
                json.dump(document, stream, indent=2)
        return self.tools.lut(["--check", name], cwd=directory), name


def test_check_rejects_tsv(fixture, label, pattern, change, rehash=True, sidecar=True):
    corrupter = Corrupter(fixture)
    lines = list(corrupter.lines)
    change(corrupter, lines)
    require(lines != corrupter.lines or not sidecar, "internal: nothing changed")
    result, name = corrupter.check(label, lines, rehash, sidecar)
    expect_error(result, 65, pattern, name)


def change_value(c, lines):
    cells = lines[5].split("\t")
    column = c.names.index("force_pos_N")
    cells[column] = "%.3f" % (float(cells[column]) + 0.001)
    lines[5] = "\t".join(cells)


def delete_row(c, lines):
    del lines[10]


def swap_rows(c, lines):
    lines[10], lines[11] = lines[11], lines[10]


def uneven_spacing(c, lines):
    x = float(lines[10].split("\t")[0])
    step = c.sidecar["index"]["dx"]
    c.set(lines, 10, "u_mm", "%.6f" % (x + 0.25 * step))  # still increasing, no longer even


def nan_value(c, lines):
    c.set(lines, 10, "force_neg_N", "nan")


def above_limit(c, lines):
    # force and set-point consistent with each other (215 bar), only the bench limit is broken
    c.set(lines, 10, "force_pos_N", "%.3f" % (215 * PA_PER_BAR * c.area))
    c.set(lines, 10, "p_A_bar", "215.0000")


def negative_force(c, lines):
    c.set(lines, 10, "force_pos_N", "-5.000")


def flag_two(c, lines):
    c.set(lines, 10, "passive_pos", "2")


def test_check_missing_sidecar(fixture):
    corrupter = Corrupter(fixture)
    result, name = corrupter.check("no-sidecar", list(corrupter.lines), sidecar=False)
    expect_error(result, 65, r"sidecar", name)


def test_check_truncated_tdms(fixture):
    path, _ = fixture.table("default", fixture.dc, "tdms")
    data = read_file(path)
    for cut in (len(data) - 1, len(data) - 8, 1000, 27):
        directory = fixture.tools.fresh_dir("truncated-tdms")
        name = "cut%d.tdms" % cut
        with open(os.path.join(directory, name), "wb") as stream:
            stream.write(data[:cut])
        expect_error(fixture.tools.lut(["--check", name], cwd=directory), 65,
                     r"truncat|length|size|short|end of", name)


def test_check_flipped_tdms(fixture):
    path, _ = fixture.table("default", fixture.dc, "tdms")
    data = read_file(path)
    content, group = tdms_table(path)
    segment = content["segments"][0]
    raw_start = segment["offset"] + read_tdms.LEAD_IN_SIZE + segment["raw_data_offset"]
    channel_paths = [p for p in segment["objects"] if p.count("/'") == 2]
    names = [read_tdms.parse_path(p)[1] for p in channel_paths]
    counts = [len(group["channels"][n]["values"]) for n in names]
    row = 7
    position = raw_start + 8 * (sum(counts[:names.index("p_A_bar")]) + row)
    original = struct.unpack_from("<d", data, position)[0]
    require(original == group["channels"]["p_A_bar"]["values"][row], "internal: wrong raw-data position")
    flipped = None  # the single-bit flip giving the smallest finite set-point above 210 bar
    for byte in range(8):
        for bit in range(8):
            candidate = bytearray(data)
            candidate[position + byte] ^= 1 << bit
            value = struct.unpack_from("<d", candidate, position)[0]
            if math.isfinite(value) and value > 210.0 and (flipped is None or value < flipped[3]):
                flipped = (candidate, byte, bit, value)
    require(flipped, "internal: no single-bit flip of %r gives a set-point above 210 bar" % original)
    candidate, byte, bit, value = flipped
    check = read_tdms.read_tdms(bytes(candidate))["groups"]["lut"]["channels"]["p_A_bar"]["values"][row]
    require(check == value, "internal: flip not where expected")
    directory = fixture.tools.fresh_dir("flipped-tdms")
    name = "flipped.tdms"
    with open(os.path.join(directory, name), "wb") as stream:
        stream.write(bytes(candidate))
    expect_error(fixture.tools.lut(["--check", name], cwd=directory), 65, r"limit|210", name)
    require(read_tdms.read_tdms(bytes(candidate)) is not None, "internal")  # still a well-formed file


def test_check_json_column_removed(fixture):
    path, _ = fixture.table("default", fixture.dc, "json")
    with open(path) as stream:
        document = json.load(stream)
    del document["columns"]["p_B_bar"]
    directory = fixture.tools.fresh_dir("json-column")
    with open(os.path.join(directory, "cut.json"), "w") as stream:
        json.dump(document, stream, indent=2)
    expect_error(fixture.tools.lut(["--check", "cut.json"], cwd=directory), 65, r"p_B_bar", "cut.json")


# ---------------------------------------------------------------------------------------------
# Limits

def full_table(fixture, key, dc, extra=()):
    """(tdms channels as full-precision lists, sidecar, stderr summary) of a table."""
    tsv_path, result = fixture.table(key, dc, "tsv", extra)
    tdms_path, _ = fixture.table(key, dc, "tdms", extra)
    _, group = tdms_table(tdms_path)
    with open(tsv_path + ".json") as stream:
        sidecar = json.load(stream)
    columns = {name: channel["values"] for name, channel in group["channels"].items()}
    return columns, sidecar, result


def test_pressure_limit(fixture):
    columns, sidecar, result = full_table(fixture, "limited", fixture.dc_limited)
    tsv_path, _ = fixture.table("limited", fixture.dc_limited, "tsv")
    tsv = parse_text_table(read_file(tsv_path), "\t")
    limit = sidecar["bench"]["pressure_limit_bar"]
    area = sidecar["bench"]["load_cylinder_area_m2"]
    require(limit == 210.0, "bench limit %r, expected 210 bar" % limit)
    counts = {}
    for force, pressure, flag in (("force_pos_N", "p_A_bar", "limited_A"), ("force_neg_N", "p_B_bar", "limited_B")):
        require(max(tsv.columns[pressure]) <= limit and max(columns[pressure]) <= limit,
                "%s exceeds %g bar: %r" % (pressure, limit, max(columns[pressure])))
        for row, (f, p, l) in enumerate(zip(columns[force], columns[pressure], columns[flag])):
            wanted = f / area / PA_PER_BAR
            if abs(wanted - limit) < 1e-6:
                continue  # on the limit itself either answer is right
            require(l == (1.0 if wanted > limit else 0.0),
                    "row %d: %s = %r N is %.4f bar, but %s = %r" % (row + 1, force, f, wanted, flag, l))
            expected_p = limit if wanted > limit else wanted
            require(abs(p - expected_p) <= 1e-6 * max(1.0, expected_p),
                    "row %d: %s = %r, expected %r" % (row + 1, pressure, p, expected_p))
        counts[flag] = int(sum(columns[flag]))
        require(counts[flag] > 0, "no %s flag: this duty cycle does exceed the limit" % flag)
    stderr = summary_counts(result)
    require(stderr[2:] == (counts["limited_A"], counts["limited_B"]),
            "stderr counts A %d B %d, table flags A %d B %d" % (stderr[2], stderr[3], counts["limited_A"], counts["limited_B"]))
    summary = sidecar["summary"]
    require((summary["pressure_limited_A"], summary["pressure_limited_B"]) == (counts["limited_A"], counts["limited_B"]),
            "sidecar summary %r" % summary)


def test_passive_limit(fixture):
    columns, sidecar, result = full_table(fixture, "passive", fixture.dc_passive)
    samples = direction_samples(fixture.dc_passive)
    x0, dx = sidecar["index"]["x0"], sidecar["index"]["dx"]
    counts = {}
    for sign, force, pressure, flag in ((+1, "force_pos_N", "p_A_bar", "passive_pos"),
                                        (-1, "force_neg_N", "p_B_bar", "passive_neg")):
        xs = [x for x, _ in samples[sign]]
        ys = [y for _, y in samples[sign]]
        checked = 0
        for row, (f, p, l) in enumerate(zip(columns[force], columns[pressure], columns[flag])):
            x = columns["u_mm"][row]
            require(abs(x - (x0 + row * dx)) <= 1e-6 * max(1.0, abs(x)), "row %d: u_mm %r is not x0 + k dx" % (row + 1, x))
            would = interpolate(xs, ys, x)
            if l == 1.0:
                require(f == 0.0 and p == 0.0, "row %d: %s flagged but force %r, set-point %r" % (row + 1, flag, f, p))
            else:
                require(l == 0.0, "row %d: %s = %r" % (row + 1, flag, l))
                require(f >= 0.0, "row %d: %s = %r" % (row + 1, force, f))
            if abs(would) > 1.0:  # clearly one side of zero (1 N: the default tolerance)
                require(l == (1.0 if would < 0 else 0.0), "row %d: the duty cycle's resisting force at %s = %.6f is "
                        "%.3f N, but %s = %r" % (row + 1, "u_mm", x, would, flag, l))
                checked += 1
        counts[flag] = int(sum(columns[flag]))
        require(counts[flag] > 0, "no %s point: this duty cycle does ask for assistance" % flag)
        require(checked >= 10, "internal: only %d points clearly away from zero" % checked)
    stderr = summary_counts(result)
    require(stderr[:2] == (counts["passive_pos"], counts["passive_neg"]),
            "stderr counts +u %d -u %d, table flags %d %d" % (stderr[0], stderr[1], counts["passive_pos"], counts["passive_neg"]))
    summary = sidecar["summary"]
    require((summary["passive_limited_pos"], summary["passive_limited_neg"]) == (counts["passive_pos"], counts["passive_neg"]),
            "sidecar summary %r" % summary)


# ---------------------------------------------------------------------------------------------
# Grids

def run_table(fixture, args, dc=None, label="grid"):
    """A tsv table with sidecar in a fresh directory: (Table, sidecar, result)."""
    tools = fixture.tools
    directory = tools.fresh_dir(label)
    result = expect_ok(tools.lut(["--input", dc or fixture.dc, "-o", "t.tsv"] + list(args), cwd=directory))
    table = parse_text_table(read_file(os.path.join(directory, "t.tsv")), "\t")
    with open(os.path.join(directory, "t.tsv.json")) as stream:
        sidecar = json.load(stream)
    return table, sidecar, result


def coverage(samples):
    """The index range both directions cover."""
    return (max(samples[+1][0][0], samples[-1][0][0]), min(samples[+1][-1][0], samples[-1][-1][0]))


def test_points(fixture):
    samples = direction_samples(fixture.dc)
    low, high = coverage(samples)
    for n in (2, 5, 37, 400):
        table, sidecar, _ = run_table(fixture, ["--points", str(n)])
        require(len(table) == n, "--points %d gave %d rows" % (n, len(table)))
        index = sidecar["index"]
        require(index["points"] == n and sidecar["summary"]["points"] == n and sidecar["grid"]["rule"] == "points",
                "--points %d: sidecar index %r grid %r" % (n, index, sidecar["grid"]))
        require(abs(index["x0"] - low) < 1e-6 and abs(index["x0"] + (n - 1) * index["dx"] - high) < 1e-6,
                "--points %d: grid [%r, %r], duty cycle covers [%r, %r]"
                % (n, index["x0"], index["x0"] + (n - 1) * index["dx"], low, high))
        for k, x in enumerate(table.columns["u_mm"]):
            require(abs(x - (index["x0"] + k * index["dx"])) <= table.half_unit("u_mm") * 1.000001,
                    "--points %d row %d: u_mm %r is not x0 + k*dx" % (n, k + 1, x))


def reproduction_error(table_columns, sidecar, samples, index_column):
    x0, dx = sidecar["index"]["x0"], sidecar["index"]["dx"]
    worst = (0.0, None)
    for sign, column in ((+1, "force_pos_N"), (-1, "force_neg_N")):
        values = table_columns[column]
        for x, resisting in samples[sign]:
            error = abs(lookup(values, x0, dx, x) - max(resisting, 0.0))
            if error > worst[0]:
                worst = (error, "%s = %r moving %su" % (index_column, x, "+" if sign > 0 else "-"))
    return worst


def test_tolerance(fixture, index_kind, index_column, tolerances):
    samples = direction_samples(fixture.dc, index_column)
    previous = None
    for tolerance in tolerances:
        extra = ["--index", index_kind, "--tolerance-N", repr(tolerance)]
        table, sidecar, result = run_table(fixture, extra, label="tolerance")
        grid = sidecar["grid"]
        require(grid["rule"] == "tolerance" and grid["tolerance_N"] == tolerance, "grid %r" % grid)
        require(grid["max_error_N"] <= tolerance, "T %g: reported max_error_N %r" % (tolerance, grid["max_error_N"]))
        rounding = table.half_unit("force_pos_N")
        error, where = reproduction_error(table.columns, sidecar, samples, index_column)
        require(error <= tolerance + rounding * 1.000001 + 1e-9,
                "T %g: the printed table misses a duty-cycle sample by %.6f N at %s" % (tolerance, error, where))
        # the same with the full-precision tdms values: this is the error the tool must report
        directory = fixture.tools.fresh_dir("tolerance-tdms")
        expect_ok(fixture.tools.lut(["--input", fixture.dc, "--format", "tdms", "-o", "t.tdms"] + extra, cwd=directory))
        _, group = tdms_table(os.path.join(directory, "t.tdms"))
        exact, where = reproduction_error({k: c["values"] for k, c in group["channels"].items()}, sidecar,
                                          samples, index_column)
        require(exact <= tolerance and abs(exact - grid["max_error_N"]) <= 1e-6 * max(1.0, exact),
                "T %g: the table's error is %.9f N at %s, the sidecar reports %r"
                % (tolerance, exact, where, grid["max_error_N"]))
        points = sidecar["index"]["points"]
        if previous is not None:
            require(points >= previous[1], "T %g gives %d points, the larger T %g gave %d"
                    % (tolerance, points, previous[0], previous[1]))
        previous = (tolerance, points)
        # smallest: one point fewer misses the tolerance
        fewer = expect_ok(fixture.tools.lut(["--input", fixture.dc, "--index", index_kind, "--points", str(points - 1)],
                                            cwd=directory))
        require(re.search(r"max error ([0-9.]+) N", fewer.err) and
                float(re.search(r"max error ([0-9.]+) N", fewer.err).group(1)) > tolerance * (1 - 1e-3),
                "T %g: %d points, but --points %d already reaches it: %r" % (tolerance, points, points - 1, fewer.err))
        require(summary_counts(result) == (0, 0, 0, 0), "unexpected flags: %r" % result.err)


def test_coverage(fixture):
    samples = direction_samples(fixture.dc)
    low, high = coverage(samples)
    tools = fixture.tools
    for args in (["--from", repr(low - 1.0)], ["--to", repr(high + 0.5)], ["--from", "-100", "--to", "100"],
                 ["--from", repr(high + 1), "--to", repr(high + 2)]):
        directory = tools.fresh_dir("coverage")
        result = tools.lut(["--input", fixture.dc, "-o", "t.tsv"] + args, cwd=directory)
        expect_error(result, 65, r"not covered")
        require(os.listdir(directory) == [], "left behind: %r" % os.listdir(directory))
    table, sidecar, _ = run_table(fixture, ["--from", "-50", "--to", "50", "--points", "5"])
    require(table.columns["u_mm"] == [-50.0, -25.0, 0.0, 25.0, 50.0] and sidecar["index"]["x0"] == -50.0
            and sidecar["index"]["dx"] == 25.0, "--from -50 --to 50 --points 5: %r" % table.columns["u_mm"])


def test_constant_pressure(fixture):
    tools = fixture.tools
    directory = tools.fresh_dir("constant")
    result = expect_ok(tools.lut(["--constant-pressure", "50", "-o", "t.tsv"], cwd=directory))
    table = parse_text_table(read_file(os.path.join(directory, "t.tsv")), "\t")
    with open(os.path.join(directory, "t.tsv.json")) as stream:
        sidecar = json.load(stream)
    with open(tools.bench()) as stream:
        bench = json.load(stream)
    area = sidecar["bench"]["load_cylinder_area_m2"]
    bore, rod = bench["load_cylinder"]["bore_m"], bench["load_cylinder"]["rod_m"]
    require(abs(area - math.pi / 4 * (bore ** 2 - rod ** 2)) < 1e-12, "annulus area %r" % area)
    half_stroke = bench["steering_cylinder"]["stroke_m"] * 1000 / 2
    require(abs(table.columns["u_mm"][0] + half_stroke) < 1e-6 and abs(table.columns["u_mm"][-1] - half_stroke) < 1e-6,
            "not the whole stroke: %r .. %r" % (table.columns["u_mm"][0], table.columns["u_mm"][-1]))
    for name in ("p_A_bar", "p_B_bar"):
        require(set(table.columns[name]) == {50.0}, "%s %r" % (name, sorted(set(table.columns[name]))))
    for name in ("force_pos_N", "force_neg_N"):
        require(all(abs(f - 50 * PA_PER_BAR * area) <= table.half_unit(name) * 1.000001 for f in table.columns[name]),
                "%s %r, expected %.3f" % (name, table.columns[name][:3], 50 * PA_PER_BAR * area))
    for name in FLAG_COLUMNS:
        require(set(table.columns[name]) == {0.0}, "%s set" % name)
    require(sidecar["grid"]["rule"] == "constant-pressure", "grid %r" % sidecar["grid"])
    require(summary_counts(result) == (0, 0, 0, 0), "flags: %r" % result.err)
    expect_ok(tools.lut(["--check", "t.tsv"], cwd=directory))
    directory = tools.fresh_dir("constant-300")
    expect_error(tools.lut(["--constant-pressure", "300", "-o", "t.tsv"], cwd=directory), 64, r"limit|210")
    require(os.listdir(directory) == [], "left behind: %r" % os.listdir(directory))


# ---------------------------------------------------------------------------------------------
# Valve calibration (an obviously synthetic curve, written in the temporary directory only)

SYNTHETIC_A = [(100.0, 0.0), (250.0, 6.0e6), (400.0, 1.5e7), (700.0, 2.4e7)]
SYNTHETIC_B = [(50.0, 0.0), (350.0, 1.0e7), (650.0, 2.2e7)]


def write_calibration(directory, name, a=SYNTHETIC_A, b=SYNTHETIC_B):
    def branch(points):
        return [{"command": c, "pressure_Pa": p} for c, p in points]
    document = {"$schema": "valve-calibration.schema.json", "id": "synthetic-test-curve",
                "source": "SYNTHETIC: invented by tests/tables/test_lut_export.py, not a measurement of any valve",
                "notes": "test data only; never load this onto the bench",
                "command_unit": "mA",
                "A": {"serial": "TEST-A", "rising": branch(a), "falling": branch(a)},
                "B": {"serial": "TEST-B", "rising": branch(b), "falling": branch(b)}}
    path = os.path.join(directory, name + ".json")
    with open(path, "w") as stream:
        json.dump(document, stream, indent=2)
    return path


def invert(points, pressure_Pa):
    pressures = [p for _, p in points]
    commands = [c for c, _ in points]
    return interpolate(pressures, commands, pressure_Pa)


def test_valve_calibration(fixture):
    tools = fixture.tools
    calibration = fixture.calibration
    with open(calibration) as stream:
        errors = schema_errors(load_schema(tools, "valve-calibration.schema.json"), json.load(stream))
    require(not errors, "the test's own calibration is invalid: %s" % errors)
    extra = ("--valve-calibration", calibration)
    columns, sidecar, result = full_table(fixture, "calibrated", fixture.dc, extra)
    tsv_path, _ = fixture.table("calibrated", fixture.dc, "tsv", extra)
    tsv = parse_text_table(read_file(tsv_path), "\t")
    for name in ("cmd_A_mA", "cmd_B_mA"):
        require(name in tsv.names and name in columns, "no %s column: %r" % (name, tsv.names))
    require(sidecar["command_unit"] == "mA", "command_unit %r" % sidecar["command_unit"])
    for pressure, command, curve in (("p_A_bar", "cmd_A_mA", SYNTHETIC_A), ("p_B_bar", "cmd_B_mA", SYNTHETIC_B)):
        for row, (p, c) in enumerate(zip(columns[pressure], columns[command])):
            wanted = invert(curve, p * PA_PER_BAR)
            require(abs(c - wanted) <= 1e-6 * max(1.0, wanted),
                    "row %d: %s = %r bar gives %s = %r, the curve inverts to %r" % (row + 1, pressure, p, command, c, wanted))
            require(abs(tsv.columns[command][row] - wanted) <= tsv.half_unit(command) * 1.000001 + 1e-9,
                    "row %d: tsv %s = %r, expected %r" % (row + 1, command, tsv.columns[command][row], wanted))
    roles = {entry["role"]: entry for entry in sidecar["provenance"]["inputs"]}
    require(roles.get("valve-calibration", {}).get("sha256") == sha256_hex(read_file(calibration)),
            "the calibration is not in the provenance: %r" % roles.get("valve-calibration"))
    compare_tdms_with_tsv(fixture, "calibrated", fixture.dc, extra)


def test_calibration_errors(fixture):
    tools = fixture.tools
    bent = list(SYNTHETIC_A)
    bent[2] = (400.0, 5.0e6)  # pressure falls while the command rises
    cases = (("non-monotonic", write_calibration(tools.work, "bent", a=bent), r"increas|monoton|invertible"),
             ("range too low", write_calibration(tools.work, "low", b=[(50.0, 0.0), (350.0, 2.0e6)]),
              r"calibrated range|above"))
    for label, path, pattern in cases:
        directory = tools.fresh_dir("calibration-" + label)
        result = tools.lut(["--input", fixture.dc, "--valve-calibration", path, "-o", "t.tsv"], cwd=directory)
        expect_error(result, 65, pattern)
        require(os.listdir(directory) == [], "%s: left behind %r" % (label, os.listdir(directory)))


# ---------------------------------------------------------------------------------------------
# Bad input

def test_bad_input(fixture, label, make, code, pattern):
    tools = fixture.tools
    directory = tools.fresh_dir("bad-" + label.replace(" ", "-")[:30])
    made = make(fixture, directory)
    args, stdin = made[:2]
    result = tools.lut(args, cwd=directory, stdin=stdin)
    line = expect_error(result, code, pattern)
    for also in made[2:]:
        require(re.search(also, line), "reason does not match /%s/: %r" % (also, line))
    require(sorted(os.listdir(directory)) == sorted(getattr(make, "keep", lambda d: [])(directory)),
            "left behind: %r" % os.listdir(directory))


def bad(args_function, keep=None):
    if keep:
        args_function.keep = keep
    return args_function


def with_bad_row(fixture, directory):
    lines = read_file(fixture.dc).decode().split("\n")
    header = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    names = lines[header].split(",")
    row = header + 100
    cells = lines[row].split(",")
    cells[names.index("force_N")] = "12.5x"
    lines[row] = ",".join(cells)
    with open(os.path.join(directory, "bad.csv"), "w") as stream:
        stream.write("\n".join(lines))
    return ["--input", "bad.csv"], b"", r"bad\.csv:%d:" % (row + 1)  # the message names the line



def soil_sinkage_csv(fixture, directory):
    result = fixture.tools.run("soil-sinkage", ["--soil", fixture.tools.path("soils", "fertile-loam.json"),
                                                "--tractor", fixture.tools.path("tractors", "t4-75-4rm.json"),
                                                "--format", "csv"])
    require(result.code == 0, "soil-sinkage failed: %s" % result.describe())
    with open(os.path.join(directory, "sinkage.csv"), "wb") as stream:
        stream.write(result.stdout)
    return ["--input", "sinkage.csv"], b""


def sidecar_is_directory(fixture, directory):
    os.mkdir(os.path.join(directory, "t.tsv.json"))
    return ["--input", fixture.dc, "-o", "t.tsv"], b""


def other_bench(fixture, directory):
    with open(fixture.tools.bench()) as stream:
        bench = json.load(stream)
    bench["name"] = bench["name"] + " (a test copy with another name)"
    with open(os.path.join(directory, "other-bench.json"), "w") as stream:
        json.dump(bench, stream, indent=2)
    return ["--input", fixture.dc, "--bench", "other-bench.json"], b""


BAD_INPUTS = [
    ("empty stdin", bad(lambda f, d: ([], b"")), 65, r"empty"),
    ("soil-sinkage CSV", bad(soil_sinkage_csv, lambda d: ["sinkage.csv"]), 65, r"duty cycle|u_m|column"),
    ("one direction only", bad(lambda f, d: (["--input", f.dc_one_way], b"")), 65, r"direction|both|-u"),
    ("non-number in a row", bad(with_bad_row, lambda d: ["bad.csv"]), 65, r"bad\.csv:\d+.*force_N.*12\.5x"),
    ("--points 1", bad(lambda f, d: (["--input", f.dc, "--points", "1"], b"")), 64, r"--points"),
    ("--points 2.5", bad(lambda f, d: (["--input", f.dc, "--points", "2.5"], b"")), 64, r"--points"),
    ("--tolerance-N 0", bad(lambda f, d: (["--input", f.dc, "--tolerance-N", "0"], b"")), 64, r"--tolerance-N"),
    # No grid reaches 1 nN (interpolating 1 kHz samples leaves about 1e-5 N even at 100000 points):
    # refused at once, with the finest grid's error, not after a scan whose cost grows with the
    # square of the points (the run's 20 s timeout fails the old scan).
    ("--tolerance-N no grid reaches", bad(lambda f, d: (["--input", f.dc, "--tolerance-N", "1e-9"], b"")), 65,
     r"no even grid of 2, 4, 8, \.\.\. or 100000 points .* within 1e-09 N \(the finest is [0-9.e+-]+ N off at u_mm = "),
    ("--points with --tolerance-N", bad(lambda f, d: (["--input", f.dc, "--points", "5", "--tolerance-N", "1"], b"")),
     64, r"--points.*--tolerance-N|--tolerance-N.*--points"),
    ("unknown --format", bad(lambda f, d: (["--input", f.dc, "--format", "xlsx"], b"")), 64, r"format"),
    ("-o into a missing directory", bad(lambda f, d: (["--input", f.dc, "-o", "missing/t.tsv"], b"")), 73,
     r"missing/t\.tsv"),
    ("-o tdms into a missing directory", bad(lambda f, d: (["--input", f.dc, "--format", "tdms", "-o", "missing/t.tdms"], b"")),
     73, r"missing/t\.tdms"),
    ("sidecar path is a directory", bad(sidecar_is_directory, lambda d: ["t.tsv.json"]),
     73, r"t\.tsv\.json"),
    ("duty cycle from another bench", bad(other_bench, lambda d: ["other-bench.json"]), 65, r"bench"),
    ("unreadable input", bad(lambda f, d: (["--input", "no-such.csv"], b"")), 66, r"no-such\.csv"),
]


def test_failed_run_keeps_old_table(fixture):
    tools = fixture.tools
    directory = tools.fresh_dir("keep-old")
    expect_ok(tools.lut(["--input", fixture.dc, "-o", "t.tsv"], cwd=directory))
    before = {name: read_file(os.path.join(directory, name)) for name in os.listdir(directory)}
    expect_error(tools.lut(["--input", fixture.dc_one_way, "-o", "t.tsv"], cwd=directory), 65, r"direction|both")
    after = {name: read_file(os.path.join(directory, name)) for name in os.listdir(directory)}
    require(before == after, "a failed run changed the directory: %r -> %r" % (sorted(before), sorted(after)))


# ---------------------------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--keep", action="store_true", help="keep the temporary directory")
    options = parser.parse_args()
    for tool in ("dutycycle-gen", TOOL, "soil-sinkage"):
        if not os.access(os.path.join(options.bin_dir, tool), os.X_OK):
            print("FAIL setup: %s not found in %s" % (tool, options.bin_dir))
            print("0 passed, 1 failed")
            return 1
    work = tempfile.mkdtemp(prefix="lut-export-test-")
    suite = Suite()
    try:
        tools = Tools(options.bin_dir, options.source_dir, work)
        try:
            fixture = Fixture(tools)
        except Exception as error:
            print("FAIL setup: %s" % error)
            print("0 passed, 1 failed")
            return 1
        run = suite.run
        run("read_tdms reads segments, chunks, 0x00000000/0xFFFFFFFF indexes, all property types",
            test_reader_synthetic, tools)
        run("read_tdms refuses inconsistent and unsupported files", test_reader_refusals, tools)
        for key, dc, extra in (("default", fixture.dc, ()), ("limited", fixture.dc_limited, ()),
                               ("passive", fixture.dc_passive, ()),
                               ("hub-angle", fixture.dc, ("--index", "hub-angle")),
                               ("points-7", fixture.dc, ("--points", "7"))):
            run("tdms read back equals the tsv (%s)" % key, compare_tdms_with_tsv, fixture, key, dc, extra)
        for fmt in ("tsv", "csv", "json", "tdms"):
            run("%s: table (and sidecar) byte-identical run to run, and on stdout" % fmt,
                test_deterministic, fixture, fmt)
            run("%s: table (and sidecar) byte-identical under LC_ALL=de_DE.UTF-8" % fmt,
                test_deterministic_locale, fixture, fmt)
        run("tsv layout: one header line, tabs, '.' decimals, nothing else", test_text_layout, fixture, "tsv")
        run("csv layout: one header line, commas, '.' decimals, nothing else", test_text_layout, fixture, "csv")
        run("json table and sidecars validate against their schemas and agree", test_schemas, fixture)
        run("provenance carries the duty cycle's inputs and its SHA-256", test_provenance, fixture)
        run("--check accepts every fresh table (tsv, csv, json, tdms)", test_check_accepts, fixture)
        corruptions = [
            ("a changed value (sidecar hash mismatch)", "changed", r"sha-?256|hash", change_value, False),
            ("a deleted row", "deleted-row", r"rows?|points", delete_row, True),
            ("a swapped pair of rows (index not increasing)", "swapped", r"increas|order|sorted|descend|monoton",
             swap_rows, True),
            ("uneven spacing (rehashed sidecar)", "uneven", r"even|spac", uneven_spacing, True),
            ("a NaN", "nan", r"nan|finite|not a number", nan_value, True),
            ("a set-point above the bench limit", "over-limit", r"limit|210", above_limit, True),
            ("a negative force", "negative-force", r"force_pos_N.*(>= ?0|negative)", negative_force, True),
            ("a flag of 2", "flag-2", r"passive_pos.*(flag|0 or 1)", flag_two, True),
        ]
        for title, label, pattern, change, rehash in corruptions:
            run("--check rejects " + title, test_check_rejects_tsv, fixture, label, pattern, change, rehash)
        run("--check rejects a tsv without its sidecar", test_check_missing_sidecar, fixture)
        run("--check rejects a truncated tdms", test_check_truncated_tdms, fixture)
        run("--check rejects a tdms with a flipped byte above the limit", test_check_flipped_tdms, fixture)
        run("--check rejects a json with a column removed", test_check_json_column_removed, fixture)
        run("bench limit: set-points clamped at 210 bar, flagged exactly, counted", test_pressure_limit, fixture)
        run("passive limiting: flagged where the force would be negative, force 0 there", test_passive_limit, fixture)
        run("--points N gives N rows over the covered range", test_points, fixture)
        run("--tolerance-N: reported error <= T, own interpolation reproduces the duty cycle (u)",
            test_tolerance, fixture, "u", "u_mm", (10.0, 1.0, 0.25))
        run("--tolerance-N: the same with --index hub-angle", test_tolerance, fixture, "hub-angle", "hub_angle_deg",
            (5.0, 1.0))
        run("--from/--to beyond the duty cycle: exit 65, not covered, never extrapolated", test_coverage, fixture)
        run("--constant-pressure 50: flat table; 300: exit 64", test_constant_pressure, fixture)
        run("--valve-calibration adds commands that invert the curve", test_valve_calibration, fixture)
        run("--valve-calibration: non-monotonic curve and set-point above its range: exit 65",
            test_calibration_errors, fixture)
        for label, make, code, pattern in BAD_INPUTS:
            run("bad input: %s (exit %d)" % (label, code), test_bad_input, fixture, label, make, code, pattern)
        run("a failed -o run leaves the previous table and sidecar untouched", test_failed_run_keeps_old_table, fixture)
    finally:
        if options.keep:
            print("# kept %s" % work)
        else:
            shutil.rmtree(work, ignore_errors=True)
    print("%d passed, %d failed" % (suite.passed, suite.failed))
    return 1 if suite.failed else 0


if __name__ == "__main__":
    sys.exit(main())
