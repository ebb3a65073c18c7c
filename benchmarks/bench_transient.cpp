// Benchmarks of the transient contact (model.md §10): one step per wheel per sample on the
// default grid, for each surface, pivoting (V = 0) and driving (2 m/s) with a steering sine; and
// a 10 s headland cycle of both wheels at 1 kHz (target of issue 21, with the shear and the sinkage
// field: ≤ 10 µs per wheel and sample, both wheels at 1 kHz within 2 % of a core; a 10 s cycle
// within 0.3 s).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "bench_data.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/terramechanics/transient/transient_contact.hpp"
#include "dutycycle/terramechanics/transient/wheel_sinkage.hpp"

using namespace dutycycle;
using dutycycle::bench::data_dir;

namespace {

const char* const surfaces[] = {"asphalt", "standard-sandy-loam", "fertile-loam", "moist-heavy-clay"};
const double shear_moduli[] = {0.005, 0.025, 0.015, 0.006};  // model.md §10, representative
constexpr double deg = std::numbers::pi / 180.0;
const VehicleGeometry t6_geometry{2.65, 1.85};

TransientModel make_model(int surface, WheelSide side, TransientGrid grid = {}) {
  Soil soil = load_soil(data_dir + "/soils/" + surfaces[surface] + ".json");
  // K_e where the catalog has none yet: SCM's order, as the sinkage field's tests use (model.md §14)
  if (!soil.rigid && !soil.elastic_unloading_modulus_Pa_per_m) soil.elastic_unloading_modulus_Pa_per_m = 2e8;
  const Tractor tractor = load_tractor(data_dir + "/tractors/t6-180.json");
  const ContactSolution contact =
      solve_contact(soil, tractor.tyre, {0.5 * tractor.front_axle_load_N, std::nullopt});
  TransientOptions options;
  options.shear_deformation_modulus_m = shear_moduli[surface];
  options.omega_eps_rad_per_s = 0.5 * deg;
  options.grid = grid;
  return make_transient_model(soil, tractor, contact, side, options);
}

/// The right wheel's motion at sample n of the steering γ = 20° sin(2π·0.25 t) at V.
WheelMotion steering_sine(long n, double V, double dt) {
  const double t = dt * double(n), w = 2 * std::numbers::pi * 0.25;
  const double gamma = 20 * deg * std::sin(w * t), rate = 20 * deg * w * std::cos(w * t);
  return wheel_motion(t6_geometry, WheelSide::right, V, vehicle_yaw_rate(t6_geometry, V, gamma, gamma), gamma,
                      rate);
}

/// Steering γ = 20° sin(2π·0.25 t) at V: each iteration is one 1 ms sample of the right wheel.
void BM_TransientStep(benchmark::State& state) {
  const int surface = int(state.range(0));
  const double V = double(state.range(1));
  const TransientModel model =
      make_model(surface, WheelSide::right, {int(state.range(2)), int(state.range(3))});
  TransientState field = make_transient_state(model);
  const double dt = 1e-3;
  long n = 0;
  for (auto _ : state) {
    const WheelMotion m = steering_sine(++n, V, dt);
    benchmark::DoNotOptimize(step(model, field, m, dt));
  }
  state.SetLabel(std::string(surfaces[surface]) + (V == 0 ? "/pivot" : "/2 m/s") + "/" +
                 std::to_string(model.nx) + "x" + std::to_string(model.ny));
}
BENCHMARK(BM_TransientStep)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 2}, {TransientGrid{}.cells_x}, {TransientGrid{}.cells_y}})
    ->Unit(benchmark::kMicrosecond);

