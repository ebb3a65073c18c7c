// The actuator's end stops (model.md §3, §13): the clamp at both stops, the rounding slack,
// positions that are not positions. Each stop is checked on its own side, since a clamp that
// lost its sign would still pass a test of the +u stop alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "dutycycle/core/error.hpp"
#include "dutycycle/kinematics/end_stops.hpp"

using namespace dutycycle;

TEST_CASE("end stops: a demand beyond either stop rests on that stop", "[end_stops]") {
  const EndStops symmetric(0.2);      // ±0.1 m
  const EndStops locks(-0.07, 0.11);  // a trapezoid's uneven locks
  for (const auto* stops : {&symmetric, &locks}) {
    bool beyond = false;
    // Exact equality: the clamp returns the stop itself, no arithmetic on it.
    CHECK(stops->clamp(stops->u_max_m() + 0.05, beyond) == stops->u_max_m());
    CHECK(beyond);
    CHECK(stops->clamp(stops->u_min_m() - 0.05, beyond) == stops->u_min_m());
    CHECK(beyond);
    CHECK(stops->clamp(0.5 * stops->u_min_m(), beyond) == 0.5 * stops->u_min_m());
    CHECK_FALSE(beyond);
    // A rounding hair (1e-13 relative) past a stop is the stop, and not a demand beyond it.
    CHECK(stops->clamp(stops->u_min_m() * (1 + 1e-13), beyond) == stops->u_min_m());
    CHECK_FALSE(beyond);
    CHECK(stops->reach(stops->u_max_m() * (1 + 1e-13)));
    CHECK_FALSE(stops->reach(stops->u_max_m() * (1 + 1e-9)));
    CHECK_FALSE(stops->reach(stops->u_min_m() * (1 + 1e-9)));
  }
  CHECK(symmetric.u_min_m() == -0.1);
  CHECK(symmetric.half_stroke_m() == 0.1);
}

TEST_CASE("end stops: NaN and infinity are no positions, and require names u", "[end_stops]") {
  const EndStops stops(0.2);
  CHECK_FALSE(stops.reach(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(stops.reach(-std::numeric_limits<double>::infinity()));
  CHECK_NOTHROW(stops.require(-0.1));
  CHECK_THROWS_WITH(stops.require(-0.15), Catch::Contains("u = -0.15 m is beyond the end stops"));
  CHECK_THROWS_WITH(EndStops(-0.07, 0.11).require(0.2), Catch::Contains("-0.07 <= u <= 0.11 m"));
}
