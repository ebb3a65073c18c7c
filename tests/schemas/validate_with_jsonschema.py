#!/usr/bin/python3
"""Independent validation of the project's JSON Schemas, catalogs and soil-sinkage output.

Usage: validate_with_jsonschema.py --bin-dir DIR --source-dir SRC

Uses python3-jsonschema (Draft7Validator), not the C++ validator (valijson) the tools embed,
so that a schema the tools misread, or output the tools' own checks let through, is caught.
Nothing is resolved remotely: every "$ref" resolves inside the schemas of SRC/schemas (by file
name / "$id"); any other reference is an error.

Checks:
  1. every SRC/schemas/*.json is a valid draft-07 schema whose "$id" is its file name;
  2. every shipped catalog (SRC/soils, SRC/tractors, SRC/share/bench) validates against the
     schema its "$schema" names, and its "id" is its file name;
  3. soil-sinkage's JSON output for every tractor x soil x {paper, extended rolling, extended
     locked} validates against soil-sinkage.schema.json (and names it in "$schema");
  4. deliberately broken documents are REJECTED (so that this test can fail), and a few edge
     documents that must stay valid are accepted.

Prints "ok ..." / "FAIL ...: reason" lines and finally "N passed, M failed"; exits 1 on failure.
"""
import argparse
import copy
import glob
import json
import os
import subprocess
import sys

try:
    import jsonschema
    from jsonschema import Draft7Validator
except ImportError:  # pragma: no cover
    print("FAIL setup: python3-jsonschema is not installed (apt install python3-jsonschema)")
    print("0 passed, 1 failed")
    sys.exit(1)


class Results:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, name, problems):
        if problems:
            self.failed += 1
            print("FAIL %s: %s" % (name, "; ".join(problems)))
        else:
            self.passed += 1
            print("ok %s" % name)
        sys.stdout.flush()


def strict_loads(data):
    """JSON text to Python, rejecting duplicate keys and NaN/Infinity (not JSON)."""
    def no_duplicates(pairs):
        seen = {}
        for key, value in pairs:
            if key in seen:
                raise ValueError("duplicate key %r" % key)
            seen[key] = value
        return seen

    def no_constant(name):
        raise ValueError("non-JSON number %s" % name)

    text = data.decode("utf-8") if isinstance(data, bytes) else data
    return json.loads(text, object_pairs_hook=no_duplicates, parse_constant=no_constant)


def load_json(path):
    with open(path, encoding="utf-8") as f:
        return strict_loads(f.read())


def refuse_remote(uri):
    raise jsonschema.RefResolutionError("refusing to resolve %s: only local schemas are used" % uri)


class Schemas:
    def __init__(self, source_dir):
        self.directory = os.path.join(source_dir, "schemas")
        self.by_name = {}
        for path in sorted(glob.glob(os.path.join(self.directory, "*.json"))):
            self.by_name[os.path.basename(path)] = load_json(path)

    def validator(self, name):
        schema = self.by_name[name]
        store = dict(self.by_name)
        for other in self.by_name.values():
            if isinstance(other, dict) and isinstance(other.get("$id"), str):
                store[other["$id"]] = other
        resolver = jsonschema.RefResolver(
            base_uri=schema.get("$id", name), referrer=schema, store=store,
            handlers={scheme: refuse_remote for scheme in ("http", "https", "ftp", "file")})
        return Draft7Validator(schema, resolver=resolver)

    def errors(self, name, document):
        """The validation errors, each as "pointer: message". Raises BrokenSchema when the
        schema itself cannot be used (check_schemas reports why)."""
        out = []
        try:
            found = sorted(self.validator(name).iter_errors(document), key=lambda e: list(e.path))
        except jsonschema.exceptions.SchemaError as e:
            raise BrokenSchema("%s is not a valid schema: %s" % (name, e.message)) from None
        except (jsonschema.exceptions.UnknownType, jsonschema.RefResolutionError) as e:
            raise BrokenSchema("%s cannot be used: %s" % (name, str(e).splitlines()[0])) from None
        for error in found:
            for e in discriminated(error):
                pointer = "/" + "/".join(str(p) for p in e.absolute_path)
                out.append("%s: %s" % (pointer, e.message))
        return out