/// The sinkage field's share of BM_TransientStep on soil: the same motion through step_sinkage
/// alone, under the same load; the shear side of the step is the difference (run_benchmarks.py).
void BM_TransientSinkageShare(benchmark::State& state) {
  const int surface = int(state.range(0));
  const double V = double(state.range(1));
  const TransientModel model = make_model(surface, WheelSide::right);
  WheelSinkageState field = make_wheel_sinkage_state(*model.sinkage);
  const double dt = 1e-3;
  long n = 0;
  for (auto _ : state) {
    const WheelMotion m = steering_sine(++n, V, dt);
    benchmark::DoNotOptimize(step_sinkage(*model.sinkage, field, soil_motion(m, model.kingpin_y_m, dt),
                                          model.contact.wheel_load_N, dt));
  }
  state.SetLabel(std::string(surfaces[surface]) + (V == 0 ? "/pivot" : "/2 m/s") + "/" +
                 std::to_string(model.nx) + "x" + std::to_string(model.ny));
}
BENCHMARK(BM_TransientSinkageShare)->ArgsProduct({{1, 2, 3}, {0, 2}})->Unit(benchmark::kMicrosecond);

/// Both wheels' motion at t (s) of the 10 s headland cycle: 2 m/s, steer to 30° at 20°/s from
/// t = 1 s, hold, steer back from t = 6 s.
std::array<WheelMotion, 2> headland_motions(double t) {
  const double up = std::clamp(t - 1.0, 0.0, 1.5), down = std::clamp(t - 6.0, 0.0, 1.5);
  const double gamma = 20 * deg * (up - down);
  const double rate = (t > 1.0 && t <= 2.5) ? 20 * deg : (t > 6.0 && t <= 7.5) ? -20 * deg : 0.0;
  return axle_wheel_motions(t6_geometry, 2.0, gamma, gamma, rate, rate);
}

/// A 10 s headland cycle at 1 kHz, both wheels: drive at 2 m/s, steer to 30° at 20°/s, hold,
/// steer back.
void BM_TransientHeadlandCycle(benchmark::State& state) {
  const TransientModel right = make_model(2, WheelSide::right), left = make_model(2, WheelSide::left);
  for (auto _ : state) {
    TransientState r = make_transient_state(right), l = make_transient_state(left);
    for (int s = 1; s <= 10000; ++s) {
      const double t = s * 1e-3;
      const auto m = headland_motions(t);
      benchmark::DoNotOptimize(step(right, r, m[0], 1e-3));
      benchmark::DoNotOptimize(step(left, l, m[1], 1e-3));
    }
  }
}
BENCHMARK(BM_TransientHeadlandCycle)->Unit(benchmark::kMillisecond);

/// The sinkage field's share of the same cycle (model.md §14): both wheels' step_sinkage under
/// each wheel's load, the soil's motion through each wheel's frame from the same kinematics.
void BM_SinkageHeadlandCycle(benchmark::State& state) {
  const TransientModel right = make_model(2, WheelSide::right), left = make_model(2, WheelSide::left);
  const Soil soil = load_soil(data_dir + "/soils/fertile-loam.json");
  const Tractor tractor = load_tractor(data_dir + "/tractors/t6-180.json");
  const double W = 0.5 * tractor.front_axle_load_N;
  const ContactSolution contact = solve_contact(soil, tractor.tyre, {W, std::nullopt});
  SinkageFieldOptions options;
  options.unloading_modulus_Pa_per_m = 2e8;
  const WheelSinkageModel field = make_wheel_sinkage_model(soil, tractor.tyre, contact, options);
  for (auto _ : state) {
    WheelSinkageState r = make_wheel_sinkage_state(field), l = make_wheel_sinkage_state(field);
    benchmark::DoNotOptimize(step_sinkage(field, r, {}, W, 0.0));
    benchmark::DoNotOptimize(step_sinkage(field, l, {}, W, 0.0));
    for (int s = 1; s <= 10000; ++s) {
      const double t = s * 1e-3;
      const auto m = headland_motions(t);
      benchmark::DoNotOptimize(step_sinkage(field, r, soil_motion(m[0], right.kingpin_y_m, 1e-3), W, 1e-3));
      benchmark::DoNotOptimize(step_sinkage(field, l, soil_motion(m[1], left.kingpin_y_m, 1e-3), W, 1e-3));
    }
  }
}
BENCHMARK(BM_SinkageHeadlandCycle)->Unit(benchmark::kMillisecond);

}  // namespace
