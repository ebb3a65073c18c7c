// Benchmarks of the model in-process: one contact + torque solve per shipped soil and preset
// (with its accuracy against the independent long-double reference of the test suite as a
// counter), a lock-to-lock duty cycle at 1 kHz, and the whole catalog's tables.
#include <benchmark/benchmark.h>

#include <cmath>
#include <sstream>

#include "bench_data.hpp"
#include "dutycycle/chain/duty_cycle.hpp"
#include "dutycycle/chain/maneuver.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/kinematics/through_rod_axle.hpp"
#include "dutycycle/rt/rt_step.hpp"
#include "dutycycle/tables/lookup_table.hpp"
#include "dutycycle/usecases/contact_case.hpp"
#include "terramechanics/reference_adapters.hpp"

using namespace dutycycle;
using dutycycle::bench::data_dir;

namespace {
const char* soils[] = {"asphalt", "standard-sandy-loam", "fertile-loam", "moist-heavy-clay"};

struct Case {
  Soil soil;
  Tractor tractor;
  TorqueOptions options;
  double W;
};

Case make_case(int soil, int preset, const std::string& tractor = "t6-180") {
  Case c;
  c.soil = load_soil(data_dir + "/soils/" + soils[soil] + ".json");
  c.tractor = load_tractor(data_dir + "/tractors/" + tractor + ".json");
  c.options = {preset == 0 ? ModelPreset::paper : ModelPreset::extended,
               preset == 2 ? WheelFreedom::locked : WheelFreedom::rolling};
  c.W = default_wheel_load_fraction(c.options.preset) * c.tractor.front_axle_load_N;
  return c;
}

/// Largest relative deviation of θs and every torque term from the long-double reference.
double deviation_from_reference(const Case& c, const ContactSolution& k, const TorqueTerms& t) {
  const dutycycle_ref::Soil s = reference_adapters::to_ref(c.soil);
  const dutycycle_ref::Wheel w = reference_adapters::to_ref(c.tractor);
  const auto ref_contact = dutycycle_ref::solve_contact(s, w, c.W);
  const auto preset = c.options.preset == ModelPreset::paper     ? dutycycle_ref::Preset::paper
                      : c.options.wheel == WheelFreedom::rolling ? dutycycle_ref::Preset::rolling
                                                                 : dutycycle_ref::Preset::locked;
  const auto r = dutycycle_ref::torque_terms(s, w, ref_contact, preset);
  double worst = 0;
  const auto compare = [&](double value, long double reference) {
    if (reference != 0)
      worst = std::max(worst, static_cast<double>(std::fabs((value - reference) / reference)));
  };
  compare(k.theta_s_rad, ref_contact.theta_s);
  compare(t.shear_Nm, r.shear);
  compare(t.bulldozing_Nm, r.bulldozing);
  compare(t.rolling_Nm, r.rolling);
  compare(t.lift_amplitude_Nm, r.lift_amplitude);
  return worst;
}

void BM_ContactAndTorque(benchmark::State& state) {
  const Case c = make_case(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  ContactSolution k;
  TorqueTerms t;
  for (auto _ : state) {
    k = solve_contact(c.soil, c.tractor.tyre, {c.W, std::nullopt});
    t = compute_torque_terms(c.soil, c.tractor, k, c.options);
    benchmark::DoNotOptimize(t);
  }
  state.counters["max_rel_error_vs_reference"] = deviation_from_reference(c, k, t);
  state.SetLabel(std::string(soils[state.range(0)]) + (state.range(1) == 0   ? "/paper"
                                                       : state.range(1) == 1 ? "/extended-rolling"
                                                                             : "/extended-locked"));
}
BENCHMARK(BM_ContactAndTorque)->ArgsProduct({{0, 1, 2, 3}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);

void BM_LockToLockDutyCycle(benchmark::State& state) {
  const Tractor tractor = load_tractor(data_dir + "/tractors/t4-75-4rm.json");
  const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  const ThroughRodAxle axle(tractor.linkage, bench.steering_cylinder);
  const AxleKinematics& kinematics = axle.kinematics();
  const SteeringUnit unit(bench);
  const TorqueTerms terms = solve_contact_case(read_json_document(data_dir + "/soils/fertile-loam.json"),
                                               read_json_document(data_dir + "/tractors/t4-75-4rm.json"), {})
                                .terms;
  const DutyCycleChain chain(axle, unit, bench, terms, 0.5 * std::numbers::pi / 180);
  const double lock = unit.wheel_angle_rad(kinematics.half_stroke());
  std::int64_t samples = 0;
  for (auto _ : state) {
    auto m = lock_to_lock(lock, 2 * lock / 10.0, false, false, 1000.0);  // 10 s at 1 kHz
    ManeuverSample s;
    while (m->next(s)) {
      benchmark::DoNotOptimize(chain.at(s.t_s, s.wheel_angle_rad, s.wheel_rate_rad_per_s));
      ++samples;
    }
  }
  state.SetItemsProcessed(samples);
}
BENCHMARK(BM_LockToLockDutyCycle)->Unit(benchmark::kMillisecond);

void BM_CatalogTables(benchmark::State& state) {
  // Every tractor × soil × preset: contact, lock-to-lock-and-back duty cycle, table by tolerance.
  const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  const SteeringUnit unit(bench);
  for (auto _ : state) {
    for (const char* tractor_id : {"t4-75-4rm", "t6-180"}) {
      const Tractor tractor = load_tractor(data_dir + "/tractors/" + tractor_id + ".json");
      const ThroughRodAxle axle(tractor.linkage, bench.steering_cylinder);
      const AxleKinematics& kinematics = axle.kinematics();
      for (const char* soil : soils)
        for (ModelPreset preset : {ModelPreset::paper, ModelPreset::extended}) {
          ContactCaseOptions options;
          options.preset = preset;
          const TorqueTerms terms =
              solve_contact_case(read_json_document(data_dir + "/soils/" + soil + ".json"),
                                 read_json_document(data_dir + "/tractors/" + tractor_id + ".json"), options)
                  .terms;
          const DutyCycleChain chain(axle, unit, bench, terms, 0.5 * std::numbers::pi / 180);
          auto m = lock_to_lock(unit.wheel_angle_rad(kinematics.half_stroke()), std::numbers::pi, true, false,
                                1000.0);
          DutyCycleBranches branches;
          ManeuverSample s;
          while (m->next(s)) {
            const DutyCycleSample d = chain.at(s.t_s, s.wheel_angle_rad, s.wheel_rate_rad_per_s);
            TableBranch& b = d.u_dot_m_per_s > 0 ? branches.positive : branches.negative;
            if (d.u_dot_m_per_s == 0) continue;
            b.x.push_back(d.u_m * 1000);
            b.force_N.push_back(d.u_dot_m_per_s > 0 ? d.force_N : -d.force_N);
          }
          branches.positive.normalise();
          branches.negative.normalise();
          TableOptions table_options;
          table_options.tolerance_N = 1.0;
          benchmark::DoNotOptimize(build_table(branches, bench, table_options));
        }
    }
  }
}
BENCHMARK(BM_CatalogTables)->Unit(benchmark::kMillisecond);

/// The co-simulation step (model.md §12) per sample: T6.180 on moist heavy clay (the heaviest
/// contact), paper, extended rolling and extended locked; a sweep beyond both locks and back.
void BM_RtStep(benchmark::State& state) {
  DutyCycleRequest r;
  r.soil = data_dir + "/soils/moist-heavy-clay.json";
  r.tractor = data_dir + "/tractors/t6-180.json";
  r.bench = data_dir + "/share/bench/paper-platform.json";
  const int preset = static_cast<int>(state.range(0));
  r.contact_options.preset = preset == 0 ? ModelPreset::paper : ModelPreset::extended;
  if (preset > 0) r.contact_options.wheel = preset == 2 ? WheelFreedom::locked : WheelFreedom::rolling;
  RtStep step(r);
  double t = 0.0;
  long i = 0;
  for (auto _ : state) {
    t += 1e-3;
    const RtOutput out =
        step.step({t, 800.0 * std::sin(1e-3 * static_cast<double>(i++)), RtInputKind::wheel_angle_deg, 0.0});
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(preset == 0 ? "paper" : preset == 1 ? "extended rolling" : "extended locked");
}
BENCHMARK(BM_RtStep)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
