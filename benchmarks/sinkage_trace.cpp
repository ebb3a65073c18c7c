// The sinkage field's samples over the benchmark runs (sinkage_runs.hpp): one line per sample,
// "soil run dt_ms sample s_m R_N evaluations substeps", at full precision, for benchmarks/compare_sinkage.py, which
// compares two builds (the largest change of s and R a speed-up makes) or a resolution against a
// finer one (the grid study). Usage: dutycycle_sinkage_trace [cells_across] [subdivisions]
// [margin_scale] [dt_ms...] (defaults: the default grid, dt = 1 and 5 ms).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "sinkage_runs.hpp"

using namespace dutycycle;
using namespace dutycycle::bench;

namespace {
void print(const char* soil, const char* run, int dt_ms, int sample, const SinkageOutputs& out) {
  std::printf("%s %s %d %d %.17g %.17g %d %d\n", soil, run, dt_ms, sample, out.sinkage_m, out.rolling_resistance_N,
              out.evaluations, out.substeps);
}
}  // namespace

int main(int argc, char** argv) {
  SinkageFieldOptions options;
  double margin_scale = 1.0;
  if (argc > 1) options.cells_across = std::atoi(argv[1]);
  if (argc > 2) options.subdivisions = std::atoi(argv[2]);
  if (argc > 3) margin_scale = std::atof(argv[3]);
  std::vector<int> dts;
  for (int i = 4; i < argc; ++i) dts.push_back(std::atoi(argv[i]));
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
      }
  }
  return 0;
}
