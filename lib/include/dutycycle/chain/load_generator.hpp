#pragma once
// The bench's hydraulic load generator (model.md §7): a load cylinder coupled rod to rod with
// the steering cylinder, short-circuited through the relief valve of the active direction.
#include <string>

#include "dutycycle/model/bench.hpp"

namespace dutycycle {

enum class Valve { none, A, B };  ///< A is active while the rod moves toward +u, B toward −u
std::string to_string(Valve valve);

struct LoadSetPoint {
  Valve valve = Valve::none;
  double resisting_force_N = 0.0;  ///< sgn(u̇)·F as the model asks it, may be < 0
  double delta_p_Pa = 0.0;         ///< the set-point after the passive and bench limits
  bool passive_limited = false;    ///< the model asked for an assisting force: set to 0
  bool bench_limited = false;      ///< above the bench's pressure limit: clamped to it
};

/// Δp = F_resist/A_load with F_resist = sgn(u̇)·F; F is the actuator force toward +u, A_load the
/// load cylinder's area that resists that direction (Bench::load_area_m2, model.md §13). A passive
/// generator cannot assist the motion (F_resist < 0 gives 0, flagged); a set-point above the
/// bench's limit is clamped to it (flagged). With the rod at rest no valve is active.
LoadSetPoint load_set_point(const Bench& bench, double force_N, double u_dot_m_per_s);

/// Δp = F/A (model.md §7): the pressure a load cylinder of area `area_m2` needs to resist
/// `force_N`, and the force a pressure gives.
constexpr double load_pressure_Pa(double force_N, double area_m2) { return force_N / area_m2; }
constexpr double load_force_N(double pressure_Pa, double area_m2) { return pressure_Pa * area_m2; }

}  // namespace dutycycle
