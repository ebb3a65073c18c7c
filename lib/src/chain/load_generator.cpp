#include "dutycycle/chain/load_generator.hpp"

namespace dutycycle {

std::string to_string(Valve valve) {
  switch (valve) {
    case Valve::A: return "A";
    case Valve::B: return "B";
    case Valve::none: break;
  }
  return "-";
}

LoadSetPoint load_set_point(const Bench& bench, double force_N, double u_dot) {
  LoadSetPoint p;
  if (u_dot == 0.0) return p;  // no flow through either valve
  const double direction = u_dot > 0 ? 1.0 : -1.0;
  p.valve = u_dot > 0 ? Valve::A : Valve::B;
  p.resisting_force_N = direction * force_N;
  // The load cylinder's chamber that resists this direction (a differential one's differ).
  const double delta_p = load_pressure_Pa(p.resisting_force_N, bench.load_area_m2(u_dot > 0 ? 1 : -1));
  if (delta_p < 0) {
    p.passive_limited = true;
    p.delta_p_Pa = 0.0;
  } else if (delta_p > bench.pressure_limit_Pa) {
    p.bench_limited = true;
    p.delta_p_Pa = bench.pressure_limit_Pa;
  } else {
    p.delta_p_Pa = delta_p;
  }
  return p;
}

}  // namespace dutycycle