def discriminated(error):
    """A oneOf over a discriminator (the tractor's steering_linkage.type) reports one error at its
    object; report instead the errors of the alternatives whose discriminator the document meets,
    so that a broken linkage of one type is named by its key."""
    if error.validator != "oneOf" or not error.context:
        return [error]
    by_branch = {}
    for sub in error.context:
        by_branch.setdefault(sub.schema_path[0], []).append(sub)
    matching = [errors for errors in by_branch.values()
                if not any(list(e.relative_path) in ([], ["type"]) and e.validator in ("const", "required")
                           and ("type" in list(e.relative_path) or "'type'" in e.message) for e in errors)]
    if len(matching) != 1:
        return [error]
    return [e for sub in matching[0] for e in discriminated(sub)]


class BrokenSchema(Exception):
    """A schema that cannot validate anything."""


def check_schemas(results, schemas):
    if not schemas.by_name:
        results.check("schemas present", ["no *.json in %s" % schemas.directory])
        return
    for name, schema in schemas.by_name.items():
        problems = []
        try:
            Draft7Validator.check_schema(schema)
        except jsonschema.SchemaError as e:
            problems.append("not a valid draft-07 schema: %s at /%s" % (e.message, "/".join(map(str, e.path))))
        if schema.get("$schema") != "http://json-schema.org/draft-07/schema#":
            problems.append('"$schema" is %r, expected the draft-07 URI' % schema.get("$schema"))
        if schema.get("$id") != name:
            problems.append('"$id" is %r, expected its file name %r' % (schema.get("$id"), name))
        # Every $ref must resolve locally.
        if not problems:
            try:
                validator = schemas.validator(name)
                for ref in find_refs(schema):
                    validator.resolver.resolve(ref)
            except jsonschema.RefResolutionError as e:
                problems.append("unresolvable $ref: %s" % e)
        results.check("schema %s is a valid draft-07 schema" % name, problems)


def find_refs(node):
    if isinstance(node, dict):
        for key, value in node.items():
            if key == "$ref" and isinstance(value, str):
                yield value
            else:
                yield from find_refs(value)
    elif isinstance(node, list):
        for item in node:
            yield from find_refs(item)


def catalog_paths(source_dir):
    paths = []
    for pattern in ("soils/*.json", "tractors/*.json", "share/bench/*.json"):
        paths += sorted(glob.glob(os.path.join(source_dir, pattern)))
    return paths


def check_catalogs(results, schemas, source_dir):
    paths = catalog_paths(source_dir)
    for kind in ("soils", "tractors", "share/bench"):
        if not any(os.sep + kind.replace("/", os.sep) + os.sep in p for p in paths):
            results.check("catalogs in %s" % kind, ["no catalog found"])
    for path in paths:
        rel = os.path.relpath(path, source_dir)
        problems = []
        try:
            document = load_json(path)
        except (OSError, ValueError) as e:
            results.check("catalog %s" % rel, ["cannot read: %s" % e])
            continue
        schema_name = document.get("$schema") if isinstance(document, dict) else None
        if schema_name not in schemas.by_name:
            results.check("catalog %s" % rel, ['"$schema" %r names no schema in schemas/' % schema_name])
            continue
        try:
            problems += schemas.errors(schema_name, document)
        except BrokenSchema as e:
            problems.append(str(e))
        stem = os.path.splitext(os.path.basename(path))[0]
        if document.get("id") != stem:
            problems.append('"id" is %r, expected its file name %r' % (document.get("id"), stem))
        results.check("catalog %s validates against %s" % (rel, schema_name), problems)


def run_tool(bin_dir, source_dir, args):
    env = {k: v for k, v in os.environ.items() if not k.startswith(("LC_", "DUTYCYCLE_"))}
    env["LC_ALL"] = "C"
    env["DUTYCYCLE_DATA_DIR"] = source_dir  # catalog ids name the catalogs under test
    return subprocess.run([os.path.join(bin_dir, "soil-sinkage")] + args, capture_output=True,
                          env=env, timeout=30)


