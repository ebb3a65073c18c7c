"""The reference model assembled from catalog files: what a tool's options name, computed here.

    ref = Reference(source_dir)
    k, t = ref.contact("fertile-loam", "t4-75-4rm", preset="paper")
    case = ref.duty_case("fertile-loam", "t4-75-4rm", preset="paper")

Catalog arguments are files or shipped ids, as on the tools' command lines. Results are cached
per argument set (a contact costs ~0.1 s of mpmath).
"""
import functools

import catalogs
import dutycycle
import kinematics
import terramechanics

# model.md section 2: the paper preset puts the whole front-axle load on the modelled wheel,
# the extended preset half of it (a real axle has two wheels).
DEFAULT_LOAD_FRACTION = {"paper": 1.0, "extended": 0.5}


class Reference:
    def __init__(self, source_dir):
        self.source_dir = source_dir

    def path(self, kind, name):
        return catalogs.catalog_path(self.source_dir, kind, name)

    @functools.lru_cache(maxsize=None)
    def soil(self, name):
        return catalogs.load_soil(self.path("soil", name))

    @functools.lru_cache(maxsize=None)
    def tractor(self, name):
        return catalogs.load_tractor(self.path("tractor", name))

    @functools.lru_cache(maxsize=None)
    def bench(self, name="paper-platform"):
        return catalogs.load_bench(self.path("bench", name))

    def wheel_load(self, tractor, preset, wheel_load=None, fraction=None):
        if wheel_load is not None:
            return float(wheel_load)
        if fraction is None:
            fraction = DEFAULT_LOAD_FRACTION[preset]
        return fraction * self.tractor(tractor).front_axle_load

    def contact(self, soil, tractor, preset="paper", wheel=None, wheel_load=None, fraction=None,
                sinkage=None, soil_changes=(), inflation=None):
        """(Contact, Torques) for the options of soil-sinkage; soil_changes: ((field, SI value), ...);
        inflation: the flexible tyre's p_i in Pa ("catalog" for the tractor's), None for the rigid tyre."""
        return self._contact(soil, tractor, preset, wheel, self.wheel_load(tractor, preset, wheel_load, fraction),
                             sinkage, tuple(soil_changes), inflation)

    def tyre(self, soil, tractor, preset="paper", wheel=None, wheel_load=None, fraction=None,
             sinkage=None, soil_changes=(), inflation=None):
        """The flexible tyre's TyreOutcome for the same options (None for the rigid tyre)."""
        flexible = self._tyre(soil, tractor, self.wheel_load(tractor, preset, wheel_load, fraction), sinkage,
                              tuple(soil_changes), inflation)
        return None if flexible is None else flexible[1]

    def _soil_of(self, soil, soil_changes):
        return self.soil(soil).with_values(**dict(soil_changes)) if soil_changes else self.soil(soil)

    @functools.lru_cache(maxsize=None)
    def _tyre(self, soil, tractor, W, sinkage, soil_changes, inflation):
        if inflation is None:
            return None
        t = self.tractor(tractor)
        p_i = t.p_i if inflation == "catalog" else inflation
        return terramechanics.flexible_contact(self._soil_of(soil, soil_changes), t, W, p_i + t.p_c, sinkage)

    @functools.lru_cache(maxsize=None)
    def _contact(self, soil, tractor, preset, wheel, W, sinkage, soil_changes, inflation):
        s, t = self._soil_of(soil, soil_changes), self.tractor(tractor)
        flexible = self._tyre(soil, tractor, W, sinkage, soil_changes, inflation)
        if flexible is not None and flexible[1].flat:
            return flexible[0], terramechanics.flat_torques(s, t, flexible[0], preset, wheel)
        k = terramechanics.contact(s, t, W, sinkage)
        return k, terramechanics.torques(s, t, k, preset, wheel)

    @functools.lru_cache(maxsize=None)
    def axle(self, tractor, bench="paper-platform"):
        return kinematics.Axle(self.tractor(tractor), self.bench(bench))

    @functools.lru_cache(maxsize=None)
    def unit(self, bench="paper-platform"):
        return kinematics.SteeringUnit(self.bench(bench))

    def lock_deg(self, tractor, bench="paper-platform"):
        """The steering-wheel angle at the end stop u = stroke/2."""
        return self.unit(bench).wheel_deg_of_u(self.axle(tractor, bench).half_stroke)

    def duty_case(self, soil, tractor, preset="paper", wheel=None, wheel_load=None, fraction=None,
                  sinkage=None, bench="paper-platform", omega_eps=0.5, soil_changes=(), inflation=None):
        k, t = self.contact(soil, tractor, preset, wheel, wheel_load, fraction, sinkage, soil_changes, inflation)
        return dutycycle.Case(axle=self.axle(tractor, bench), unit=self.unit(bench), bench=self.bench(bench),
                              torques=t, contact=k, preset=preset, omega_eps=omega_eps)
