#pragma once
// The soil's normal stress under a rigid tread with memory (model.md §14; Chrono SCM's law):
// Bekker loading of virgin soil, elastic unloading and reloading below the deepest it was pressed.
//   loading,   z_t > z_p:  σ = k·z_t^n
//   otherwise, z_t ≤ z_p:  σ = max(0, k·z_p^n − K_e·(z_p − z_t))
// z_t the tread's depth, z_p the plastic sinkage (the deepest the soil has been pressed), k = C/r^n
// of §5 for this wheel, K_e the elastic unloading modulus. σ is continuous where the two meet.

namespace dutycycle {

struct SoilLoadingLaw {
  double modulus = 0.0;                     ///< k, Pa/m^n: C of §5 divided by r^n
  double exponent_n = 0.0;                  ///< n
  double unloading_modulus_Pa_per_m = 0.0;  ///< K_e
};

/// σ (Pa) at a point, per area projected on the ground.
double normal_stress_Pa(const SoilLoadingLaw& law, double tread_depth_m, double plastic_sinkage_m);

/// The mean stress over an interval along which z_t and z_p vary linearly between its ends a
/// and b, and its derivative in the sinkage s (which moves z_t at both ends by ds). Where the
/// tread loads (z_t > z_p at the midpoint, or virgin soil) the mean of k·max(z, 0)^n over the
/// linear z_t in closed form, k·(u^(n+1) − v^(n+1))/((n+1)(z_a − z_b)), u, v = max(z_{a,b}, 0): a
/// contact edge that crosses the interval moves the integral smoothly (a stress that rises to
/// 0.4·k within a fraction of a millimetre for n = 0.11 would otherwise lock the balance onto the
/// depth at which a new point touches, model.md §14's numerics). Elsewhere the same mean of
/// k·z_p^n less K_e times the mean gap z_p − z_t, clipped at 0: the two meet where z_t = z_p.
struct IntervalStress {
  double sigma_Pa = 0.0;
  double dsigma_ds = 0.0;  ///< Pa/m
  bool loading = false;
};
IntervalStress interval_stress(const SoilLoadingLaw& law, double tread_depth_a, double tread_depth_b,
                               double plastic_a, double plastic_b);

/// max(z, 0)^n: the power the means below share between the intervals that meet at a node.
double positive_power(double z, double n);

/// The closed-form mean of k·max(z, 0)^n over z linear from a to b and its derivative in a shift
/// of both, from the ends' powers a_pow = positive_power(a, n), b_pow = positive_power(b, n)
/// (interval_stress's loading mean: a caller that evaluates many intervals computes each node's
/// power once).
void power_mean(double k, double n, double a, double b, double a_pow, double b_pow, double& mean,
                double& slope);

}  // namespace dutycycle
