#include "dutycycle/terramechanics/transient/soil_loading_law.hpp"

#include <algorithm>
#include <cmath>

namespace dutycycle {
double positive_power(double z, double n) { return z > 0.0 ? std::pow(z, n) : 0.0; }

/// In closed form, k·(u^(n+1) − v^(n+1))/((n+1)(a − b)) with u, v = max(a, 0), max(b, 0); where it
/// cancels (|a − b| ≤ 1e-6·max) the midpoint, within n(n − 1)/24·(gap/z)² < 1e-13.
void power_mean(double k, double n, double a, double b, double pu, double pv, double& mean, double& slope) {
  mean = slope = 0.0;
  if (a <= 0.0 && b <= 0.0) return;
  const double hi = std::max(a, b), gap = std::abs(a - b);
  if (gap <= 1e-6 * hi) {
    const double m = 0.5 * (a + b), p = std::pow(m, n);
    mean = k * p;
    slope = n * k * p / m;
    return;
  }
  const double u = std::max(a, 0.0), v = std::max(b, 0.0);
  mean = k * (u * pu - v * pv) / ((n + 1.0) * (a - b));
  slope = k * (pu - pv) / (a - b);
}

namespace {

/// power_mean with the ends' powers computed here.
void power_mean_of(double k, double n, double a, double b, double& mean, double& slope) {
  power_mean(k, n, a, b, positive_power(a, n), positive_power(b, n), mean, slope);
}

}  // namespace

double normal_stress_Pa(const SoilLoadingLaw& law, double zt, double zp) {
  if (zt > zp) return zt > 0.0 ? law.modulus * std::pow(zt, law.exponent_n) : 0.0;
  if (!(zp > 0.0)) return 0.0;
  return std::max(0.0,
                  law.modulus * std::pow(zp, law.exponent_n) - law.unloading_modulus_Pa_per_m * (zp - zt));
}

IntervalStress interval_stress(const SoilLoadingLaw& law, double za, double zb, double pa, double pb) {
  const double zm = 0.5 * (za + zb), pm = 0.5 * (pa + pb);
  IntervalStress out;
  // Virgin soil (z_p ≤ 0) loads wherever the tread reaches it, also over the part of an interval
  // whose midpoint lies above the surface (a contact edge inside it).
  if (zm > pm || !(pm > 0.0)) {
    out.loading = true;
    power_mean_of(law.modulus, law.exponent_n, za, zb, out.sigma_Pa, out.dsigma_ds);
    return out;
  }
  // Unloading: the mean of k·z_p^n (so that where the tread meets z_p it is the loading mean)
  // less K_e times the mean gap, which is linear.
  double held, unused;
  power_mean_of(law.modulus, law.exponent_n, pa, pb, held, unused);
  const double sigma = held - law.unloading_modulus_Pa_per_m * (pm - zm);
  if (sigma > 0.0) {
    out.sigma_Pa = sigma;
    out.dsigma_ds = law.unloading_modulus_Pa_per_m;
  }
  return out;
}

}  // namespace dutycycle