def check_outputs(results, schemas, source_dir, bin_dir):
    soils = sorted(os.path.splitext(os.path.basename(p))[0]
                   for p in glob.glob(os.path.join(source_dir, "soils", "*.json")))
    tractors = sorted(os.path.splitext(os.path.basename(p))[0]
                      for p in glob.glob(os.path.join(source_dir, "tractors", "*.json")))
    models = [("paper", ["--model", "paper"], None),
              ("extended rolling", ["--model", "extended", "--wheel", "rolling"], "rolling"),
              ("extended locked", ["--model", "extended", "--wheel", "locked"], "locked"),
              # The flexible tyre (model.md §11): flattened on asphalt and, with the paper
              # preset's whole front load, on the loams at 1 bar.
              ("paper, flexible tyre at 1.0 bar", ["--model", "paper", "--inflation-bar", "1.0"], None),
              ("extended locked, flexible tyre at 1.0 bar",
               ["--model", "extended", "--wheel", "locked", "--inflation-bar", "1.0"], "locked"),
              ("extended rolling, flexible tyre at the catalog's pressure",
               ["--model", "extended", "--tyre", "flexible"], "rolling")]
    name = "soil-sinkage.schema.json"
    if name not in schemas.by_name:
        results.check("output schema", ["schemas/%s is missing" % name])
        return
    for tractor in tractors:
        for soil in soils:
            for label, args, wheel in models:
                run = ["--soil", os.path.join(source_dir, "soils", soil + ".json"),
                       "--tractor", os.path.join(source_dir, "tractors", tractor + ".json")] + args
                title = "output %s x %s x %s validates against %s" % (tractor, soil, label, name)
                try:
                    proc = run_tool(bin_dir, source_dir, run)
                except (OSError, subprocess.SubprocessError) as e:
                    results.check(title, ["cannot run soil-sinkage: %s" % e])
                    continue
                if proc.returncode != 0:
                    results.check(title, ["exit %d: %s" % (proc.returncode, proc.stderr.decode("utf-8", "replace").strip())])
                    continue
                try:
                    document = strict_loads(proc.stdout)
                except ValueError as e:
                    results.check(title, ["stdout is not JSON: %s" % e])
                    continue
                try:
                    problems = schemas.errors(name, document)
                except BrokenSchema as e:
                    problems = [str(e)]
                if document.get("$schema") != name:
                    problems.append('"$schema" is %r' % document.get("$schema"))
                if (document.get("soil", {}).get("id"), document.get("tractor", {}).get("id")) != (soil, tractor):
                    problems.append("soil/tractor ids %r, %r" % (document.get("soil", {}).get("id"),
                                                                 document.get("tractor", {}).get("id")))
                flexible = "--inflation-bar" in args or "flexible" in args
                if document.get("model", {}).get("tyre") != ("flexible" if flexible else "rigid"):
                    problems.append("model.tyre is %r" % document.get("model", {}).get("tyre"))
                if (document.get("ground_pressure_Pa") is None) == flexible:
                    problems.append("ground_pressure_Pa is %r" % document.get("ground_pressure_Pa"))
                if document.get("model", {}).get("wheel") != wheel:
                    problems.append("model.wheel is %r, expected %r" % (document.get("model", {}).get("wheel"), wheel))
                results.check(title, problems)
    # Edge values of the schema's bounds: theta_s = 90 degrees, a minimal imprint with a note,
    # a load near the soil's capacity, a fraction and an explicit load.
    edges = [
        ("forced sinkage at the axle (theta_s = pi/2)", ["--sinkage", "0.45"]),
        ("a shallow forced sinkage (minimal imprint)", ["--sinkage", "0.001", "--model", "extended", "--wheel", "locked"]),
        ("a load near the capacity", ["--wheel-load", "518000", "--model", "extended"]),
        ("an explicit load on asphalt", ["--wheel-load", "1", "--soil", "asphalt"]),
        ("a wheel-load fraction", ["--wheel-load-fraction", "0.3", "--soil", "moist-heavy-clay", "--tractor", "t6-180"]),
        ("a flexible tyre on a forced sinkage", ["--sinkage", "0.01", "--inflation-bar", "0.8"]),
        ("a flexible tyre at the lowest pressure the patch allows", ["--soil", "asphalt", "--inflation-bar", "0.06"]),
    ]
    for label, args in edges:
        title = "output for %s validates against %s" % (label, name)
        proc = run_tool(bin_dir, source_dir, args)
        if proc.returncode != 0:
            results.check(title, ["exit %d: %s" % (proc.returncode, proc.stderr.decode("utf-8", "replace").strip())])
            continue
        try:
            document = strict_loads(proc.stdout)
        except ValueError as e:
            results.check(title, ["stdout is not JSON: %s" % e])
            continue
        try:
            results.check(title, schemas.errors(name, document))
        except BrokenSchema as e:
            results.check(title, [str(e)])


