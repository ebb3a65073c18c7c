// Benchmarks of the sinkage field's step (model.md §14): step_sinkage per sample at dt = 1 ms and
// 5 ms over the runs of sinkage_runs.hpp (each iteration one whole run from §5's pit, so that the
// figure is the mean over the run's states: the pit, the digging in, the re-maps). The counter
// time_per_sample is CPU time per sample (s); the target is ≤ 10 µs per wheel and sample
// for both fields together at 1 kHz. BM_SinkageGrid: the same on moist heavy clay at 1 ms for the
// resolutions of the grid study (benchmarks/sinkage_grid_study.py prints them next to their
// accuracy): the old default 24x4/24, the default 48x2/24, and their refinements.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "sinkage_runs.hpp"

using namespace dutycycle;
using namespace dutycycle::bench;

namespace {

/// Arguments: soil, run, dt (ms), cells across, lattice intervals per cell, lattice rows.
void BM_SinkageStep(benchmark::State& state) {
  const char* soil = sinkage_soils[state.range(0)];
  const SinkageRun& run = sinkage_runs[state.range(1)];
  const double dt = double(state.range(2)) * 1e-3;
  SinkageFieldOptions options;
  options.cells_across = int(state.range(3));
  options.subdivisions = int(state.range(4));
  options.lattice_rows = int(state.range(5));
  const SinkageBenchWheel w = sinkage_bench_wheel(soil, options);
  const int samples = int(std::lround(run.seconds / dt));
  WheelSinkageState field = make_wheel_sinkage_state(w.model);
  for (auto _ : state) {
    state.PauseTiming();
    field = make_wheel_sinkage_state(w.model);
    benchmark::DoNotOptimize(step_sinkage(w.model, field, {}, w.W, 0.0));  // the first sample, in the pit
    state.ResumeTiming();
    for (int i = 0; i < samples; ++i)
      benchmark::DoNotOptimize(step_sinkage(w.model, field, run.motion, w.W, dt));
  }
  state.counters["time_per_sample"] = benchmark::Counter(
      double(samples), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(soil) + "/" + run.name + "/dt=" + std::to_string(state.range(2)) + "ms/" +
                 std::to_string(options.cells_across) + "x" + std::to_string(options.subdivisions) + "/" +
                 std::to_string(options.lattice_rows));
}
BENCHMARK(BM_SinkageStep)
    ->ArgsProduct({{0, 1},
                   {0, 1, 2},
                   {1, 5},
                   {SinkageFieldOptions{}.cells_across},
                   {SinkageFieldOptions{}.subdivisions},
                   {SinkageFieldOptions{}.lattice_rows}})
    ->Unit(benchmark::kMillisecond);

void BM_SinkageGrid(benchmark::State& state) { BM_SinkageStep(state); }
BENCHMARK(BM_SinkageGrid)
    ->Apply([](benchmark::internal::Benchmark* b) {
      for (const int run : {1, 2})
        for (const auto& [cells, subdivisions, rows] :
             {std::array{24, 4, 24}, std::array{48, 2, 24}, std::array{48, 4, 48}, std::array{96, 2, 24}})
          b->Args({1, run, 1, cells, subdivisions, rows});
    })
    ->Unit(benchmark::kMillisecond);

}  // namespace
