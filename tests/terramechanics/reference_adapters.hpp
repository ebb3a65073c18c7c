#pragma once
// The reference model's inputs for a case the library also runs, and the helpers the reference
// tests (and the benchmarks' accuracy counter) share.
//
// The reference reads the catalogs itself (reference_catalog.hpp: nlohmann::json, its own SI
// conversion in long double). A test loads the library's Soil or Tractor with the library's
// loader, may change some of its fields on purpose (a lower cohesion, a larger wheel), and asks
// to_ref() for the reference's version of the same case. to_ref() then starts from the
// reference's own reading of the catalog named by the struct's id and takes from the struct only
// the fields the test changed, which it recognises by comparing with a fresh library load of
// that catalog. So no catalog value reaches the reference through the library's loader: if the
// loader misread a key or a unit, the field still equals the fresh load, the reference keeps its
// own reading, and the comparison fails. A struct without an id (built by hand) is the test's
// own input and is copied as is.
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>

#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "terramechanics/reference_catalog.hpp"
#include "terramechanics/reference_model.hpp"

namespace reference_adapters {

using ld = long double;

/// The source tree that holds soils/, tractors/ and share/bench/.
inline std::string catalog_root() {
#if defined(DUTYCYCLE_TEST_DATA_DIR)
  return DUTYCYCLE_TEST_DATA_DIR;
#elif defined(DUTYCYCLE_BENCH_DATA_DIR)
  return DUTYCYCLE_BENCH_DATA_DIR;
#else
#error "reference_adapters.hpp needs DUTYCYCLE_TEST_DATA_DIR or DUTYCYCLE_BENCH_DATA_DIR"
#endif
}
inline std::string soil_path(const std::string& id) { return catalog_root() + "/soils/" + id + ".json"; }
inline std::string tractor_path(const std::string& id) {
  return catalog_root() + "/tractors/" + id + ".json";
}
inline std::string bench_path(const std::string& id) {
  return catalog_root() + "/share/bench/" + id + ".json";
}

/// The library's view of a catalog (for the library side of a comparison).
inline dutycycle::Soil soil_named(const std::string& id) { return dutycycle::load_soil(soil_path(id)); }
inline dutycycle::Tractor tractor_named(const std::string& id) {
  return dutycycle::load_tractor(tractor_path(id));
}

/// The reference's own reading of a catalog, cached per id.
inline const dutycycle_ref::Soil& ref_soil_named(const std::string& id) {
  static std::map<std::string, dutycycle_ref::Soil> cache;
  auto it = cache.find(id);
  if (it == cache.end()) it = cache.emplace(id, dutycycle_ref::read_soil(soil_path(id))).first;
  return it->second;
}
inline const dutycycle_ref::CatalogTractor& ref_tractor_named(const std::string& id) {
  static std::map<std::string, dutycycle_ref::CatalogTractor> cache;
  auto it = cache.find(id);
  if (it == cache.end()) it = cache.emplace(id, dutycycle_ref::read_tractor(tractor_path(id))).first;
  return it->second;
}

namespace detail {
/// The reference's value of one field: its own reading, unless the test changed the library's
/// struct there (it differs from a fresh library load of the same catalog).
inline ld field(double in_struct, double as_loaded, ld own_reading) {
  return in_struct == as_loaded ? own_reading : ld(in_struct);
}
}  // namespace detail

inline dutycycle_ref::Soil to_ref(const dutycycle::Soil& s) {
  if (s.id.empty()) {
    dutycycle_ref::Soil r;
    r.rigid = s.rigid;
    r.mu = s.friction_coefficient;
    r.n = s.rigid ? 0 : s.n;
    r.k_c = s.k_c;
    r.k_phi = s.k_phi;
    r.c = s.cohesion_Pa;
    r.phi = s.friction_angle_rad;
    r.rho = s.unit_weight_N_per_m3;
    r.f_r = s.rolling_resistance_coefficient;
    return r;
  }
  static std::map<std::string, dutycycle::Soil> loaded;
  if (!loaded.count(s.id)) loaded.emplace(s.id, soil_named(s.id));
  const dutycycle::Soil& l = loaded.at(s.id);
  dutycycle_ref::Soil r = ref_soil_named(s.id);
  if (s.rigid != l.rigid) throw std::logic_error("to_ref: a test cannot change a catalog's surface kind");
  r.mu = detail::field(s.friction_coefficient, l.friction_coefficient, r.mu);
  r.n = s.rigid ? 0 : detail::field(s.n, l.n, r.n);
  r.k_c = detail::field(s.k_c, l.k_c, r.k_c);
  r.k_phi = detail::field(s.k_phi, l.k_phi, r.k_phi);
  r.c = detail::field(s.cohesion_Pa, l.cohesion_Pa, r.c);
  r.phi = detail::field(s.friction_angle_rad, l.friction_angle_rad, r.phi);
  r.rho = detail::field(s.unit_weight_N_per_m3, l.unit_weight_N_per_m3, r.rho);
  r.f_r = detail::field(s.rolling_resistance_coefficient, l.rolling_resistance_coefficient, r.f_r);
  return r;
}

inline dutycycle_ref::Wheel to_ref(const dutycycle::Tractor& t) {
  if (t.id.empty()) return {t.tyre.width_m, t.tyre.radius_m, t.kingpin_offset_m, t.kingpin_angle_rad};
  static std::map<std::string, dutycycle::Tractor> loaded;
  if (!loaded.count(t.id)) loaded.emplace(t.id, tractor_named(t.id));
  const dutycycle::Tractor& l = loaded.at(t.id);
  dutycycle_ref::Wheel w = ref_tractor_named(t.id).wheel;
  w.b = detail::field(t.tyre.width_m, l.tyre.width_m, w.b);
  w.r = detail::field(t.tyre.radius_m, l.tyre.radius_m, w.r);
  w.e = detail::field(t.kingpin_offset_m, l.kingpin_offset_m, w.e);
  w.delta = detail::field(t.kingpin_angle_rad, l.kingpin_angle_rad, w.delta);
  return w;
}

/// 20 significant digits, for messages.
inline std::string digits20(ld v) {
  std::ostringstream o;
  o << std::setprecision(20) << v;
  return o.str();
}

inline ld rel_diff(ld value, ld reference) {
  if (reference == 0) return std::fabs(value);
  return std::fabs(value - reference) / std::fabs(reference);
}

}  // namespace reference_adapters

// Relative comparison (absolute where the reference is exactly 0), both values printed to 20
// digits on failure. For Catch2 test files.
#define CHECK_REL(lib_expr, ref_expr, tol)                                                    \
  do {                                                                                        \
    const reference_adapters::ld ref_ = (ref_expr);                                           \
    const reference_adapters::ld lib_ = (lib_expr);                                           \
    const reference_adapters::ld rel_ = reference_adapters::rel_diff(lib_, ref_);             \
    INFO(#lib_expr << " = " << reference_adapters::digits20(lib_)                             \
                   << ", reference = " << reference_adapters::digits20(ref_) << ", rel diff " \
                   << reference_adapters::digits20(rel_) << " (tolerance " << (tol) << ")");  \
    CHECK(rel_ <= (tol));                                                                     \
  } while (false)
