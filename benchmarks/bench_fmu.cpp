// The FMI unit's DoStep per sample (share/doc/cosim.md, "FMI units"): fmu::Unit::do_step, which
// fmi2DoStep and fmi3DoStep call after a pointer cast; the inputs set before each step as an
// importer sets them. T4.75.4RM on fertile loam, paper, extended rolling and transient at 2 m/s;
// a sweep beyond both locks and back.
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "dutycycle/rt/fmu_unit.hpp"

namespace {

using namespace dutycycle;

struct QuietLog final : fmu::Log {
  void message(fmu::Status, const char*, const char* text) override { last = text; }
  std::string last;
};

void BM_FmuDoStep(benchmark::State& state) {
  const int preset = static_cast<int>(state.range(0));
  const char* model = preset == 0 ? "paper" : preset == 1 ? "extended" : "transient";
  QuietLog log;
  // The source tree has the resources' layout (soils/, tractors/, share/bench/).
  fmu::Unit unit(DUTYCYCLE_BENCH_DATA_DIR, log);
  // Value references of the unit's table (fmu_unit.cpp): model 4, input 15, v_m_per_s 16, force_N 17.
  unit.set_string(4, model);
  unit.set_real(16, preset == 2 ? 2.0 : 0.0);
  unit.enter_initialization(0.0);
  if (unit.exit_initialization() != fmu::Status::ok) {
    state.SkipWithError(log.last.c_str());
    return;
  }
  double t = 0.0, force = 0.0;
  long i = 0;
  for (auto _ : state) {
    unit.set_real(15, 800.0 * std::sin(1e-3 * static_cast<double>(i++)));
    unit.do_step(t, 1e-3);
    t = unit.time_s();
    unit.get_real(17, force);
    benchmark::DoNotOptimize(force);
  }
  state.SetLabel(preset == 0 ? "paper" : preset == 1 ? "extended rolling" : "transient 2 m/s");
}
BENCHMARK(BM_FmuDoStep)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kNanosecond);
// One whole period of the sweep (2 pi / 1e-3 = 6 283 steps), run once: the window that
// run_benchmarks.py counts instructions over with callgrind and times natively, so the count
// and the time are of the same steps (the transient step's cost follows the state: the
// benchmark above, timed over many periods, and a callgrind run of its first few hundred
// steps are different windows).
BENCHMARK(BM_FmuDoStep)
    ->Name("BM_FmuDoStepPeriod")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(6283)
    ->Unit(benchmark::kNanosecond);

}  // namespace