def must_reject(results, schemas, title, schema_name, document, expected_pointer=None):
    try:
        errors = schemas.errors(schema_name, document)
    except BrokenSchema as e:
        results.check("rejected: %s" % title, [str(e)])
        return
    problems = []
    if not errors:
        problems.append("the schema accepts it")
    elif expected_pointer is not None and not any(e.startswith(expected_pointer + ":") for e in errors):
        problems.append("rejected, but not at %s: %s" % (expected_pointer, "; ".join(errors)))
    results.check("rejected: %s" % title, problems)


def must_accept(results, schemas, title, schema_name, document):
    try:
        results.check("accepted: %s" % title, schemas.errors(schema_name, document))
    except BrokenSchema as e:
        results.check("accepted: %s" % title, [str(e)])


def check_broken_documents(results, schemas, source_dir):
    def catalog(rel):
        return load_json(os.path.join(source_dir, rel))

    asphalt = catalog("soils/asphalt.json")
    loam = catalog("soils/fertile-loam.json")
    tractor = catalog("tractors/t4-75-4rm.json")
    bench = catalog("share/bench/paper-platform.json")

    def edit(document, **changes):
        d = copy.deepcopy(document)
        for key, value in changes.items():
            if value is None:
                d.pop(key, None)
            else:
                d[key] = value
        return d

    soil = "soil.schema.json"
    must_reject(results, schemas, "asphalt with a k_c key", soil, edit(asphalt, k_c=60), "/k_c")
    must_reject(results, schemas, "asphalt with n = 0 (the paper's zero entries)", soil, edit(asphalt, n=0), "/n")
    must_reject(results, schemas, "asphalt without its rolling-resistance coefficient", soil,
                edit(asphalt, rolling_resistance_coefficient=None))
    must_reject(results, schemas, "a soil with n = -1", soil, edit(loam, n=-1), "/n")
    must_reject(results, schemas, "a soil with friction_angle_deg = 75", soil, edit(loam, friction_angle_deg=75), "/friction_angle_deg")
    must_reject(results, schemas, "a soil with friction_angle_deg = 60 (exclusive maximum)", soil, edit(loam, friction_angle_deg=60), "/friction_angle_deg")
    must_reject(results, schemas, "a soil with n as a string", soil, edit(loam, n="1.01"), "/n")
    must_reject(results, schemas, "a soil with an unknown key", soil, edit(loam, kc=60))
    must_reject(results, schemas, "a soil missing k_phi", soil, edit(loam, k_phi=None))
    must_reject(results, schemas, "a soil with a rolling-resistance coefficient", soil,
                edit(loam, rolling_resistance_coefficient=0.02), "/rolling_resistance_coefficient")
    must_reject(results, schemas, "a soil with an unknown surface", soil, edit(loam, surface="gravel"), "/surface")
    must_reject(results, schemas, "a soil whose $schema names the tractor schema", soil,
                edit(loam, **{"$schema": "tractor.schema.json"}), "/$schema")
    must_reject(results, schemas, "a soil id with capitals", soil, edit(loam, id="Fertile-Loam"), "/id")
    # K_e (share/doc/model.md section 14): a deformable soil's, with its flag and source; never a rigid surface's.
    must_reject(results, schemas, "a soil with a negative K_e", soil,
                edit(loam, elastic_unloading_modulus_Pa_per_m=-2e8), "/elastic_unloading_modulus_Pa_per_m")
    must_reject(results, schemas, "a soil with K_e = 0", soil,
                edit(loam, elastic_unloading_modulus_Pa_per_m=0), "/elastic_unloading_modulus_Pa_per_m")
    must_reject(results, schemas, "a soil with K_e above 1e15 Pa/m", soil,
                edit(loam, elastic_unloading_modulus_Pa_per_m=2e15), "/elastic_unloading_modulus_Pa_per_m")
    must_reject(results, schemas, "a soil with K_e as a string", soil,
                edit(loam, elastic_unloading_modulus_Pa_per_m="2e8"), "/elastic_unloading_modulus_Pa_per_m")
    must_reject(results, schemas, "a soil's K_e without its source", soil, edit(loam, elastic_unloading_source=None))
    must_reject(results, schemas, "a soil's K_e without its representative flag", soil,
                edit(loam, elastic_unloading_representative=None))
    must_reject(results, schemas, "asphalt with a K_e", soil,
                edit(asphalt, elastic_unloading_modulus_Pa_per_m=2e8, elastic_unloading_representative=True,
                     elastic_unloading_source="x"), "/elastic_unloading_modulus_Pa_per_m")
    must_accept(results, schemas, "a soil without K_e (the static presets do not need it)", soil,
                edit(loam, elastic_unloading_modulus_Pa_per_m=None, elastic_unloading_representative=None,
                     elastic_unloading_source=None))
    must_accept(results, schemas, "a soil with K_e at 1e15 Pa/m (the K_e -> infinity limit)", soil,
                edit(loam, elastic_unloading_modulus_Pa_per_m=1e15))
    must_accept(results, schemas, "asphalt without the optional moisture_percent", soil,
                edit(asphalt, moisture_percent=None))
    must_accept(results, schemas, "a soil with notes", soil, edit(loam, notes="a note"))

    tr = "tractor.schema.json"
    must_reject(results, schemas, "a tractor as a soil", soil, tractor)
    must_reject(results, schemas, "a tractor with an unknown tyre key", tr,
                edit(tractor, tyre=dict(tractor["tyre"], rim_m=0.5)), "/tyre")
    must_reject(results, schemas, "a tractor with a negative front-axle load", tr,
                edit(tractor, front_axle_load_N=-1), "/front_axle_load_N")
    must_reject(results, schemas, "a tractor with kingpin_angle_deg = 35", tr,
                edit(tractor, kingpin_angle_deg=35), "/kingpin_angle_deg")
    must_reject(results, schemas, "a tractor without a steering linkage", tr, edit(tractor, steering_linkage=None))
    must_reject(results, schemas, "a tractor with a zero inflation pressure", tr,
                edit(tractor, tyre=dict(tractor["tyre"], inflation_pressure_Pa=0)), "/tyre/inflation_pressure_Pa")
    must_reject(results, schemas, "a tractor with a negative carcass stiffness pressure", tr,
                edit(tractor, tyre=dict(tractor["tyre"], carcass_stiffness_pressure_Pa=-3e4)),
                "/tyre/carcass_stiffness_pressure_Pa")
    must_reject(results, schemas, "a tractor tyre at 20 bar", tr,
                edit(tractor, tyre=dict(tractor["tyre"], inflation_pressure_Pa=2e6)), "/tyre/inflation_pressure_Pa")
    must_reject(results, schemas, "tyre pressures without their source", tr,
                edit(tractor, tyre={k: v for k, v in tractor["tyre"].items() if k != "pressures_source"}))
    must_reject(results, schemas, "a tractor with a zero tie rod", tr,
                edit(tractor, steering_linkage=dict(tractor["steering_linkage"], tie_rod_length_m=0)),
                "/steering_linkage/tie_rod_length_m")

    must_accept(results, schemas, "a through-rod linkage that names its type", tr,
                edit(tractor, steering_linkage=dict(tractor["steering_linkage"], type="through-rod")))
    single = catalog("tractors/t6-180-trapezoid.json")
    twin = catalog("tractors/t6-180-twin-cylinder.json")
    sl, tl = single["steering_linkage"], twin["steering_linkage"]
    must_reject(results, schemas, "a linkage of an unknown type", tr,
                edit(single, steering_linkage=dict(sl, type="rack-and-pinion")), "/steering_linkage")
    must_reject(results, schemas, "a single-cylinder linkage with a zero track rod", tr,
                edit(single, steering_linkage=dict(sl, track_rod_length_m=0)), "/steering_linkage/track_rod_length_m")
    must_reject(results, schemas, "a single-cylinder linkage without its cylinder", tr,
                edit(single, steering_linkage={k: v for k, v in sl.items() if k != "cylinder"}), "/steering_linkage")
    must_reject(results, schemas, "a cylinder on a third side", tr,
                edit(single, steering_linkage=dict(sl, cylinder=dict(sl["cylinder"], side="front"))),
                "/steering_linkage/cylinder/side")
    must_reject(results, schemas, "a cylinder point with three coordinates", tr,
                edit(single, steering_linkage=dict(sl, cylinder=dict(sl["cylinder"], base_m=[0.1, 0, 0]))),
                "/steering_linkage/cylinder/base_m")
    must_reject(results, schemas, "a lock angle of 90 degrees", tr,
                edit(single, steering_linkage=dict(sl, inner_lock_angle_deg=90)), "/steering_linkage/inner_lock_angle_deg")
    must_reject(results, schemas, "a twin-cylinder linkage with one cylinder", tr,
                edit(twin, steering_linkage=dict(tl, cylinders={"right": tl["cylinders"]["right"]})),
                "/steering_linkage/cylinders")
    must_reject(results, schemas, "a twin cylinder that names a side", tr,
                edit(twin, steering_linkage=dict(tl, cylinders=dict(tl["cylinders"], left=dict(
                    tl["cylinders"]["left"], side="left")))), "/steering_linkage/cylinders/left")
    must_reject(results, schemas, "a single-cylinder linkage with the through-rod keys", tr,
                edit(single, steering_linkage=dict(sl, crank_length_m=0.19)), "/steering_linkage")
    must_reject(results, schemas, "a negative wheelbase", tr, edit(single, wheelbase_m=-2.6), "/wheelbase_m")

    be = "bench.schema.json"
    must_reject(results, schemas, "a bench whose valve A works in -u", be,
                edit(bench, valves=dict(bench["valves"], A=dict(bench["valves"]["A"], direction="-u"))),
                "/valves/A/direction")
    must_accept(results, schemas, "a bench testing a differential steering cylinder", be,
                edit(bench, steering_cylinder=dict(bench["steering_cylinder"], through_rod=False)))
    must_reject(results, schemas, "a differential load cylinder that names no chamber for valve A", be,
                edit(bench, load_cylinder=dict(bench["load_cylinder"], through_rod=False)), "/load_cylinder")
    must_reject(results, schemas, "a through-rod load cylinder naming valve A's chamber", be,
                edit(bench, load_cylinder=dict(bench["load_cylinder"], valve_A_chamber="bore")), "/load_cylinder")
    must_reject(results, schemas, "a steering cylinder naming a valve chamber", be,
                edit(bench, steering_cylinder=dict(bench["steering_cylinder"], through_rod=False,
                                                   valve_A_chamber="bore")), "/steering_cylinder")
    must_reject(results, schemas, "a load cylinder's chamber that is neither bore nor annulus", be,
                edit(bench, load_cylinder=dict(bench["load_cylinder"], through_rod=False, valve_A_chamber="rod")),
                "/load_cylinder/valve_A_chamber")
    must_reject(results, schemas, "a bench above 210 bar", be, edit(bench, pressure_limit_Pa=2.2e7), "/pressure_limit_Pa")

    out = "soil-sinkage.schema.json"
    if out in schemas.by_name:
        sample = {
            "$schema": out,
            "soil": {"id": "fertile-loam", "name": "x", "surface": "deformable"},
            "tractor": {"id": "t4-75-4rm", "name": "y"},
            "model": {"preset": "paper", "wheel": None, "hub_torque": "M", "lift_law": "sin(gamma/2)",
                      "changes_from_paper": [], "tyre": "flexible"},
            "wheel_load_N": 1.0, "theta_s_rad": 0.3, "sinkage_m": 0.02, "contact_length_m": 0.3,
            "minimal_imprint": False, "forced_sinkage": False, "rigid_surface": False,
            "pressure_coefficient_Pa": 1.0, "sinkage_exponent": 1.0, "peak_pressure_Pa": 1.0,
            "kingpin_ground_offset_m": 0.2, "kingpin_angle_rad": 0.1,
            "torque": {"shear_Nm": 1.0, "bulldozing_Nm": 0.0, "rolling_Nm": 0.0,
                       "rolling_resistance_N": 0.0, "lift_amplitude_Nm": 1.0},
            "provenance": {"tool": "soil-sinkage", "version": "0", "inputs": [
                {"role": "soil", "id": "fertile-loam", "sha256": "0" * 64}], "parameters": {}},
            "tyre_mode": "flexible", "ground_pressure_Pa": 1.3e5, "rigid_peak_pressure_Pa": 1.5e5,
            "flat_patch_length_m": 0.3,
        }
        must_accept(results, schemas, "a minimal soil-sinkage result", out, sample)
        must_reject(results, schemas, "a result with a negative sinkage", out, edit(sample, sinkage_m=-0.01), "/sinkage_m")
        must_reject(results, schemas, "a result with theta_s above 90 degrees", out, edit(sample, theta_s_rad=1.6), "/theta_s_rad")
        must_reject(results, schemas, "a result with an unknown key", out, edit(sample, sinkage_cm=2))
        must_reject(results, schemas, "a result with a bad sha256", out,
                    edit(sample, provenance=dict(sample["provenance"], inputs=[
                        {"role": "soil", "id": "x", "sha256": "ABC"}])), "/provenance/inputs/0/sha256")
        must_accept(results, schemas, "a rigid tyre's result (nulls)", out,
                    dict(sample, tyre_mode="rigid", ground_pressure_Pa=None, flat_patch_length_m=None,
                         model=dict(sample["model"], tyre="rigid")))  # dict: edit() drops None
        must_reject(results, schemas, "a result with an unknown tyre mode", out, edit(sample, tyre_mode="soft"), "/tyre_mode")
        must_reject(results, schemas, "a result with a zero ground pressure", out,
                    edit(sample, ground_pressure_Pa=0), "/ground_pressure_Pa")
        must_reject(results, schemas, "a result without tyre_mode", out, edit(sample, tyre_mode=None))
        must_reject(results, schemas, "a result with an unknown tyre model", out,
                    edit(sample, model=dict(sample["model"], tyre="radial")), "/model/tyre")
        must_reject(results, schemas, "a result with an unknown wheel", out,
                    edit(sample, model=dict(sample["model"], wheel="skid")), "/model/wheel")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    options = parser.parse_args()
    source_dir = os.path.abspath(options.source_dir)
    bin_dir = os.path.abspath(options.bin_dir)
    results = Results()
    try:
        schemas = Schemas(source_dir)
    except (OSError, ValueError) as e:
        print("FAIL setup: cannot read the schemas: %s" % e)
        print("0 passed, 1 failed")
        return 1
    check_schemas(results, schemas)
    check_catalogs(results, schemas, source_dir)
    check_outputs(results, schemas, source_dir, bin_dir)
    try:
        check_broken_documents(results, schemas, source_dir)
    except (OSError, ValueError, KeyError) as e:
        results.check("broken documents", ["cannot build them: %r" % e])
    print("%d passed, %d failed" % (results.passed, results.failed))
    return 1 if results.failed else 0


if __name__ == "__main__":
    sys.exit(main())
