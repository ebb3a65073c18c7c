#include "dutycycle/terramechanics/transient/normal_stress_resistance.hpp"

namespace dutycycle {

NormalStressResistance normal_stress_resistance(const TreadLattice& t, const std::vector<double>& stress,
                                                int first, int end) {
  const int intervals = t.nodes - 1;
  if (end < 0) end = intervals;
  NormalStressResistance out;
  for (int row = 0; row < t.rows; ++row) {
    const double* sigma = &stress[std::size_t(row) * intervals];
    double force = 0.0;
    // Horizontal part per interval: σ̄·(rise_{j+1} − rise_j), positive ahead of the axle (the
    // rise grows forward), negative behind.
    for (int j = first; j < end; ++j) force += sigma[j] * (t.rise[j + 1] - t.rise[j]);
    force *= t.row_width_m;
    out.force_N += force;
    out.y_moment_Nm += t.row_y[row] * force;
  }
  return out;
}

}  // namespace dutycycle
