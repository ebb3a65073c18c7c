// The sinkage field's samples over the benchmark runs (sinkage_runs.hpp), for
// benchmarks/compare_sinkage.py (two builds: the largest change of s and R a speed-up makes) and
// benchmarks/sinkage_grid_study.py (a resolution against a finer one).
//
// Usage: dutycycle_sinkage_trace [--cells N] [--subdivisions M] [--rows L] [--margin-scale F] [--dt-ms D]...
//          one line per sample, "soil run dt_ms sample s_m R_N evaluations substeps"; on stderr per
//          run the times the memory followed the wheel and, of them, the bilinear re-maps
//        dutycycle_sinkage_trace --arc [--cells N] [--subdivisions M] [--rows L]
//          the K_e → ∞ limit (model.md §14): fertile loam at K_e = 1e14 Pa/m rolled 3.7 m at
//          1 m/s in 2 cm samples, "arc s_m R_N arc_s_m arc_R_N" against the one-sided arc with
//          this wheel's k (W = b·r·C·I_n(θ_f), C = k·r^n; R = b·k·s^(n+1)/(n+1)), as the test suite's
//          K_e → ∞ case.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <vector>

#include "sinkage_runs.hpp"

using namespace dutycycle;
using namespace dutycycle::bench;

namespace {

void print(const char* soil, const char* run, int dt_ms, int sample, const SinkageOutputs& out) {
  std::printf("%s %s %d %d %.17g %.17g %d %d\n", soil, run, dt_ms, sample, out.sinkage_m,
              out.rolling_resistance_N, out.evaluations, out.substeps);
}

int arc_limit(SinkageFieldOptions options) {
  const Soil soil = load_soil(data_dir + "/soils/fertile-loam.json");
  const Tractor tractor = load_tractor(data_dir + "/tractors/t6-180.json");
  const double W = tractor.front_axle_load_N, r = tractor.tyre.radius_m, b = tractor.tyre.width_m;
  const ContactSolution contact = solve_contact(soil, tractor.tyre, {W, std::nullopt});
  options.unloading_modulus_Pa_per_m = 1e14;
  const WheelSinkageModel model = make_wheel_sinkage_model(soil, tractor.tyre, contact, options);
  WheelSinkageState state = make_wheel_sinkage_state(model);
  SinkageOutputs out = step_sinkage(model, state, {}, W, 0.0);
  for (int i = 0; i < 185; ++i) out = step_sinkage(model, state, {1.0, 0.0, 0.0}, W, 0.02);
  const double k = model.law.modulus, n = model.law.exponent_n, C = k * std::pow(r, n);
  double lo = 0.0, hi = std::numbers::pi / 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (b * r * C * load_integral(mid, n) < W ? lo : hi) = mid;
  }
  const double s_arc = r * (1.0 - std::cos(0.5 * (lo + hi)));
  std::printf("arc %.17g %.17g %.17g %.17g\n", out.sinkage_m, out.rolling_resistance_N, s_arc,
              b * k * std::pow(s_arc, n + 1.0) / (n + 1.0));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  SinkageFieldOptions options;
  double margin_scale = 1.0;
  bool arc = false;
  std::vector<int> dts;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--arc")) {
      arc = true;
    } else if (!std::strcmp(argv[i], "--cells") && has_value) {
      options.cells_across = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--rows") && has_value) {
      options.lattice_rows = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--subdivisions") && has_value) {
      options.subdivisions = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--margin-scale") && has_value) {
      margin_scale = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--dt-ms") && has_value) {
      dts.push_back(std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "dutycycle_sinkage_trace: unknown argument %s (see the source's usage)\n",
                   argv[i]);
      return 2;
    }
  }
  if (arc) return arc_limit(options);
  if (dts.empty()) dts = {1, 5};
  for (const char* soil : sinkage_soils) {
    if (margin_scale != 1.0) {
      const SinkageBenchWheel plain = sinkage_bench_wheel(soil);
      options.margin_along_m = margin_scale * plain.model.grid.margin_along_m;
      options.margin_across_m = margin_scale * plain.model.grid.margin_across_m;
    }
    const SinkageBenchWheel w = sinkage_bench_wheel(soil, options);
    for (const SinkageRun& run : sinkage_runs)
      for (const int dt_ms : dts) {
        const double dt = dt_ms * 1e-3;
        WheelSinkageState field = make_wheel_sinkage_state(w.model);
        SinkageOutputs out = step_sinkage(w.model, field, {}, w.W, 0.0);
        print(soil, run.name, dt_ms, 0, out);
        const int samples = int(std::lround(run.seconds / dt));
        for (int i = 1; i <= samples; ++i) {
          out = step_sinkage(w.model, field, run.motion, w.W, dt);
          print(soil, run.name, dt_ms, i, out);
        }
        std::fprintf(stderr, "%s %s %d: %d re-maps, %d rotations\n", soil, run.name, dt_ms,
                     field.memory.remaps, field.memory.rotations);
      }
  }
  return 0;
}
