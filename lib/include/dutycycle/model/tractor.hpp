#pragma once
// A tractor's front axle from the catalog (paper Table 4.2; linkage of model.md §2–3, §13).
#include <optional>
#include <string>

#include "dutycycle/model/trapezoid_linkages.hpp"

namespace dutycycle {

struct Tyre {
  double width_m = 0.0;   ///< b (Eq. 3.7–3.18)
  double radius_m = 0.0;  ///< r
  /// p_i and p_c of the flexible tyre (model.md §11); optional in a catalog, needed only when the
  /// flexible tyre is asked for.
  std::optional<double> inflation_pressure_Pa;
  std::optional<double> carcass_stiffness_pressure_Pa;
};

/// Sane upper limits of the tyre pressures (model.md §11): tractor tyres run at 0.8–2.4 bar and
/// truck tyres at about 9 bar, so above 10 bar a value is a unit slip (kPa for Pa), not a tyre;
/// a carcass that carries more than 5 bar on its own is no pneumatic tyre.
inline constexpr double max_inflation_pressure_Pa = 10e5;
inline constexpr double max_carcass_stiffness_pressure_Pa = 5e5;

/// "" if 0 < value ≤ the key's maximum (and finite), else what was expected ("expected a pressure
/// in ..."); `key` is inflation_pressure_Pa or carcass_stiffness_pressure_Pa.
std::string tyre_pressure_problem(const std::string& key, double value_Pa);
/// Error(data) "WHERE: KEY = VALUE: expected ..." where tyre_pressure_problem finds one.
void check_tyre_pressure(const std::string& key, double value_Pa, const std::string& where);

/// Planar slider-crank of one side, in that side's frame (model.md §3).
struct SteeringLinkage {
  double crank_length_m = 0.0;                  ///< a = OA
  double tie_rod_length_m = 0.0;                ///< l = AB (the paper's b in Eq. 3.3–3.5)
  double cylinder_axis_offset_m = 0.0;          ///< h (Eq. 3.2)
  double straight_ahead_crank_angle_rad = 0.0;  ///< α0 (the paper's ∠AOG = π/2)
  bool representative = true;                   ///< true while the paper publishes no real linkage
};

struct Tractor {
  std::string id;
  std::string name;
  double front_axle_load_N = 0.0;  ///< Table 4.2 "weight on front"
  Tyre tyre;
  double kingpin_offset_m = 0.0;   ///< e (Eq. 3.17)
  double kingpin_angle_rad = 0.0;  ///< δ (Eq. 3.1, 3.17)
  /// The catalog's steering_linkage.type (model.md §13); exactly the matching linkage is set.
  LinkageType linkage_type = LinkageType::through_rod;
  SteeringLinkage linkage;  ///< through-rod (model.md §3)
  std::optional<SingleCylinderLinkage> single_cylinder;
  std::optional<TwinCylinderLinkage> twin_cylinder;
  /// ℓ, rear axle to front axle: the Ackermann condition (model.md §13) and the transient
  /// preset's vehicle (§10); optional in a catalog.
  std::optional<double> wheelbase_m;
  /// t, between the kingpins' ground points (model.md §10); optional, needed by the transient
  /// preset.
  std::optional<double> front_track_m;
};

/// Physical-sense checks beyond the schema; `where` prefixes messages (the catalog file).
void check_tractor(const Tractor& tractor, const std::string& where);

}  // namespace dutycycle
