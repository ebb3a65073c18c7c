#include "dutycycle/terramechanics/sinkage_terms.hpp"

#include <cmath>

namespace dutycycle {

double kingpin_ground_offset_m(const Tractor& tractor, double sinkage_m) {
  return tractor.kingpin_offset_m + (tractor.tyre.radius_m - sinkage_m) * std::tan(tractor.kingpin_angle_rad);
}

double lift_amplitude_Nm(ModelPreset preset, double W, double d, double delta) {
  return preset == ModelPreset::paper ? W * d * std::sin(2.0 * delta) : W * d * std::sin(2.0 * delta) / 2.0;
}

double compaction_resistance_N(double b, double k, double z, double n) {
  return b * k * std::pow(z, n + 1.0) / (n + 1.0);
}

}  // namespace dutycycle
