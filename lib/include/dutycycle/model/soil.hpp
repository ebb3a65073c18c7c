#pragma once
// A soil or rigid surface from the catalog (paper Table 4.1; model.md §1–2). SI throughout.
#include <optional>
#include <string>

namespace dutycycle {

struct Soil {
  std::string id;
  std::string name;
  bool rigid = false;                 ///< asphalt: no sinkage, no soil failure (model.md §2)
  double friction_coefficient = 0.0;  ///< μ_s, tyre–ground sliding friction (Eq. 3.12)

  // Deformable soils only (Bekker Eq. 3.7, Mohr–Coulomb Eq. 3.12, Hegedus Eq. 3.16).
  double n = 0.0;                     ///< sinkage exponent, dimensionless
  double k_c = 0.0;                   ///< cohesive modulus, N/m^(n+1)
  double k_phi = 0.0;                 ///< frictional modulus, N/m^(n+2)
  double cohesion_Pa = 0.0;           ///< c
  double friction_angle_rad = 0.0;    ///< φ (catalog stores degrees)
  double unit_weight_N_per_m3 = 0.0;  ///< ρ_a, a unit weight: used without g

  // Rigid surfaces only.
  double rolling_resistance_coefficient = 0.0;  ///< f_r, extended preset (model.md §6)

  /// K_s, the Janosi–Hanamoto shear-deformation modulus (model.md §10; on a rigid surface the
  /// tread's own tangential compliance); optional in a catalog, needed by the transient preset.
  std::optional<double> shear_deformation_modulus_m;

  /// K_e, the elastic unloading modulus of SCM's loading/unloading law (model.md §14): optional in
  /// a catalog, needed by the transient preset on a deformable soil.
  std::optional<double> elastic_unloading_modulus_Pa_per_m;
};

/// Sane range of K_s: Wong's values run from a few millimetres (compacted clay) to a few
/// centimetres (loose sand); a metre is a unit slip (mm for m), not a soil.
inline constexpr double max_shear_deformation_modulus_m = 1.0;

/// Sane range of K_e (model.md §14): below 1e5 Pa/m a tyre's 100 kPa would rebound a metre, no
/// soil; above 1e15 Pa/m the rebound is below 1e-10 m, rigid in every respect (the K_e → ∞ limit
/// is tested at 1e14). Chrono SCM's examples use 4e7 to 4e8 Pa/m.
inline constexpr double min_elastic_unloading_modulus_Pa_per_m = 1e5;
inline constexpr double max_elastic_unloading_modulus_Pa_per_m = 1e15;

/// The catalog keys of the deformable-soil parameters, in catalog order. Filter mode accepts
/// exactly these as column names.
inline constexpr const char* soil_parameter_keys[] = {
    "friction_coefficient", "n", "k_c", "k_phi", "cohesion_Pa", "friction_angle_deg", "unit_weight_N_per_m3"};

/// True for the keys only a deformable soil has (all of soil_parameter_keys but
/// friction_coefficient).
bool is_deformable_soil_parameter(const std::string& key);

/// Sets a parameter by its catalog key (friction_angle_deg in degrees, the rest SI).
/// Throws Error(data) for an unknown key or one a rigid surface does not have.
void set_soil_parameter(Soil& soil, const std::string& key, double value);

/// Physical-sense checks beyond the schema; `where` prefixes messages (file or file:line).
void check_soil(const Soil& soil, const std::string& where);

}  // namespace dutycycle
