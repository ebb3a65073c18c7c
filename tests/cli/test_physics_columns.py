#!/usr/bin/python3
"""Every physics column of every tool, value-checked through the real executables.

Usage: test_physics_columns.py --bin-dir DIR --source-dir SRC [--only PREFIX]

Runs soil-sinkage, axle-kin, dutycycle-gen and lut-export (DIR) on the catalogs of SRC and
compares what they print, column by column and row by row, with the independent reference in
tests/reference/ (Python: mpmath quadrature and root finding for the contact, scipy's brentq for
the linkage; it reads the catalog JSON itself). A swapped, mis-scaled or mis-signed column fails.

Tolerances. A printed number x with D decimals stands for the tool's value within half a unit of
its last decimal, so every comparison allows

    |x - reference| <= 0.5 * 10^-D  +  rel * scale  (+ a documented extra for derived inputs)

where scale is the magnitude the value's numerical error is proportional to (for a hub torque,
the sum of the magnitudes of its terms, not their possibly cancelling sum) and rel is the
numerical accuracy of the stage that computed it (the reference's own error is below 1e-13
relative everywhere; test_reference.py shows it):

  REL_CONTACT    1e-10  model.md section 8: the stated accuracy of theta_s and every torque term
  REL_GEOMETRY   4e-10  quantities derived from theta_s: zs = r(1 - cos theta_s) doubles the
                        relative error of a small angle, and it enters d, C and the peak
                        pressure (1 - cos theta_s)^n from there: 4 x REL_CONTACT
  REL_KINEMATICS 1e-12  the tool's closed-form inverse and the reference's root of Eq. 3.4 are
                        both double precision: a few ulp, amplified near the stops by acos
  REL_MULTIBODY  1e-9   the multibody Newton-Raphson stops at 1e-9 (README "Multibody check")
  REL_INPUT      1e-15  a value that passes through unchanged or with one multiplication

JSON numbers are printed with 17 significant digits (round trip), so their half unit is 0.

Prints "ok NAME" or "FAIL NAME: reason" per check and "N passed, M failed"; exits 1 if anything
failed. About 6 s of CPU (most of it mpmath: some 35 contacts at 30 digits).
"""
import argparse
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "reference"))
import catalogs  # noqa: E402
import dutycycle  # noqa: E402
import kinematics  # noqa: E402
import tables  # noqa: E402
import terramechanics  # noqa: E402
from model import Reference  # noqa: E402

REL_CONTACT = 1e-10
REL_GEOMETRY = 4e-10
REL_KINEMATICS = 1e-12
REL_MULTIBODY = 1e-9
REL_INPUT = 1e-15
DEG = 180.0 / math.pi


class Failure(Exception):
    pass


def half_unit(text):
    """Half a unit of the last printed decimal of a fixed-point number ("0.125" -> 0.0005)."""
    text = text.strip()
    if "e" in text or "E" in text:
        raise Failure("%r is not fixed-point" % text)
    return 0.5 * 10.0 ** -(len(text) - text.index(".") - 1) if "." in text else 0.5


class Mismatches:
    """Collects every comparison of one check; raises one Failure listing the first few misses."""

    def __init__(self, what):
        self.what, self.misses, self.compared = what, [], 0

    def number(self, where, printed, reference, scale=None, rel=0.0, extra=0.0):
        """printed: the tool's text (fixed decimals) or a JSON float (17 digits: half unit 0)."""
        self.compared += 1
        if isinstance(printed, str):
            value, tol = float(printed), half_unit(printed)
        else:
            value, tol = float(printed), 0.0
        scale = abs(reference) if scale is None else scale
        tol += rel * scale + extra
        if not (math.isfinite(value) and abs(value - reference) <= tol):
            self.misses.append("%s: %s, reference %.17g (|diff| %.3g > tol %.3g)"
                               % (where, printed, reference, abs(value - reference), tol))

    def equal(self, where, got, expected):
        self.compared += 1
        if got != expected or type(got) is not type(expected):
            self.misses.append("%s: %r, expected %r" % (where, got, expected))

    def done(self):
        if not self.compared:
            raise Failure("%s: nothing was compared" % self.what)
        if self.misses:
            raise Failure("%s: %d of %d comparisons off: %s" % (
                self.what, len(self.misses), self.compared, "; ".join(self.misses[:6])))


# ---------------------------------------------------------------------------------------------
# Running the tools

