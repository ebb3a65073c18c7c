#pragma once
// The flexible tyre (model.md §11): Bekker's criterion on the rigid wheel's peak pressure, the
// flat patch b × L_f at the ground pressure p_g = p_i + p_c, and every torque term over it.
#include <optional>
#include <string>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"

namespace dutycycle {

/// `rigid`: the paper's wheel (model.md §5–6). `flexible`: the tyre flattens where the ground is
/// firmer than the tyre (model.md §11), and behaves as rigid elsewhere.
enum class TyreModel { rigid, flexible };
std::string to_string(TyreModel model);

/// p_g = p_i + p_c (Bekker, Wong): the ground pressure under a flattened tyre.
double ground_pressure_Pa(double inflation_pressure_Pa, double carcass_stiffness_pressure_Pa);

/// Bekker's criterion: the tyre flattens if p_g is below the rigid wheel's peak pressure
/// σ_max = σ(0) (`rigid.peak_pressure_Pa`, with C as §5 used it); on a rigid surface always.
bool tyre_flattens(const ContactSolution& rigid, double ground_pressure_Pa);

/// The flat part of a flattened tyre, |x| ≤ L_f/2, |y| ≤ b/2, at the uniform pressure p_g.
struct FlatPatch {
  double wheel_load_N = 0.0;          ///< W, carried by the flat part alone (Bekker's simplification)
  double ground_pressure_Pa = 0.0;    ///< p_g
  double width_m = 0.0;               ///< b
  double length_m = 0.0;              ///< L_f = W/(b·p_g)
  double sinkage_m = 0.0;             ///< z_0 = (p_g/k)^(1/n), k = k_c/b + k_φ; 0 on a rigid surface
  double chord_half_angle_rad = 0.0;  ///< asin(L_f/2r): the patch as a chord of the undeformed tyre
  bool rigid_surface = false;
};

/// The flat patch of a tyre carrying W at the ground pressure p_g. Error(data), prefixed with
/// `where`, if W or p_g is not positive and finite, if L_f is not shorter than the tyre's
/// diameter (the tyre would sit on its rim), or if the soil cannot carry p_g above the axle.
FlatPatch solve_flat_patch(const Soil& soil, const Tyre& tyre, double wheel_load_N, double ground_pressure_Pa,
                           const std::string& where = "");

/// The contact a tyre makes.
struct TyreContact {
  TyreModel model = TyreModel::rigid;        ///< the model asked for
  std::optional<double> ground_pressure_Pa;  ///< p_g; set for the flexible model only
  ContactSolution rigid;                     ///< the rigid wheel (model.md §5): σ_max is its peak
  std::optional<FlatPatch> flat;             ///< set where the flexible tyre flattens
};

/// The rigid wheel (solve_contact); with a ground pressure (the flexible model) Bekker's
/// criterion and, where the tyre flattens, its flat patch.
TyreContact solve_tyre_contact(const Soil& soil, const Tyre& tyre, const ContactRequest& request,
                               const std::optional<double>& ground_pressure_Pa,
                               const std::string& where = "");

/// The contact used, in the rigid contact's terms (what soil-sinkage reports): the rigid wheel,
/// or the flat patch as a uniform pressure C = p_g (n = 0) over L = L_f, θs = asin(L_f/2r),
/// zs = z_0. Not an input of compute_torque_terms, whose integrals run along the arc.
ContactSolution contact_used(const TyreContact& contact);

/// ∫∫ |x| dx dy over the rectangle [x1, x2] × [y1, y2]: the paper's longitudinal lever.
double rectangle_abs_x_integral(double x1, double x2, double y1, double y2);

/// ∫∫ √(x² + y²) dx dy over the rectangle [x1, x2] × [y1, y2] in closed form: the 2-D lever
/// about the origin (the contact centre, or the kingpin's ground point).
double rectangle_distance_integral(double x1, double x2, double y1, double y2);

/// The torque terms over the flat patch (model.md §11), in the rigid terms' conventions
/// (TorqueTerms, hub_torque_Nm unchanged): τ = min(μ p_g, c + p_g tan φ) uniform (μ p_g on a
/// rigid surface) times the preset's lever over the rectangle; bulldozing in vertical strips at
/// the constant depth z_0 for both presets, M_bu = R_b(z_0)·L_f²/4; compaction resistance
/// b·k·z_0^(n+1)/(n+1) (f_r·W on a rigid surface); d and the lift with z_0.
TorqueTerms flat_patch_torque_terms(const Soil& soil, const Tractor& tractor, const FlatPatch& patch,
                                    const TorqueOptions& options);

/// The torque terms of the contact the tyre makes: compute_torque_terms on the rigid wheel's
/// contact, flat_patch_torque_terms on a flat patch.
TorqueTerms tyre_torque_terms(const Soil& soil, const Tractor& tractor, const TyreContact& contact,
                              const TorqueOptions& options);

}  // namespace dutycycle
