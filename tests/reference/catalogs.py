"""The catalogs, read with Python's own json module and converted to SI here.

Independent of the library's loader: every key is read by its name in the catalog files
(schemas/*.schema.json describe them), degrees become radians with this module's own factor,
and nothing is range-checked beyond what the reference itself needs (the tools' checks are
tested elsewhere). SI throughout (share/doc/model.md section 1): m, N, Pa, rad.
"""
import hashlib
import json
import math
import os
from dataclasses import dataclass, field
from typing import Optional

RAD_PER_DEG = math.pi / 180.0  # the one degree conversion of the reference
PA_PER_BAR = 1.0e5


def read_json(path):
    """A catalog file as a dict; duplicate keys are an error (the tools refuse them too)."""
    def no_duplicates(pairs):
        seen = {}
        for key, value in pairs:
            if key in seen:
                raise ValueError("%s: duplicate key %r" % (path, key))
            seen[key] = value
        return seen

    with open(path, encoding="utf-8") as f:
        return json.load(f, object_pairs_hook=no_duplicates)


def sha256_of(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def catalog_path(source_dir, kind, name):
    """A file path, or a shipped catalog id: soils/ID.json, tractors/ID.json, share/bench/ID.json."""
    if os.sep in name or name.endswith(".json"):
        return name
    folder = {"soil": "soils", "tractor": "tractors", "bench": os.path.join("share", "bench")}[kind]
    return os.path.join(source_dir, folder, name + ".json")


@dataclass
class Soil:
    id: str
    name: str
    rigid: bool
    mu: float                      # friction coefficient (Eq. 3.12)
    f_r: Optional[float] = None    # rolling-resistance coefficient, rigid surfaces only
    rho_a: float = 0.0             # unit weight, N/m^3, used without g (model.md section 1)
    n: float = 0.0                 # Bekker sinkage exponent
    k_c: float = 0.0               # N/m^(n+1)
    k_phi: float = 0.0             # N/m^(n+2)
    c: float = 0.0                 # cohesion, Pa
    phi: float = 0.0               # internal friction angle, rad
    path: str = ""

    def with_values(self, **changes):
        """A copy with some parameters replaced (soil-sinkage's filter columns)."""
        data = dict(self.__dict__)
        data.update(changes)
        return Soil(**data)


# soil-sinkage's filter-mode columns -> the reference's field and its conversion to SI.
FILTER_COLUMNS = {
    "friction_coefficient": ("mu", 1.0),
    "n": ("n", 1.0),
    "k_c": ("k_c", 1.0),
    "k_phi": ("k_phi", 1.0),
    "cohesion_Pa": ("c", 1.0),
    "friction_angle_deg": ("phi", RAD_PER_DEG),
    "unit_weight_N_per_m3": ("rho_a", 1.0),
}


def load_soil(path):
    d = read_json(path)
    if d["surface"] == "rigid":
        return Soil(id=d["id"], name=d["name"], rigid=True, mu=float(d["friction_coefficient"]),
                    f_r=float(d["rolling_resistance_coefficient"]), path=path)
    return Soil(id=d["id"], name=d["name"], rigid=False, mu=float(d["friction_coefficient"]),
                rho_a=float(d["unit_weight_N_per_m3"]), n=float(d["n"]), k_c=float(d["k_c"]),
                k_phi=float(d["k_phi"]), c=float(d["cohesion_Pa"]),
                phi=float(d["friction_angle_deg"]) * RAD_PER_DEG, path=path)


@dataclass
class Linkage:
    a: float       # steering arm OA (the crank), m
    l: float       # tie rod AB (the paper's b in Eq. 3.3-3.5), m
    h: float       # offset of the cylinder axis from the kingpin, m (Eq. 3.2)
    alpha0: float  # crank angle straight ahead, rad


@dataclass
class Tractor:
    id: str
    name: str
    front_axle_load: float  # N (Table 4.2)
    b: float                # tyre width, m
    r: float                # tyre radius, m
    e: float                # kingpin offset at the ground, m
    delta: float            # kingpin angle, rad
    linkage: Linkage = field(default=None)
    path: str = ""
    p_i: float = None       # inflation pressure, Pa (model.md section 11; optional in a catalog)
    p_c: float = None       # carcass stiffness pressure, Pa


def load_tractor(path):
    d = read_json(path)
    k = d["steering_linkage"]
    # The reference models the paper's through-rod linkage only (model.md section 3); the
    # trapezoids of section 13 are checked elsewhere (tests/kinematics, the 40-digit reference
    # of axle-kin's sweeps). Refuse them by name instead of reading a through-rod answer into them.
    linkage_type = k.get("type", "through-rod")
    if linkage_type != "through-rod":
        raise ValueError("%s: /steering_linkage/type is %r; the reference models the through-rod "
                         "linkage only (model.md section 3)" % (path, linkage_type))
    return Tractor(id=d["id"], name=d["name"], front_axle_load=float(d["front_axle_load_N"]),
                   b=float(d["tyre"]["width_m"]), r=float(d["tyre"]["radius_m"]),
                   e=float(d["kingpin_offset_m"]),
                   delta=float(d["kingpin_angle_deg"]) * RAD_PER_DEG,
                   linkage=Linkage(a=float(k["crank_length_m"]), l=float(k["tie_rod_length_m"]),
                                   h=float(k["cylinder_axis_offset_m"]),
                                   alpha0=float(k["straight_ahead_crank_angle_deg"]) * RAD_PER_DEG),
                   path=path,
                   p_i=float(d["tyre"]["inflation_pressure_Pa"]) if "inflation_pressure_Pa" in d["tyre"] else None,
                   p_c=float(d["tyre"]["carcass_stiffness_pressure_Pa"])
                   if "carcass_stiffness_pressure_Pa" in d["tyre"] else None)


def annulus_area(cylinder):
    """A through-rod cylinder: both chambers have the annulus pi/4 (D^2 - d^2) (model.md section 2)."""
    if not cylinder["through_rod"]:
        raise ValueError("the reference models through-rod cylinders only")
    D, d = float(cylinder["bore_m"]), float(cylinder["rod_m"])
    return math.pi / 4.0 * (D * D - d * d)


@dataclass
class Bench:
    id: str
    displacement: float       # steering unit, m^3 per steering-wheel turn
    steering_area: float      # m^2
    stroke: float             # steering cylinder stroke, m
    load_area: float          # load cylinder, m^2
    pressure_limit: float     # Pa
    path: str = ""


def load_bench(path):
    d = read_json(path)
    return Bench(id=d["id"], displacement=float(d["steering_unit"]["displacement_m3_per_rev"]),
                 steering_area=annulus_area(d["steering_cylinder"]),
                 stroke=float(d["steering_cylinder"]["stroke_m"]),
                 load_area=annulus_area(d["load_cylinder"]),
                 pressure_limit=float(d["pressure_limit_Pa"]), path=path)