class Tools:
    def __init__(self, bin_dir, source_dir, work):
        self.bin_dir, self.src, self.work = os.path.abspath(bin_dir), os.path.abspath(source_dir), work
        env = {k: v for k, v in os.environ.items()
               if not (k in ("LANG", "LANGUAGE") or k.startswith("LC_") or k.startswith("DUTYCYCLE_"))}
        env["LC_ALL"] = "C"
        env["DUTYCYCLE_DATA_DIR"] = self.src
        self.env = env

    def run(self, tool, args, stdin="", note=None, want_stderr=False):
        """stdout of a successful run; stderr must be empty (or contain the expected note)."""
        command = [os.path.join(self.bin_dir, tool)] + [str(a) for a in args]
        proc = subprocess.run(command, input=stdin.encode(), capture_output=True, env=self.env,
                              cwd=self.work, timeout=60)
        err = proc.stderr.decode("utf-8", "replace")
        if proc.returncode != 0 or (note is None and err) or (note is not None and note not in err):
            raise Failure("`%s %s` exit %d, stderr %r" % (tool, " ".join(command[1:]), proc.returncode, err[:300]))
        return (proc.stdout.decode(), err) if want_stderr else proc.stdout.decode()

    def file(self, name, text):
        path = os.path.join(self.work, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def catalog_variant(self, name, source, replacements):
        """A catalog file edited by text replacement (each old text must occur)."""
        with open(os.path.join(self.src, source), encoding="utf-8") as f:
            text = f.read()
        for old, new in replacements:
            if old not in text:
                raise Failure("%s: %r not found (the catalog changed?)" % (source, old))
            text = text.replace(old, new)
        return self.file(name, text)


def csv_table(text, comment="#"):
    """(header, rows of fields) of a CSV without its leading comment lines."""
    lines = [line for line in text.splitlines() if line and not line.startswith(comment)]
    return lines[0].split(","), [line.split(",") for line in lines[1:]]


def by_name(header, fields):
    if len(fields) != len(header):
        raise Failure("a row has %d fields for %d columns" % (len(fields), len(header)))
    return dict(zip(header, fields))


# ---------------------------------------------------------------------------------------------
# soil-sinkage

def numbers_in(document, pointer=""):
    """Every number in a JSON document, by pointer (booleans are not numbers)."""
    if isinstance(document, dict):
        for key, value in document.items():
            yield from numbers_in(value, pointer + "/" + key)
    elif isinstance(document, list):
        for i, value in enumerate(document):
            yield from numbers_in(value, "%s/%d" % (pointer, i))
    elif isinstance(document, (int, float)) and not isinstance(document, bool):
        yield pointer, document


CONTACT_CSV_COLUMNS = ["wheel_load_N", "theta_s_rad", "sinkage_m", "contact_length_m", "minimal_imprint",
                       "pressure_coefficient_Pa", "kingpin_ground_offset_m", "shear_Nm", "bulldozing_Nm",
                       "rolling_Nm", "lift_amplitude_Nm", "tyre_mode", "ground_pressure_Pa",
                       "rigid_peak_pressure_Pa", "flat_patch_length_m"]
TYRE_CSV_COLUMNS = CONTACT_CSV_COLUMNS[11:]  # model.md section 11, after the rigid model's columns


def tyre_expectations(k, outcome):
    """The flexible tyre's keys (model.md section 11): name -> (reference or None for null, rel);
    outcome is the reference's TyreOutcome, None for the rigid tyre."""
    return {
        "tyre_mode": "flexible" if outcome is not None and outcome.flat else "rigid",
        "ground_pressure_Pa": (None if outcome is None else outcome.p_g, REL_INPUT),        # p_i + p_c
        "rigid_peak_pressure_Pa": (k.peak if outcome is None else outcome.sigma_max, REL_GEOMETRY),
        "flat_patch_length_m": (outcome.L_f if outcome is not None and outcome.flat else None, REL_INPUT),
    }


def contact_expectations(k, t):
    """pointer-free name -> (reference, rel) of one contact, shared by the JSON and the CSV."""
    return {
        "wheel_load_N": (k.W, REL_INPUT),            # fraction x front load: one multiplication
        "theta_s_rad": (k.theta_s, REL_CONTACT),
        "sinkage_m": (k.zs, REL_GEOMETRY),
        "contact_length_m": (k.L, REL_GEOMETRY),
        "pressure_coefficient_Pa": (k.C, REL_GEOMETRY),  # C = W / (2 b r I_n(theta_s)) where rescaled
        "sinkage_exponent": (k.n, REL_INPUT),
        "peak_pressure_Pa": (k.peak, REL_GEOMETRY),
        "kingpin_ground_offset_m": (k.d, REL_GEOMETRY),
        "kingpin_angle_rad": (k.delta, REL_INPUT),
        "shear_Nm": (t.shear, REL_CONTACT),
        "bulldozing_Nm": (t.bulldozing, REL_CONTACT),
        "rolling_Nm": (t.rolling, REL_CONTACT),
        "rolling_resistance_N": (t.rolling_resistance, REL_CONTACT),
        "lift_amplitude_Nm": (t.lift_amplitude, REL_GEOMETRY),  # W d sin 2 delta: d from zs
    }


def check_contact_json(tools, ref, args, soil, tractor, preset="paper", wheel=None, wheel_load=None,
                       fraction=None, sinkage=None, note=None, inflation=None):
    doc = json.loads(tools.run("soil-sinkage", ["--soil", soil, "--tractor", tractor] + args, note=note))
    k, t = ref.contact(soil, tractor, preset, wheel, wheel_load, fraction, sinkage, inflation=inflation)
    outcome = ref.tyre(soil, tractor, preset, wheel, wheel_load, fraction, sinkage, inflation=inflation)
    S, T = ref.soil(soil), ref.tractor(tractor)
    m = Mismatches("soil-sinkage %s" % " ".join(["--soil", soil, "--tractor", tractor] + args))
    checked = set()

    def num(pointer, reference, rel):
        checked.add(pointer)
        node = doc
        for key in pointer.strip("/").split("/"):
            node = node[int(key)] if isinstance(node, list) else node[key]
        m.number(pointer, node, reference, rel=rel)

    expected = contact_expectations(k, t)
    for name in ("wheel_load_N", "theta_s_rad", "sinkage_m", "contact_length_m", "pressure_coefficient_Pa",
                 "sinkage_exponent", "peak_pressure_Pa", "kingpin_ground_offset_m", "kingpin_angle_rad"):
        num("/" + name, *expected[name])
    for name in ("shear_Nm", "bulldozing_Nm", "rolling_Nm", "rolling_resistance_N", "lift_amplitude_Nm"):
        num("/torque/" + name, *expected[name])
    tyre = tyre_expectations(k, outcome)
    m.equal("/tyre_mode", doc["tyre_mode"], tyre["tyre_mode"])
    m.equal("/model/tyre", doc["model"]["tyre"], "rigid" if outcome is None else "flexible")
    for name in TYRE_CSV_COLUMNS[1:]:
        if tyre[name][0] is None:
            m.equal("/" + name, doc[name], None)
        else:
            num("/" + name, *tyre[name])
    params = doc["provenance"]["parameters"]
    if outcome is None:
        m.equal("rigid tyre: no tyre parameters", [key for key in params if "tyre" in key or "pressure" in key], [])
    else:
        T = ref.tractor(tractor)
        m.equal("/provenance/parameters/tyre", params["tyre"], "flexible")
        num("/provenance/parameters/inflation_pressure_Pa", T.p_i if inflation == "catalog" else inflation, REL_INPUT)
        num("/provenance/parameters/carcass_stiffness_pressure_Pa", T.p_c, REL_INPUT)
    num("/provenance/parameters/wheel_load_N", k.W, REL_INPUT)
    if wheel_load is None:
        num("/provenance/parameters/wheel_load_fraction",
            fraction if fraction is not None else k.W / T.front_axle_load, REL_INPUT)
    else:
        m.equal("/provenance/parameters/wheel_load_fraction", params["wheel_load_fraction"], None)
    if sinkage is None:
        m.equal("/provenance/parameters/forced_sinkage_m", params["forced_sinkage_m"], None)
    else:
        num("/provenance/parameters/forced_sinkage_m", sinkage, REL_INPUT)
    # every number of the document was compared above
    unchecked = [p for p, _ in numbers_in(doc) if p not in checked]
    m.equal("numbers not value-checked", unchecked, [])

    m.equal("/minimal_imprint", doc["minimal_imprint"], k.minimal_imprint)
    m.equal("/forced_sinkage", doc["forced_sinkage"], k.forced)
    m.equal("/rigid_surface", doc["rigid_surface"], k.rigid)
    m.equal("/soil", doc["soil"], {"id": S.id, "name": S.name, "surface": "rigid" if S.rigid else "deformable"})
    m.equal("/tractor", doc["tractor"], {"id": T.id, "name": T.name})
    m.equal("/model/preset", doc["model"]["preset"], preset)
    m.equal("/model/wheel", doc["model"]["wheel"], (wheel or "rolling") if preset == "extended" else None)
    m.equal("/model/lift_law", doc["model"]["lift_law"], t.lift_law)
    m.equal("/provenance/inputs", doc["provenance"]["inputs"],
            [{"role": "soil", "id": S.id, "sha256": catalogs.sha256_of(S.path),
              "path": os.path.normpath(os.path.abspath(S.path))},
             {"role": "tractor", "id": T.id, "sha256": catalogs.sha256_of(T.path),
              "path": os.path.normpath(os.path.abspath(T.path))}])
    m.equal("/provenance/parameters/model", params["model"], preset)
    m.done()
    return doc


def compare_contact_row(m, where, row, k, t, outcome=None):
    expected = contact_expectations(k, t)
    expected.update(tyre_expectations(k, outcome))
    for name in CONTACT_CSV_COLUMNS:
        if name == "minimal_imprint":
            m.equal(where + " minimal_imprint", row[name], "1" if k.minimal_imprint else "0")
        elif name == "tyre_mode":
            m.equal(where + " tyre_mode", row[name], expected[name])
        elif expected[name][0] is None:
            m.equal(where + " " + name, row[name], "")  # null: an empty field
        else:
            m.number(where + " " + name, row[name], expected[name][0], rel=expected[name][1])


def test_json_cases(tools, ref):
    """soil-sinkage JSON, every number, across soils, presets, wheels and load cases."""
    failures = []
    cases = [
        # (args, soil, tractor, preset, wheel, wheel_load, fraction, sinkage, note)
        ([], "fertile-loam", "t4-75-4rm", "paper", None, None, None, None, None),
        ([], "moist-heavy-clay", "t6-180", "paper", None, None, None, None, None),  # 10.9 cm, min() kink
        (["--model", "extended", "--wheel", "locked"], "moist-heavy-clay", "t6-180", "extended", "locked",
         None, None, None, None),                                                   # minimal imprint + kink
        (["--model", "extended", "--wheel-load-fraction", "1"], "fertile-loam", "t6-180", "extended",
         "rolling", None, 1.0, None, None),                                         # model.md's 2066 N m
        (["--model", "extended", "--wheel-load", "6500"], "standard-sandy-loam", "t4-75-4rm", "extended",
         "rolling", 6500.0, None, None, None),
        ([], "asphalt", "t6-180", "paper", None, None, None, None, None),            # rigid surface
        (["--model", "extended"], "asphalt", "t4-75-4rm", "extended", "rolling", None, None, None, None),
        (["--sinkage", "0.08"], "standard-sandy-loam", "t6-180", "paper", None, None, None, 0.08, None),
        (["--sinkage", "0.005"], "fertile-loam", "t4-75-4rm", "paper", None, None, None, 0.005,
         "minimal imprint raises it"),                                              # forced below the imprint
        (["--model", "extended", "--wheel", "locked", "--sinkage", "0.15"], "moist-heavy-clay", "t4-75-4rm",
         "extended", "locked", None, None, 0.15, None),
        # The flexible tyre (model.md section 11): flat on the loams under the whole front load, on
        # asphalt always; rigid where p_g is not below the rigid wheel's peak pressure.
        (["--inflation-bar", "1.0"], "fertile-loam", "t4-75-4rm", "paper", None, None, None, None, None, 1e5),
        (["--model", "extended", "--wheel", "locked", "--wheel-load-fraction", "1", "--inflation-bar", "0.9"],
         "standard-sandy-loam", "t6-180", "extended", "locked", None, 1.0, None, None, 0.9e5),
        (["--model", "extended", "--tyre", "flexible"], "asphalt", "t6-180", "extended", "rolling",
         None, None, None, None, "catalog"),
        (["--model", "extended", "--wheel", "locked", "--inflation-bar", "2.4"], "asphalt", "t4-75-4rm",
         "extended", "locked", None, None, None, None, 2.4e5),
        (["--tyre", "flexible"], "fertile-loam", "t4-75-4rm", "paper", None, None, None, None, None, "catalog"),
        (["--inflation-bar", "0.8", "--sinkage", "0.01"], "fertile-loam", "t4-75-4rm", "paper", None, None, None,
         0.01, "flexible tyre flattens", 0.8e5),                            # forced rigid contact, then flat
    ]
    # The catalogs' soils fail nowhere inside their contacts (mu < tan(phi), or sigma below the kink
    # sigma* = c/(mu - tan(phi))): two variants put the min() kink of Eq. 3.12 near the edge and
    # near the centre, under each lever.
    for name, phi, c in (("kink-edge", "10", "1720"), ("kink-centre", "12", "15000")):
        path = tools.catalog_variant(name + ".json", "soils/standard-sandy-loam.json", [
            ('"id": "standard-sandy-loam"', '"id": "%s"' % name),
            ('"friction_angle_deg": 29', '"friction_angle_deg": %s' % phi),
            ('"cohesion_Pa": 1720', '"cohesion_Pa": %s' % c)])
        cases += [([], path, "t6-180", "paper", None, None, None, None, None),
                  (["--inflation-bar", "0.8"], path, "t6-180", "paper", None, None, None, None, None, 0.8e5),
                  (["--model", "extended"], path, "t4-75-4rm", "extended", "rolling", None, None, None, None),
                  (["--model", "extended", "--wheel", "locked", "--wheel-load", "20000"], path, "t6-180",
                   "extended", "locked", 20000.0, None, None, None)]
    for case in cases:
        args, soil, tractor, preset, wheel, W, fraction, sinkage, note = case[:9]
        inflation = case[9] if len(case) > 9 else None
        try:
            check_contact_json(tools, ref, args, soil, tractor, preset, wheel, W, fraction, sinkage, note, inflation)
        except Failure as e:
            failures.append(str(e))
    if failures:
        raise Failure(" || ".join(failures))


def test_contact_csv(tools, ref):
    """soil-sinkage --format csv: the same contacts at the CSV's printed decimals."""
    m = Mismatches("soil-sinkage --format csv")
    for args, soil, tractor, preset, wheel, inflation in [
            ([], "moist-heavy-clay", "t6-180", "paper", None, None),
            (["--model", "extended", "--wheel", "locked"], "moist-heavy-clay", "t6-180", "extended", "locked", None),
            (["--model", "extended"], "asphalt", "t6-180", "extended", "rolling", None),
            (["--model", "extended", "--inflation-bar", "1.2"], "asphalt", "t6-180", "extended", "rolling", 1.2e5),
            (["--inflation-bar", "0.9"], "standard-sandy-loam", "t4-75-4rm", "paper", None, 0.9e5),
            (["--tyre", "flexible"], "moist-heavy-clay", "t6-180", "paper", None, "catalog")]:
        header, rows = csv_table(tools.run("soil-sinkage", ["--soil", soil, "--tractor", tractor,
                                                            "--format", "csv"] + args))
        m.equal("%s %s header" % (soil, args), header, CONTACT_CSV_COLUMNS)
        k, t = ref.contact(soil, tractor, preset, wheel, inflation=inflation)
        compare_contact_row(m, "%s %s" % (soil, args), by_name(header, rows[0]), k, t,
                            ref.tyre(soil, tractor, preset, wheel, inflation=inflation))
    m.done()


def filter_check(tools, ref, soil, tractor, preset, wheel, args, csv):
    """soil-sinkage --from -: each row against the reference with that row's parameters."""
    out = tools.run("soil-sinkage", ["--from", "-", "--soil", soil, "--tractor", tractor] + args, stdin=csv)
    header, rows = csv_table(out)
    m = Mismatches("soil-sinkage --from - --soil %s %s" % (soil, " ".join(args)))
    m.equal("header", header, CONTACT_CSV_COLUMNS)
    inputs = [line.split(",") for line in csv.strip().splitlines()]
    m.equal("rows", len(rows), len(inputs) - 1)
    for i, (values, fields) in enumerate(zip(inputs[1:], rows), 2):
        given = dict(zip(inputs[0], (float(v) for v in values)))
        changes = []
        for column, value in given.items():
            if column in catalogs.FILTER_COLUMNS:
                field, factor = catalogs.FILTER_COLUMNS[column]
                changes.append((field, value * factor))
        options = dict(wheel_load=given.get("wheel_load_N"), sinkage=given.get("sinkage_m"),
                       soil_changes=tuple(changes), inflation=given.get("inflation_pressure_Pa"))
        k, t = ref.contact(soil, tractor, preset, wheel, **options)
        compare_contact_row(m, "row %d" % i, by_name(header, fields), k, t, ref.tyre(soil, tractor, preset, wheel, **options))
    m.done()


def test_contact_filter(tools, ref):
    """soil-sinkage filter mode: every soil column varied, minimal imprint, kink, asphalt, forced."""
    failures = []
    for args in [
        ("fertile-loam", "t4-75-4rm", "paper", None, [],
         "wheel_load_N,n,k_c,k_phi,cohesion_Pa,friction_angle_deg,unit_weight_N_per_m3,friction_coefficient\n"
         "8829,1.01,60,5880000,3100,29.8,14000,0.45\n"
         "3000,1.01,60,5880000,3100,29.8,14000,0.45\n"            # a minimal imprint
         "12000,0.8,900,3000000,9000,8,18000,0.5\n"               # mu > tan(phi): the min() kink
         "7000,1.2,30,7000000,1000,35,12000,0.6\n"),
        ("moist-heavy-clay", "t6-180", "extended", "locked", ["--model", "extended", "--wheel", "locked"],
         "sinkage_m,wheel_load_N\n0.12,27755\n0.2,20000\n0.01,13000\n"),   # forced; the last under the imprint
        ("asphalt", "t4-75-4rm", "extended", "rolling", ["--model", "extended"],
         "friction_coefficient,wheel_load_N\n0.75,4414.5\n0.4,9000\n"),
        ("standard-sandy-loam", "t6-180", "paper", None, [],
         "wheel_load_N,cohesion_Pa\n27755,1720\n15000,25000\n"),
        # the flexible tyre (model.md section 11) row by row: flat, rigid by the criterion, flat
        # under a smaller load and a softer soil
        ("fertile-loam", "t4-75-4rm", "paper", None, [],
         "inflation_pressure_Pa,wheel_load_N,n\n100000,8829,1.01\n160000,8829,1.01\n60000,6000,0.9\n"),
        ("asphalt", "t6-180", "extended", "locked", ["--model", "extended", "--wheel", "locked"],
         "friction_coefficient,inflation_pressure_Pa\n0.75,80000\n0.5,240000\n"),
    ]:
        try:
            filter_check(tools, ref, *args)
        except Failure as e:
            failures.append(str(e))
    if failures:
        raise Failure(" || ".join(failures))


# ---------------------------------------------------------------------------------------------
# axle-kin

AXLE_COLUMNS = ["u_m", "wheel_angle_deg", "gamma_R_deg", "gamma_L_deg", "dgamma_R_du_rad_per_m",
                "dgamma_L_du_rad_per_m", "beta_R_deg", "beta_L_deg", "force_N"]


def compare_axle_row(m, where, row, ref_axle, unit, u, M_R, M_L, rel):
    st = ref_axle.state(u)
    F = kinematics.actuator_force(st, M_R, M_L)
    expected = {
        "u_m": (u, abs(u)),
        "wheel_angle_deg": (unit.wheel_deg_of_u(u), abs(unit.wheel_deg_of_u(u))),
        "gamma_R_deg": (st.gamma_R * DEG, abs(st.gamma_R) * DEG),
        "gamma_L_deg": (st.gamma_L * DEG, abs(st.gamma_L) * DEG),
        "dgamma_R_du_rad_per_m": (st.dgR_du, abs(st.dgR_du)),
        "dgamma_L_du_rad_per_m": (st.dgL_du, abs(st.dgL_du)),
        "beta_R_deg": (st.beta_R * DEG, st.beta_R * DEG),
        "beta_L_deg": (st.beta_L * DEG, st.beta_L * DEG),
        "force_N": (F, abs(M_R * st.dgR_du) + abs(M_L * st.dgL_du)),
    }
    for name in AXLE_COLUMNS:
        value, scale = expected[name]
        m.number("%s %s" % (where, name), row[name], value, scale=scale, rel=rel)


def skewed_tractor(tools):
    """A linkage with alpha0 = 98 deg: at the catalogs' 90 deg, cos(alpha + beta) and the printed
    cos(beta - alpha) coincide, and a swapped sin/cos of alpha can hide."""
    return tools.catalog_variant("skewed.json", "tractors/t4-75-4rm.json", [
        ('"id": "t4-75-4rm"', '"id": "skewed"'),
        ('"crank_length_m": 0.190', '"crank_length_m": 0.2'),
        ('"tie_rod_length_m": 0.400', '"tie_rod_length_m": 0.38'),
        ('"cylinder_axis_offset_m": 0.060', '"cylinder_axis_offset_m": 0.045'),
        ('"straight_ahead_crank_angle_deg": 90', '"straight_ahead_crank_angle_deg": 98')])


def sweep_check(tools, ref, m, tractor, args, points, torque, rel):
    header, rows = csv_table(tools.run("axle-kin", ["--tractor", tractor, "--points", points] + args))
    m.equal("%s header" % args, header, AXLE_COLUMNS)
    m.equal("%s rows" % args, len(rows), points)
    axle, unit = ref.axle(tractor), ref.unit()
    for i, fields in enumerate(rows):
        u = -axle.half_stroke + 2 * axle.half_stroke * i / (points - 1)  # evenly across the stroke
        compare_axle_row(m, "%s row %d" % (args, i + 2), by_name(header, fields), axle, unit, u,
                         torque, torque, rel)


def test_axle_sweep(tools, ref):
    """axle-kin sweeps: every column, catalog and skewed linkage, another hub torque, T6.180."""
    m = Mismatches("axle-kin sweep")
    skewed = skewed_tractor(tools)
    sweep_check(tools, ref, m, "t4-75-4rm", [], 41, 1000.0, REL_KINEMATICS)
    sweep_check(tools, ref, m, "t6-180", ["--hub-torque-Nm", "2500"], 17, 2500.0, REL_KINEMATICS)
    sweep_check(tools, ref, m, skewed, ["--hub-torque-Nm", "-700"], 23, -700.0, REL_KINEMATICS)
    m.done()


def test_axle_multibody(tools, ref):
    """axle-kin --solver multibody at delta = 0 against the planar reference, every column."""
    m = Mismatches("axle-kin --solver multibody --kingpin-angle-deg 0")
    skewed = skewed_tractor(tools)
    for tractor in ("t4-75-4rm", skewed):
        sweep_check(tools, ref, m, tractor, ["--solver", "multibody", "--kingpin-angle-deg", "0"], 15,
                    1000.0, REL_MULTIBODY)
    # filter mode through the multibody solver: gamma_R in, the rest out
    axle, unit = ref.axle(skewed), ref.unit()
    header, rows = csv_table(tools.run("axle-kin", ["--tractor", skewed, "--solver", "multibody",
                                                    "--kingpin-angle-deg", "0", "--from", "gamma_R_deg"],
                                       stdin="-20\n5\n30\n"))
    for g, fields in zip([-20.0, 5.0, 30.0], rows):
        compare_axle_row(m, "gamma_R %g" % g, by_name(header, fields), axle, unit,
                         axle.u_of_gamma_R(g / DEG), 1000.0, 1000.0, REL_MULTIBODY)
    m.done()


def test_axle_filter(tools, ref):
    """axle-kin filter modes: u_m, wheel_angle_deg, gamma_R_deg, and per-row hub torques."""
    m = Mismatches("axle-kin --from")
    skewed = skewed_tractor(tools)
    for tractor in ("t4-75-4rm", skewed):
        axle, unit = ref.axle(tractor), ref.unit()
        us = [-0.095, -0.0612, -0.003, 0.0, 0.0217, 0.0904, 0.095]
        header, rows = csv_table(tools.run("axle-kin", ["--tractor", tractor, "--from", "u_m"],
                                           stdin="".join("%r\n" % u for u in us)))
        m.equal("u_m rows", len(rows), len(us))
        for u, fields in zip(us, rows):
            compare_axle_row(m, "%s u %g" % (tractor, u), by_name(header, fields), axle, unit, u,
                             1000.0, 1000.0, REL_KINEMATICS)
        wheels = [-650.0, -100.5, 0.25, 420.0]
        header, rows = csv_table(tools.run("axle-kin", ["--tractor", tractor, "--from", "wheel_angle_deg"],
                                           stdin="".join("%r\n" % w for w in wheels)))
        for w, fields in zip(wheels, rows):
            compare_axle_row(m, "%s wheel %g" % (tractor, w), by_name(header, fields), axle, unit,
                             unit.u_of_wheel_deg(w), 1000.0, 1000.0, REL_KINEMATICS)
        gammas = [-25.0, -3.5, 12.0, 31.0]
        header, rows = csv_table(tools.run("axle-kin", ["--tractor", tractor, "--from", "gamma_R_deg"],
                                           stdin="".join("%r\n" % g for g in gammas)))
        for g, fields in zip(gammas, rows):
            compare_axle_row(m, "%s gamma_R %g" % (tractor, g), by_name(header, fields), axle, unit,
                             axle.u_of_gamma_R(g / DEG), 1000.0, 1000.0, REL_KINEMATICS)
        # dutycycle-gen's columns: each row's own hub torques, of either sign
        rows_in = [(-0.08, 320.5, -40.0), (0.0, -150.0, 275.0), (0.051, 900.0, 880.0)]
        header, rows = csv_table(tools.run(
            "axle-kin", ["--tractor", tractor, "--from", "u_m"],
            stdin="t_s,u_m,M_R_Nm,M_L_Nm,valve\n" + "".join("0,%r,%r,%r,A\n" % r for r in rows_in)))
        for (u, MR, ML), fields in zip(rows_in, rows):
            compare_axle_row(m, "%s u %g M %g/%g" % (tractor, u, MR, ML), by_name(header, fields), axle,
                             unit, u, MR, ML, REL_KINEMATICS)
    m.done()


# ---------------------------------------------------------------------------------------------
# dutycycle-gen

def duty_rows(tools, args, stdin=""):
    header, rows = csv_table(tools.run("dutycycle-gen", args, stdin=stdin))
    if header != dutycycle.COLUMNS:
        raise Failure("dutycycle-gen header %r" % header)
    return rows


def compare_duty_row(m, where, fields, expected, rel=REL_CONTACT):
    row = by_name(dutycycle.COLUMNS, fields)
    for name in dutycycle.COLUMNS:
        value, scale = expected[name]
        if scale is None:  # valve and flags: exact
            m.equal("%s %s" % (where, name), row[name], str(value))
        else:
            m.number("%s %s" % (where, name), row[name], value, scale=scale, rel=rel)


def spread(n_rows, count, also=()):
    """About `count` row indices spread evenly over a run, plus the given ones."""
    step = max(1, n_rows // count)
    return sorted(set(list(range(0, n_rows, step)) + [n_rows - 1] + [i for i in also if 0 <= i < n_rows]))


def check_analytic(tools, ref, m, label, args, case, samples, also=()):
    rows = duty_rows(tools, args)
    m.equal("%s rows" % label, len(rows), len(samples))
    for i in spread(len(samples), 40, also):
        compare_duty_row(m, "%s row %d" % (label, i), rows[i], dutycycle.analytic_row(case, samples[i]))
    return rows


def slick_surface(tools):
    """Asphalt at mu = 0.01: the kingpin lift beats friction on the way back (passive_limited)."""
    return tools.catalog_variant("slick.json", "soils/asphalt.json", [
        ('"id": "asphalt"', '"id": "slick"'),
        ('"friction_coefficient": 0.75', '"friction_coefficient": 0.01')])


def test_duty_lock_to_lock(tools, ref):
    """dutycycle-gen lock-to-lock: default, --return, from the right, another rate and rate."""
    m = Mismatches("dutycycle-gen lock-to-lock")
    lock = ref.lock_deg("t4-75-4rm")
    samples, _ = dutycycle.lock_to_lock(lock, 180.0, True, False, 1000.0)
    samples_return = samples
    N = (len(samples) - 1) // 2
    check_analytic(tools, ref, m, "fertile-loam paper --return", ["--soil", "fertile-loam", "--return"],
                   ref.duty_case("fertile-loam", "t4-75-4rm"), samples, also=(1, N - 1, N, N + 1))
    samples, _ = dutycycle.lock_to_lock(lock, 300.0, False, True, 500.0)
    check_analytic(tools, ref, m, "sandy loam extended, right, 300 deg/s, 500 Hz",
                   ["--soil", "standard-sandy-loam", "--model", "extended", "--from-lock", "right",
                    "--wheel-rate-deg-per-s", "300", "--sample-rate-hz", "500"],
                   ref.duty_case("standard-sandy-loam", "t4-75-4rm", "extended", "rolling"), samples)
    skewed = skewed_tractor(tools)
    samples, _ = dutycycle.lock_to_lock(ref.lock_deg(skewed), 240.0, True, True, 1000.0)
    # the flexible tyre's flat patch (model.md section 11) drives the hub torque
    check_analytic(tools, ref, m, "fertile loam, flexible tyre at 1.0 bar, --return",
                   ["--soil", "fertile-loam", "--inflation-bar", "1.0", "--return"],
                   ref.duty_case("fertile-loam", "t4-75-4rm", inflation=1e5), samples_return)
    samples6, _ = dutycycle.lock_to_lock(ref.lock_deg("t6-180"), 180.0, False, False, 1000.0)
    check_analytic(tools, ref, m, "asphalt, T6.180, extended, flexible tyre at 1.2 bar",
                   ["--soil", "asphalt", "--tractor", "t6-180", "--model", "extended", "--inflation-bar", "1.2"],
                   ref.duty_case("asphalt", "t6-180", "extended", "rolling", inflation=1.2e5), samples6)
    check_analytic(tools, ref, m, "skewed linkage, clay, extended locked, from the right, --return",
                   ["--soil", "moist-heavy-clay", "--tractor", skewed, "--model", "extended", "--wheel", "locked",
                    "--from-lock", "right", "--return", "--wheel-rate-deg-per-s", "240"],
                   ref.duty_case("moist-heavy-clay", skewed, "extended", "locked"), samples)
    m.done()


def test_duty_limits(tools, ref):
    """dutycycle-gen: passive_limited (slick surface) and bench_limited (a stuck T6.180) rows."""
    m = Mismatches("dutycycle-gen limits")
    slick = slick_surface(tools)
    samples, _ = dutycycle.lock_to_lock(ref.lock_deg("t4-75-4rm"), 180.0, True, False, 1000.0)
    case = ref.duty_case(slick, "t4-75-4rm")
    rows = check_analytic(tools, ref, m, "slick --return", ["--soil", slick, "--return"], case, samples)
    passive = [i for i, r in enumerate(rows) if r[13] == "1"]
    expected = [i for i, s in enumerate(samples) if dutycycle.analytic_row(case, s)["passive_limited"][0]]
    m.equal("slick: passive_limited rows", passive, expected)
    m.equal("slick: some passive_limited rows", bool(passive), True)
    lock = ref.lock_deg("t6-180")
    samples, _ = dutycycle.lock_to_lock(lock, 180.0, True, False, 1000.0)
    case = ref.duty_case("moist-heavy-clay", "t6-180", sinkage=0.3)
    rows = check_analytic(tools, ref, m, "clay T6.180 sinkage 0.3 --return",
                          ["--soil", "moist-heavy-clay", "--tractor", "t6-180", "--sinkage", "0.3", "--return"],
                          case, samples)
    limited = [i for i, r in enumerate(rows) if r[14] == "1"]
    m.equal("clay: bench_limited rows", limited,
            [i for i, s in enumerate(samples) if dutycycle.analytic_row(case, s)["bench_limited"][0]])
    m.equal("clay: some bench_limited rows", bool(limited), True)
    m.done()


def test_duty_sine_ramp(tools, ref):
    """dutycycle-gen sine (clamped at the stops, reversals inside tanh's width) and ramp-hold."""
    m = Mismatches("dutycycle-gen sine/ramp-hold")
    # 900 deg exceeds the 679.6 deg lock: clamped rows at both stops
    samples = dutycycle.sine(900.0, 1.0, 1.0, 1000.0)
    check_analytic(tools, ref, m, "sine 900 deg", ["--soil", "moist-heavy-clay", "--tractor", "t6-180",
                                                   "--model", "extended", "--wheel", "locked", "--maneuver", "sine",
                                                   "--amplitude-deg", "900", "--frequency-hz", "1", "--cycles", "1"],
                   ref.duty_case("moist-heavy-clay", "t6-180", "extended", "locked"), samples,
                   also=range(120, 140))
    # a slow sine with a wide omega_eps: the reversals sweep through tanh's linear range
    samples = dutycycle.sine(200.0, 0.5, 1.0, 1000.0)
    rows_near_peak = list(range(470, 530, 3)) + list(range(1470, 1530, 3))
    check_analytic(tools, ref, m, "sine 200 deg, omega_eps 20",
                   ["--soil", "fertile-loam", "--maneuver", "sine", "--amplitude-deg", "200", "--frequency-hz",
                    "0.5", "--cycles", "1", "--omega-eps-deg-per-s", "20"],
                   ref.duty_case("fertile-loam", "t4-75-4rm", omega_eps=20.0), samples, also=rows_near_peak)
    samples = dutycycle.ramp_hold(-250.0, 90.0, 0.5, 1000.0)
    check_analytic(tools, ref, m, "ramp-hold asphalt extended",
                   ["--soil", "asphalt", "--model", "extended", "--maneuver", "ramp-hold", "--target-deg", "-250",
                    "--wheel-rate-deg-per-s", "90", "--hold-s", "0.5"],
                   ref.duty_case("asphalt", "t4-75-4rm", "extended", "rolling"), samples,
                   also=(2776, 2777, 2778, 2779))
    m.done()


def test_duty_file_stream(tools, ref):
    """dutycycle-gen file (a log resampled to 200 Hz) and --stream (backward differences)."""
    m = Mismatches("dutycycle-gen file/stream")
    times = [0.0133, 0.2521, 0.7004, 1.1047, 1.6019]   # knots off the 5 ms output grid
    angles = [-30.0, 410.0, 395.5, -720.0, 12.0]       # the fourth is beyond the left stop
    log = "t_s,wheel_angle_deg\n" + "".join("%r,%r\n" % p for p in zip(times, angles))
    rows = duty_rows(tools, ["--soil", "standard-sandy-loam", "--maneuver", "file", "--sample-rate-hz", "200"],
                     stdin=log)
    case = ref.duty_case("standard-sandy-loam", "t4-75-4rm")
    n = int((times[-1] - times[0]) * 200) + 1
    m.equal("file rows", len(rows), n)
    ks = [k for k in range(n) if all(abs(times[0] + k / 200.0 - t) > 1e-9 for t in times)]
    for k, sample in zip(ks, dutycycle.from_log(times, angles, 200.0, ks)):
        compare_duty_row(m, "file row %d" % k, rows[k], dutycycle.analytic_row(case, sample))

    stream = [(0.0, 0.0), (0.001, 0.5), (0.002, 1.5), (0.0035, 1.2), (0.004, 1.2), (0.006, -40.0),
              (0.5, 700.0), (0.501, 690.0), (0.502, -800.0), (0.503, -805.0)]
    case = ref.duty_case("moist-heavy-clay", "t6-180")
    rows = duty_rows(tools, ["--soil", "moist-heavy-clay", "--tractor", "t6-180", "--stream"],
                     stdin="t_s,wheel_angle_deg\n" + "".join("%r,%r\n" % s for s in stream))
    m.equal("stream rows", len(rows), len(stream))
    for i, (fields, expected) in enumerate(zip(rows, dutycycle.stream_rows(case, stream))):
        # a backward difference divides the hub angles' round-off by the time step
        compare_duty_row(m, "stream row %d" % i, fields, expected)
    m.done()


def reference_contact_document(ref, soil, tractor, preset, wheel=None):
    """soil-sinkage's JSON as the reference writes it from the catalogs (schemas/soil-sinkage.schema.json),
    to feed dutycycle-gen --contact without soil-sinkage."""
    k, t = ref.contact(soil, tractor, preset, wheel)
    S, T = ref.soil(soil), ref.tractor(tractor)
    wheel = (wheel or "rolling") if preset == "extended" else None
    return {
        "$schema": "soil-sinkage.schema.json",
        "soil": {"id": S.id, "name": S.name, "surface": "rigid" if S.rigid else "deformable"},
        "tractor": {"id": T.id, "name": T.name},
        "model": {"preset": preset, "wheel": wheel,
                  "hub_torque": "M = cos(delta) * (s * (shear_Nm + bulldozing_Nm) + lift_amplitude_Nm * sin(gamma/2))"
                  if preset == "paper" else
                  "M = s * cos(delta) * (shear_Nm + bulldozing_Nm + rolling_Nm) + lift_amplitude_Nm * sin(gamma)",
                  "lift_law": t.lift_law, "changes_from_paper": ["written by tests/reference"], "tyre": "rigid"},
        "wheel_load_N": k.W, "theta_s_rad": k.theta_s, "sinkage_m": k.zs, "contact_length_m": k.L,
        "minimal_imprint": k.minimal_imprint, "forced_sinkage": k.forced, "rigid_surface": k.rigid,
        "pressure_coefficient_Pa": k.C, "sinkage_exponent": k.n, "peak_pressure_Pa": k.peak,
        "kingpin_ground_offset_m": k.d, "kingpin_angle_rad": k.delta,
        "torque": {"shear_Nm": t.shear, "bulldozing_Nm": t.bulldozing, "rolling_Nm": t.rolling,
                   "rolling_resistance_N": t.rolling_resistance, "lift_amplitude_Nm": t.lift_amplitude},
        "provenance": {"tool": "tests/reference", "version": "0", "inputs": [
            {"role": "soil", "id": S.id, "sha256": catalogs.sha256_of(S.path),
             "path": os.path.normpath(os.path.abspath(S.path))},
            {"role": "tractor", "id": T.id, "sha256": catalogs.sha256_of(T.path),
             "path": os.path.normpath(os.path.abspath(T.path))}],
            "parameters": {"model": preset, "wheel": wheel, "wheel_load_fraction": k.W / T.front_axle_load,
                           "wheel_load_N": k.W, "forced_sinkage_m": None}},
        "tyre_mode": "rigid", "ground_pressure_Pa": None, "rigid_peak_pressure_Pa": k.peak,
        "flat_patch_length_m": None,
    }


def test_duty_contact_from_reference(tools, ref):
    """dutycycle-gen --contact FILE with a contact the reference wrote: its terms drive the columns."""
    m = Mismatches("dutycycle-gen --contact (reference document)")
    for soil, tractor, preset, wheel in (("fertile-loam", "t6-180", "extended", "rolling"),
                                         ("moist-heavy-clay", "t4-75-4rm", "paper", None)):
        path = tools.file("contact-%s.json" % soil,
                          json.dumps(reference_contact_document(ref, soil, tractor, preset, wheel), indent=2))
        samples, _ = dutycycle.lock_to_lock(ref.lock_deg(tractor), 180.0, True, False, 1000.0)
        check_analytic(tools, ref, m, "%s %s %s" % (soil, tractor, preset),
                       ["--contact", path, "--tractor", tractor, "--return"],
                       ref.duty_case(soil, tractor, preset, wheel), samples)
    m.done()


# ---------------------------------------------------------------------------------------------
# lut-export

TABLE_COLUMNS = ["force_pos_N", "force_neg_N", "p_A_bar", "p_B_bar", "passive_pos", "passive_neg",
                 "limited_A", "limited_B"]


def reference_branches(case, samples, index):
    """The duty cycle's two directions in the table's index (mm, or the right hub's / the wheel's
    angle in deg), each sample's resisting force computed only when a grid point needs it."""
    unit, axle = case.unit, case.axle
    clamped = [axle.clamp(unit.u_of_wheel_deg(s.theta)) for s in samples]
    u_dots = [0.0 if c else unit.u_of_wheel_deg(s.theta_dot) for s, (_, c) in zip(samples, clamped)]
    if index == "u":
        xs = [u * 1000.0 for u, _ in clamped]
    elif index == "wheel-angle":
        xs = [s.theta for s in samples]
    else:
        xs = [axle.gamma_R(u) * DEG for u, _ in clamped]
    cache = {}

    def value(i, sign):
        if i not in cache:
            r = dutycycle.analytic_row(case, samples[i])
            cache[i] = r["force_N"]
        F, scale = cache[i]
        return sign * F, scale
    return tables.branches(xs, u_dots, value)


def check_table(tools, ref, m, label, duty_args, lut_args, case, samples, index="u", x_half_unit=0.5e-6):
    """lut-export's tsv (every column of every row) and its sidecar's grid against the reference.
    x_half_unit: half a unit of the duty cycle's printed index column, in the table's unit
    (u_m: 1e-9 m = 1e-6 mm; the angles: 1e-6 deg), the resolution lut-export reads it at."""
    duty = tools.run("dutycycle-gen", duty_args)
    name = "table-%d.tsv" % len(os.listdir(tools.work))
    path = os.path.join(tools.work, name)
    _, summary = tools.run("lut-export", ["-o", path, "--index", index] + lut_args, stdin=duty,
                           note="lut-export: ", want_stderr=True)
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    with open(path + ".json", encoding="utf-8") as f:
        sidecar = json.load(f)
    header = lines[0].split("\t")
    index_column = {"u": "u_mm", "hub-angle": "hub_angle_deg", "wheel-angle": "wheel_angle_deg"}[index]
    m.equal("%s header" % label, header, [index_column] + TABLE_COLUMNS)
    rows = [by_name(header, line.split("\t")) for line in lines[1:]]
    br = reference_branches(case, samples, index)
    lo, hi = tables.grid_range(br)
    if "--from" in lut_args:
        lo = float(lut_args[lut_args.index("--from") + 1])
    if "--to" in lut_args:
        hi = float(lut_args[lut_args.index("--to") + 1])
    n = len(rows)
    if "--points" in lut_args:
        m.equal("%s points" % label, n, int(lut_args[lut_args.index("--points") + 1]))
    dx = (hi - lo) / (n - 1)
    # the grid's ends are duty-cycle samples that lut-export read at the CSV's resolution
    m.number("%s sidecar x0" % label, sidecar["index"]["x0"], lo, extra=x_half_unit + 1e-12 * abs(lo))
    m.number("%s sidecar dx" % label, sidecar["index"]["dx"], dx,
             extra=2 * x_half_unit / (n - 1) + 1e-12 * abs(dx))
    m.equal("%s sidecar points" % label, sidecar["index"]["points"], n)
    m.equal("%s sidecar column" % label, sidecar["index"]["column"], index_column)
    bench = case.bench
    m.number("%s sidecar load area" % label, sidecar["bench"]["load_cylinder_area_m2"], bench.load_area,
             rel=REL_INPUT)
    m.number("%s sidecar pressure limit" % label, sidecar["bench"]["pressure_limit_bar"],
             bench.pressure_limit / catalogs.PA_PER_BAR, rel=REL_INPUT)
    counts = {"passive_pos": 0, "passive_neg": 0, "limited_A": 0, "limited_B": 0}
    for k, row in enumerate(rows):
        x = lo + k * dx if k < n - 1 else hi
        m.number("%s row %d %s" % (label, k, index_column), row[index_column], x,
                 extra=2 * x_half_unit + 1e-12 * abs(x))
        expected = tables.table_row(br, float(row[index_column]), bench)
        for column in TABLE_COLUMNS:
            value, scale, slope = expected[column]
            if scale is None:
                m.equal("%s row %d %s" % (label, k, column), row[column], str(value))
                counts[column] += value
            else:
                # the duty cycle's printed decimals, which lut-export interpolates: force 1e-6 N,
                # and the index, which moves both neighbours by up to x_half_unit along the slope
                read = (0.5e-6 if column.startswith("force") else 0.5e-6 / bench.load_area / 1e5) \
                    + 2 * abs(slope) * x_half_unit
                m.number("%s row %d %s" % (label, k, column), row[column], value, scale=scale,
                         rel=REL_CONTACT, extra=read)
    s = sidecar["summary"]
    m.equal("%s summary" % label, [s["passive_limited_pos"], s["passive_limited_neg"], s["pressure_limited_A"],
                                    s["pressure_limited_B"]],
            [counts["passive_pos"], counts["passive_neg"], counts["limited_A"], counts["limited_B"]])
    m.equal("%s stderr summary" % label, "%d points of %s" % (n, index_column) in summary, True)
    return rows


def test_lut_tables(tools, ref):
    """lut-export tsv tables: every column, index u / hub-angle / wheel-angle, limits, sidecar grid."""
    m = Mismatches("lut-export")
    lock = ref.lock_deg("t4-75-4rm")
    samples, _ = dutycycle.lock_to_lock(lock, 180.0, True, False, 1000.0)
    case = ref.duty_case("fertile-loam", "t4-75-4rm")
    duty = ["--soil", "fertile-loam", "--return"]
    check_table(tools, ref, m, "default grid", duty, [], case, samples)
    check_table(tools, ref, m, "hub-angle 31 points", duty, ["--points", "31"], case, samples, "hub-angle")
    check_table(tools, ref, m, "wheel-angle from/to", duty, ["--points", "20", "--from", "-600", "--to", "650.5"],
                case, samples, "wheel-angle")
    slick = slick_surface(tools)
    rows = check_table(tools, ref, m, "slick (passive)", ["--soil", slick, "--return"], ["--points", "40"],
                       ref.duty_case(slick, "t4-75-4rm"), samples)
    m.equal("slick: some passive points", any(r["passive_neg"] == "1" for r in rows), True)
    samples6, _ = dutycycle.lock_to_lock(ref.lock_deg("t6-180"), 180.0, True, False, 1000.0)
    rows = check_table(tools, ref, m, "stuck T6.180 (bench limit)",
                       ["--soil", "moist-heavy-clay", "--tractor", "t6-180", "--sinkage", "0.3", "--return"],
                       ["--points", "33", "--from", "-90", "--to", "90"],
                       ref.duty_case("moist-heavy-clay", "t6-180", sinkage=0.3), samples6)
    m.equal("stuck: some limited points", any(r["limited_A"] == "1" for r in rows), True)
    m.done()


# ---------------------------------------------------------------------------------------------

CHECKS = [
    ("soil-sinkage JSON: every number (24 contacts)", test_json_cases),
    ("soil-sinkage CSV columns", test_contact_csv),
    ("soil-sinkage filter mode: every parameter column", test_contact_filter),
    ("axle-kin sweep columns (catalog, T6.180, skewed linkage)", test_axle_sweep),
    ("axle-kin multibody columns at delta = 0", test_axle_multibody),
    ("axle-kin filter modes", test_axle_filter),
    ("dutycycle-gen lock-to-lock columns", test_duty_lock_to_lock),
    ("dutycycle-gen passive and bench limits", test_duty_limits),
    ("dutycycle-gen sine and ramp-hold columns", test_duty_sine_ramp),
    ("dutycycle-gen file and stream columns", test_duty_file_stream),
    ("dutycycle-gen --contact from a reference-written document", test_duty_contact_from_reference),
    ("lut-export table columns and sidecar grid", test_lut_tables),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--only", default="", help="run the checks whose name starts with this")
    options = parser.parse_args()
    ref = Reference(os.path.abspath(options.source_dir))
    passed = failed = 0
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="physics-columns-") as work:
        tools = Tools(options.bin_dir, options.source_dir, work)
        for name, function in CHECKS:
            if not name.startswith(options.only):
                continue
            t0 = time.monotonic()
            try:
                function(tools, ref)
            except Failure as e:
                failed += 1
                print("FAIL %s: %s" % (name, e))
            except Exception:  # a bug in the test or unreadable output: a failure too
                failed += 1
                print("FAIL %s: %s" % (name, traceback.format_exc(limit=4).strip().replace("\n", " | ")))
            else:
                passed += 1
                print("ok %s (%.1f s)" % (name, time.monotonic() - t0))
            sys.stdout.flush()
    print("# %.1f s" % (time.monotonic() - started))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
