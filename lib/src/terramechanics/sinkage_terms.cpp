#include "dutycycle/terramechanics/sinkage_terms.hpp"

#include <cmath>
#include <limits>

namespace dutycycle {
namespace {

/// tan δ and sin 2δ of the last kingpin angle: a filter or a chain keeps one tractor, so the two
/// libm calls are paid once per tractor, not per row (the same bits as calling them each time).
struct KingpinTrig {
  double tan_delta;
  double sin_2delta;
};

const KingpinTrig& kingpin_trig(double delta) {
  thread_local double last_delta = std::numeric_limits<double>::quiet_NaN();
  thread_local KingpinTrig trig{0.0, 0.0};
  if (!(delta == last_delta)) {
    last_delta = delta;
    trig = {std::tan(delta), std::sin(2.0 * delta)};
  }
  return trig;
}

}  // namespace

double kingpin_ground_offset_m(const Tractor& tractor, double sinkage_m) {
  return tractor.kingpin_offset_m +
         (tractor.tyre.radius_m - sinkage_m) * kingpin_trig(tractor.kingpin_angle_rad).tan_delta;
}

double lift_amplitude_Nm(ModelPreset preset, double W, double d, double delta) {
  const double sin_2delta = kingpin_trig(delta).sin_2delta;
  return preset == ModelPreset::paper ? W * d * sin_2delta : W * d * sin_2delta / 2.0;
}

double compaction_resistance_N(double b, double sigma_z, double z, double n) {
  return b * sigma_z * z / (n + 1.0);
}

}  // namespace dutycycle
