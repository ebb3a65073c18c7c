#pragma once
// The sinkage field's benchmark runs (model.md §14), shared by bench_sinkage.cpp (the time per
// sample) and sinkage_trace.cpp (the samples' s and R, to compare two builds and for the grid
// study): the T6.180 wheel under the whole front-axle load (27.8 kN, the SCM runs'), K_e = 2e8
// Pa/m, on fertile loam and moist heavy clay, as tests/terramechanics/test_wheel_sinkage.cpp sets
// them up; a pivot about the contact centre at 5°/s and a locked pivot about a point 0.30 m aside
// (30° each), and a roll at 2 m/s (2 m), each from the first sample in §5's pit.
#include <numbers>
#include <string>

#include "bench_data.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/transient/wheel_sinkage.hpp"

namespace dutycycle::bench {

inline constexpr double sinkage_Ke = 2e8;  // SCM's default order, as the tests use
inline const char* const sinkage_soils[] = {"fertile-loam", "moist-heavy-clay"};

struct SinkageRun {
  const char* name;
  SoilMotion motion;  ///< held over the run
  double seconds;
};
inline constexpr double pivot_rate = 5.0 * std::numbers::pi / 180.0;
inline const SinkageRun sinkage_runs[] = {
    {"pivot", {0.0, 0.0, pivot_rate}, 6.0},                       // about C, 30°
    {"pivot-0.30m", {pivot_rate * -0.30, 0.0, pivot_rate}, 6.0},  // about K = (0, −0.30 m), 30°
    {"roll-2m/s", {2.0, 0.0, 0.0}, 1.0},                          // 2 m out of the pit
};

struct SinkageBenchWheel {
  double W = 0.0;
  WheelSinkageModel model;
};

inline SinkageBenchWheel sinkage_bench_wheel(const std::string& soil_id, SinkageFieldOptions options = {}) {
  const Soil soil = load_soil(data_dir + "/soils/" + soil_id + ".json");
  const Tractor tractor = load_tractor(data_dir + "/tractors/t6-180.json");
  SinkageBenchWheel w;
  w.W = tractor.front_axle_load_N;
  const ContactSolution contact = solve_contact(soil, tractor.tyre, {w.W, std::nullopt});
  options.unloading_modulus_Pa_per_m = sinkage_Ke;
  w.model = make_wheel_sinkage_model(soil, tractor.tyre, contact, options);
  return w;
}

}  // namespace dutycycle::bench
