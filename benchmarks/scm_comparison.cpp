// The transient preset in the runs of the Chrono SCM comparison (model.md §10, §14): one rigid
// T6.180 wheel (0.67 × 0.48 m) under the tractor's whole front-axle load (27.8 kN), on fertile
// loam and moist heavy clay, yawing at 5°/s from rest
//   - about the contact centre (d = 0, free wheel),
//   - locked, about a kingpin 0.30 m aside,
//   - free to roll, about a kingpin 0.30 m aside,
// with the torque about the pivot (M_sh + M_roll + M_bu, without cos δ and the lift, as SCM
// reports it) and the sinkage at 1, 2, 5, 10, 20, 30°; and a towed wheel driving straight at
// 0.25, 0.5, 1 m/s: its sinkage, the normal stress's rolling resistance R and the shear's drag
// −F_sh,x over the distance driven (the drag is their sum; under scm R = 0 and the shear carries
// it all, model.md §14).
// Prints Markdown tables (model.md §14 quotes them). Nothing is fitted: the soils' catalog values.
//
// Usage: scm_comparison [--conventions paper|scm] [--rate-hz F]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <numbers>
#include <string>
#include <vector>

#include "bench_data.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/terramechanics/transient/transient_contact.hpp"

using namespace dutycycle;
using dutycycle::bench::data_dir;

namespace {

constexpr double deg = std::numbers::pi / 180.0;
const VehicleGeometry t6_geometry{2.65, 1.85};
const char* const soils[] = {"fertile-loam", "moist-heavy-clay"};

struct Setup {
  Soil soil;
  Tractor tractor;
  ContactSolution contact;
};

Setup setup(const std::string& soil_id) {
  Setup s{load_soil(data_dir + "/soils/" + soil_id + ".json"),
          load_tractor(data_dir + "/tractors/t6-180.json"),
          {}};
  s.contact = solve_contact(s.soil, s.tractor.tyre, {s.tractor.front_axle_load_N, std::nullopt});
  return s;
}

TransientModel model_of(const Setup& s, WheelFreedom wheel, double offset_m, ContactConventions conventions) {
  TransientOptions o;
  o.wheel = wheel;
  o.shear_deformation_modulus_m = s.soil.shear_deformation_modulus_m.value();
  o.omega_eps_rad_per_s = 0.5 * deg;  // dutycycle-gen's default
  o.kingpin_ground_offset_m = offset_m;
  o.conventions = conventions;
  return make_transient_model(s.soil, s.tractor, s.contact, WheelSide::right, o);
}

/// The torque about the pivot and the sinkage at each checkpoint of a yaw from rest at 5°/s.
void pivot_row(const Setup& s, const char* label, WheelFreedom wheel, double offset_m, ContactConventions c,
               double rate_hz) {
  const TransientModel m = model_of(s, wheel, offset_m, c);
  TransientState st = make_transient_state(m);
  const double yaw_rate = 5.0 * deg, dt = 1.0 / rate_hz;
  const double checkpoints[] = {1, 2, 5, 10, 20, 30};
  std::string torque, sinkage;
  TransientOutputs out = step(m, st, wheel_motion(t6_geometry, WheelSide::right, 0.0, 0.0, 0.0, 0.0), 0.0);
  const double s0 = out.sinkage_m;
  long n = 0;
  for (const double target : checkpoints) {
    const long until = std::lround(target * deg / yaw_rate * rate_hz);
    for (; n < until; ++n) {
      const double gamma = yaw_rate * dt * double(n + 1);
      out = step(m, st, wheel_motion(t6_geometry, WheelSide::right, 0.0, 0.0, gamma, yaw_rate), dt);
    }
    char cell[64];
    std::snprintf(cell, sizeof cell, " %.0f |", out.shear_Nm + out.rolling_Nm + out.bulldozing_Nm);
    torque += cell;
    std::snprintf(cell, sizeof cell, " %.2f |", 100.0 * out.sinkage_m);
    sinkage += cell;
  }
  std::printf("| %s | %s | torque N·m |%s\n", s.soil.id.c_str(), label, torque.c_str());
  std::printf("| %s | %s | sinkage cm (start %.2f) |%s\n", s.soil.id.c_str(), label, 100.0 * s0,
              sinkage.c_str());
  std::fflush(stdout);
}

/// A towed wheel driving straight from rest in its pit: sinkage, rolling resistance and the
/// shear's drag after each distance.
void towed_row(const Setup& s, double speed, ContactConventions c, double rate_hz) {
  const TransientModel m = model_of(s, WheelFreedom::rolling, 0.0, c);
  TransientState st = make_transient_state(m);
  const double dt = 1.0 / rate_hz;
  const double distances[] = {0.25, 0.5, 1, 2, 4, 8};
  const WheelMotion motion = wheel_motion(t6_geometry, WheelSide::right, speed, 0.0, 0.0, 0.0);
  step(m, st, wheel_motion(t6_geometry, WheelSide::right, 0.0, 0.0, 0.0, 0.0), 0.0);
  std::string cells;
  long n = 0;
  TransientOutputs out;
  for (const double x : distances) {
    const long until = std::lround(x / speed * rate_hz);
    bool skidded = false;
    for (; n < until; ++n) {
      out = step(m, st, motion, dt);
      skidded = skidded || out.skidding;
    }
    char cell[64];
    std::snprintf(cell, sizeof cell, " %.2f / %.2f / %.2f%s |", 100.0 * out.sinkage_m,
                  1e-3 * out.rolling_resistance_N, -1e-3 * out.shear_force_x_N, skidded ? " (skids)" : "");
    cells += cell;
  }
  std::printf("| %s | %.2f m/s |%s\n", s.soil.id.c_str(), speed, cells.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) try {
  ContactConventions conventions = ContactConventions::paper;
  double rate_hz = 1000.0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--conventions") && i + 1 < argc) {
      const auto c = parse_conventions(argv[++i]);
      if (!c) {
        std::fprintf(stderr, "scm_comparison: --conventions %s: expected paper or scm\n", argv[i]);
        return 64;
      }
      conventions = *c;
    } else if (!std::strcmp(argv[i], "--rate-hz") && i + 1 < argc) {
      rate_hz = std::stod(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: scm_comparison [--conventions paper|scm] [--rate-hz F]\n");
      return 64;
    }
  }
  std::printf("Conventions %s, %.0f Hz, W = front-axle load of t6-180 on one wheel\n\n",
              std::string(conventions_name(conventions)).c_str(), rate_hz);
  std::printf(
      "| soil | case | quantity | 1° | 2° | 5° | 10° | 20° | 30° |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const char* id : soils) {
    const Setup s = setup(id);
    pivot_row(s, "pivot about the contact centre", WheelFreedom::rolling, 0.0, conventions, rate_hz);
    pivot_row(s, "locked, 0.30 m from the pivot", WheelFreedom::locked, 0.30, conventions, rate_hz);
    pivot_row(s, "rolling, 0.30 m from the pivot", WheelFreedom::rolling, 0.30, conventions, rate_hz);
  }
  std::printf(
      "\nTowed wheel, straight: sinkage cm / rolling resistance R kN / the shear's drag -F_sh,x kN "
      "after (skids: the shear could not balance the axle in some sample since the last column)\n\n");
  std::printf(
      "| soil | speed | 0.25 m | 0.5 m | 1 m | 2 m | 4 m | 8 m |\n|---|---|---|---|---|---|---|---|\n");
  for (const char* id : soils)
    for (const double v : {0.25, 0.5, 1.0}) towed_row(setup(id), v, conventions, rate_hz);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "scm_comparison: %s\n", e.what());
  return 1;
}
