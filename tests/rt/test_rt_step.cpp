// The co-simulation step (model.md §12): the same samples as dutycycle-gen --stream's step, the
// set-point of each valve, the status bits, stale and bad input, reset, determinism.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "dutycycle/chain/duty_cycle_stream.hpp"
#include "dutycycle/chain/transient_duty_cycle.hpp"
#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/rt/rt_options.hpp"
#include "dutycycle/rt/rt_status.hpp"
#include "dutycycle/rt/rt_step.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

DutyCycleRequest request(ModelPreset preset = ModelPreset::paper, const std::string& bench = "") {
  DutyCycleRequest r;
  r.soil = data_dir + "/soils/fertile-loam.json";
  r.tractor = data_dir + "/tractors/t4-75-4rm.json";
  r.bench = bench.empty() ? data_dir + "/share/bench/paper-platform.json" : bench;
  r.contact_options.preset = preset;
  r.stream = true;
  return r;
}

/// Lock to lock and back at 1 kHz, 20 % beyond each lock (so the rod rests on the stops), with
/// a reversal in the middle of the stroke: every valve state and the clamp.
std::vector<RtInput> sweep(double lock_deg) {
  std::vector<RtInput> in;
  double t = 0.0;
  const auto ramp = [&](double from, double to, int n) {
    for (int i = 0; i < n; ++i) {
      in.push_back({t, from + (to - from) * i / n, RtInputKind::wheel_angle_deg, 0.0});
      t += 1e-3;
    }
  };
  ramp(-1.2 * lock_deg, 1.2 * lock_deg, 2000);
  ramp(1.2 * lock_deg, -0.3 * lock_deg, 1500);
  ramp(-0.3 * lock_deg, 0.5 * lock_deg, 800);
  return in;
}

double lock_deg(const RtStep& step) {
  const DutyCycleChain& chain = step.run().chain();
  return units::rad_to_deg(chain.steering_unit().wheel_angle_rad(chain.axle().u_max()));
}

bool same_bits(const RtOutput& a, const RtOutput& b) {
  const double x[] = {a.t_s,     a.wheel_angle_deg, a.u_m,     a.gamma_R_deg, a.gamma_L_deg,
                      a.force_N, a.p_A_bar,         a.p_B_bar, a.v_m_per_s};
  const double y[] = {b.t_s,     b.wheel_angle_deg, b.u_m,     b.gamma_R_deg, b.gamma_L_deg,
                      b.force_N, b.p_A_bar,         b.p_B_bar, b.v_m_per_s};
  return std::memcmp(x, y, sizeof x) == 0 && a.status == b.status && a.valve == b.valve;
}

std::string bench_with_limit(double limit_bar) {
  std::ifstream in(data_dir + "/share/bench/paper-platform.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string key = "\"pressure_limit_Pa\":";
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  const std::size_t end = text.find_first_of(",\n}", at + key.size());
  text.replace(at + key.size(), end - at - key.size(), " " + std::to_string(units::bar_to_Pa(limit_bar)));
  // One name per process: test runs of several builds may share the temporary directory.
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("dutycycle-rt-test-bench-" + std::to_string(::getpid()) + ".json"))
                               .string();
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("rt step: every sample equals dutycycle-gen --stream's step", "[rt]") {
  // The third: friction regularised over 200 deg/s, so that the restoring lift outweighs it
  // while the wheel returns toward the centre: the passive generator would have to assist.
  int config = 0;
  for (const auto& [preset, omega_eps] :
       {std::pair{ModelPreset::paper, 0.5}, std::pair{ModelPreset::extended, 0.5},
        std::pair{ModelPreset::paper, 200.0}}) {
    DutyCycleRequest r = request(preset);
    r.omega_eps_deg_per_s = omega_eps;
    RtStep step(r);
    const DutyCycleRun run(r);
    DutyCycleStream stream(run.chain());
    const double area =
        load_bench(data_dir + "/share/bench/paper-platform.json").load_cylinder.annulus_area_m2();
    int valves_A = 0, valves_B = 0, clamped = 0, passive = 0;
    for (const RtInput& in : sweep(lock_deg(step))) {
      const RtOutput out = step.step(in);
      const DutyCycleSample s = stream.step(in.t_s, units::deg_to_rad(in.value));
      // The same code on the same doubles: equal to round-off (in fact bit for bit).
      CHECK_THAT(out.force_N, WithinRel(s.force_N, 1e-12) || WithinAbs(s.force_N, 1e-12));
      CHECK_THAT(out.u_m, WithinAbs(s.u_m, 1e-15));
      CHECK_THAT(out.gamma_R_deg, WithinAbs(s.gamma_R_deg, 1e-12));
      CHECK_THAT(out.gamma_L_deg, WithinAbs(s.gamma_L_deg, 1e-12));
      CHECK(out.valve == s.set_point.valve);
      // Each valve's set-point, the inactive one 0; Δp·A is the resisting force (model.md §7),
      // computed here from the bench's area, not through load_set_point.
      const double p_Pa = units::bar_to_Pa(out.valve == Valve::A ? out.p_A_bar : out.p_B_bar);
      if (out.valve == Valve::A) {
        ++valves_A;
        CHECK(out.p_B_bar == 0.0);
        if (!(out.status & (rt_status::passive_limited | rt_status::bench_limited)))
          CHECK_THAT(p_Pa * area, WithinRel(out.force_N, 1e-12));
      } else if (out.valve == Valve::B) {
        ++valves_B;
        CHECK(out.p_A_bar == 0.0);
        CHECK((out.status & rt_status::valve_B_active) != 0);
        if (!(out.status & (rt_status::passive_limited | rt_status::bench_limited)))
          CHECK_THAT(p_Pa * area, WithinRel(-out.force_N, 1e-12));
      } else {
        CHECK(out.p_A_bar == 0.0);
        CHECK(out.p_B_bar == 0.0);
      }
      CHECK(((out.status & rt_status::valve_B_active) != 0) == (s.set_point.valve == Valve::B));
      CHECK(((out.status & rt_status::end_stop_clamp) != 0) == s.clamped);
      CHECK(((out.status & rt_status::passive_limited) != 0) == s.set_point.passive_limited);
      CHECK((out.status &
             (rt_status::not_integrated | rt_status::input_error | rt_status::watchdog_fail_safe)) == 0);
      if (s.clamped) ++clamped;
      if (s.set_point.passive_limited) ++passive;
    }
    // The sweep exercised both valves and both stops.
    CHECK(valves_A > 1000);
    CHECK(valves_B > 1000);
    CHECK(clamped > 100);
    if (config++ == 2) CHECK(passive > 500);
  }
}

TEST_CASE("rt step: a rod position gives what the wheel angle that puts the rod there gives", "[rt]") {
  RtStep by_wheel(request(ModelPreset::extended)), by_rod(request(ModelPreset::extended));
  const SteeringUnit& unit = by_wheel.run().chain().steering_unit();
  const double lock = lock_deg(by_wheel);
  for (int i = 0; i < 1500; ++i) {  // inside the stops, toward +u then back
    const double t = i * 1e-3;
    const double wheel =
        i < 1000 ? -0.9 * lock + 1.8 * lock * i / 1000 : 0.9 * lock - 0.9 * lock * (i - 1000) / 500;
    const RtOutput w = by_wheel.step({t, wheel, RtInputKind::wheel_angle_deg, 0.0});
    const RtOutput r =
        by_rod.step({t, unit.rod_position_m(units::deg_to_rad(wheel)), RtInputKind::rod_position_m, 0.0});
    CHECK_THAT(r.force_N, WithinRel(w.force_N, 1e-12));
    CHECK_THAT(r.p_A_bar, WithinRel(w.p_A_bar, 1e-12));
    CHECK_THAT(r.p_B_bar, WithinRel(w.p_B_bar, 1e-12));
    CHECK_THAT(r.wheel_angle_deg, WithinRel(wheel, 1e-12) || WithinAbs(wheel, 1e-12));
    CHECK(r.status == w.status);
  }
  // Beyond a stop a measured rod position is impossible: an input error, not a clamp.
  const double half = by_rod.run().chain().axle().u_max();
  const RtOutput beyond = by_rod.step({2.0, half * 1.001, RtInputKind::rod_position_m, 0.0});
  CHECK(beyond.status == (rt_status::input_error | rt_status::not_integrated));
  const RtOutput at_stop = by_rod.step({2.001, half, RtInputKind::rod_position_m, 0.0});
  CHECK(at_stop.status == 0);
  CHECK(at_stop.u_m == half);
}

TEST_CASE("rt step: the trapezoid axles through the same step, each valve on its own chamber",
          "[rt][axles]") {
  // model.md §12, §13: the step is the chain's for any axle of the library. The single cylinder
  // on the differential bench (valve A on the load cylinder's annulus, B on its bore), the twin
  // pair on the paper's platform; wheel input and rod input alike.
  for (const auto& [tractor, bench_id] : {std::pair{"t6-180-trapezoid", "differential-platform"},
                                          std::pair{"t6-180-twin-cylinder", "paper-platform"}}) {
    DutyCycleRequest r = request(ModelPreset::paper, data_dir + "/share/bench/" + bench_id + ".json");
    r.tractor = data_dir + "/tractors/" + tractor + ".json";
    RtStep step(r), by_rod(r);
    const DutyCycleRun run(r);
    DutyCycleStream stream(run.chain());
    const Bench bench = load_bench(r.bench);
    const DutyCycleChain& chain = step.run().chain();
    const SteeringUnit& unit = chain.steering_unit();
    // The locks' wheel angles differ in size for a single cylinder (model.md §13): sweep past both.
    const double lock = units::rad_to_deg(
        std::max(unit.wheel_angle_rad(chain.axle().u_max()), -unit.wheel_angle_rad(chain.axle().u_min())));
    int valves_A = 0, valves_B = 0, clamped = 0;
    for (const RtInput& in : sweep(lock)) {
      const RtOutput out = step.step(in);
      const DutyCycleSample s = stream.step(in.t_s, units::deg_to_rad(in.value));
      CHECK_THAT(out.force_N, WithinRel(s.force_N, 1e-12) || WithinAbs(s.force_N, 1e-12));
      CHECK_THAT(out.u_m, WithinAbs(s.u_m, 1e-15));
      CHECK_THAT(out.gamma_L_deg, WithinAbs(s.gamma_L_deg, 1e-12));
      CHECK(out.valve == s.set_point.valve);
      CHECK(((out.status & rt_status::end_stop_clamp) != 0) == s.clamped);
      const bool limited = out.status & (rt_status::passive_limited | rt_status::bench_limited);
      // Δp·A of that valve's chamber is the resisting force (model.md §7, §13), the area taken
      // from the bench here, not through load_set_point.
      if (out.valve == Valve::A) {
        ++valves_A;
        if (!limited)
          CHECK_THAT(units::bar_to_Pa(out.p_A_bar) * bench.load_area_m2(+1), WithinRel(out.force_N, 1e-12));
      } else if (out.valve == Valve::B) {
        ++valves_B;
        if (!limited)
          CHECK_THAT(units::bar_to_Pa(out.p_B_bar) * bench.load_area_m2(-1), WithinRel(-out.force_N, 1e-12));
      }
      if (s.clamped) ++clamped;
      // A rod-position input at the same u (the stop itself where the wheel is beyond it) gives
      // the same force and valve: the same u and backward-difference rate.
      const RtOutput rod = by_rod.step({in.t_s, s.u_m, RtInputKind::rod_position_m, 0.0});
      CHECK_THAT(rod.force_N, WithinRel(out.force_N, 1e-12) || WithinAbs(out.force_N, 1e-12));
      CHECK(rod.valve == out.valve);
    }
    CHECK(valves_A > 1000);
    CHECK(valves_B > 1000);
    CHECK(clamped > 100);
    // Beyond either stop a measured position is an input error.
    for (const double u : {chain.axle().u_max() + 1e-4, chain.axle().u_min() - 1e-4})
      CHECK(by_rod.step({10.0, u, RtInputKind::rod_position_m, 0.0}).status ==
            (rt_status::input_error | rt_status::not_integrated));
  }
  // The two chambers of the differential load cylinder differ, so the check above tells them apart.
  const Bench differential = load_bench(data_dir + "/share/bench/differential-platform.json");
  CHECK(differential.load_area_m2(+1) < 0.8 * differential.load_area_m2(-1));
}

TEST_CASE("rt step: the bench's pressure limit clamps and flags the set-point", "[rt]") {
  RtStep step(request(ModelPreset::paper, bench_with_limit(5.0)));  // 5 bar: below the cycle's forces
  int limited = 0;
  for (const RtInput& in : sweep(lock_deg(step))) {
    const RtOutput out = step.step(in);
    if (out.status & rt_status::bench_limited) {
      ++limited;
      CHECK_THAT(std::max(out.p_A_bar, out.p_B_bar), WithinRel(5.0, 1e-12));
    }
    CHECK(std::max(out.p_A_bar, out.p_B_bar) <= 5.0 * (1 + 1e-12));
  }
  CHECK(limited > 1000);
}

TEST_CASE("rt step: a stale sample holds the outputs and is not integrated", "[rt]") {
  RtStep step(request()), clean(request());
  const std::vector<RtInput> in = sweep(lock_deg(step));
  for (std::size_t i = 0; i < 400; ++i) {
    const RtOutput out = step.step(in[i]);
    CHECK(same_bits(out, clean.step(in[i])));
    if (i % 7 == 3) {  // the same time again, then an older one: both answered from the last sample
      for (const double t : {in[i].t_s, in[i].t_s - 0.5}) {
        RtInput late = in[i];
        late.t_s = t;
        late.value += 100.0;  // a different angle that must not enter the rate
        RtOutput held = step.step(late);
        CHECK(held.status == (out.status | rt_status::not_integrated));
        held.status = out.status;
        CHECK(same_bits(held, out));
      }
    }
  }
}

TEST_CASE("rt step: bad input gives the fail-safe outputs and leaves the state alone", "[rt]") {
  RtStep step(request()), clean(request());
  // The paper platform's locks are symmetric: the accepted wheel angles reach one lock-to-lock
  // travel (2 locks) beyond each, 3 locks from the centre (chain/sample_check.hpp).
  const double lock = lock_deg(step);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<RtInput> bad = {{nan, 0.0, RtInputKind::wheel_angle_deg, 0.0},
                                    {0.5, nan, RtInputKind::wheel_angle_deg, 0.0},
                                    {0.5, 0.0, RtInputKind::wheel_angle_deg, inf},
                                    {0.5, -inf, RtInputKind::wheel_angle_deg, 0.0},
                                    {0.5, 3.01 * lock, RtInputKind::wheel_angle_deg, 0.0},
                                    {0.5, 0.0, RtInputKind::wheel_angle_deg, 20.5},
                                    {0.5, -3.01 * lock, RtInputKind::wheel_angle_deg, 0.0},
                                    {0.5, 0.0, RtInputKind::wheel_angle_deg, -20.5},
                                    {1.1e10, 0.0, RtInputKind::wheel_angle_deg, 0.0},
                                    {0.5, 1e300, RtInputKind::rod_position_m, 0.0},
                                    {0.5, nan, RtInputKind::rod_position_m, 0.0}};
  const std::vector<RtInput> in = sweep(lock_deg(step));
  for (std::size_t i = 0; i < 300; ++i) {
    CHECK(same_bits(step.step(in[i]), clean.step(in[i])));
    const RtOutput out = step.step(bad[i % bad.size()]);
    CHECK(out.status == (rt_status::input_error | rt_status::not_integrated));
    CHECK(same_bits(out, rt_fail_safe_output(out.status)));
    CHECK(out.force_N == 0.0);
    CHECK(out.p_A_bar == 0.0);
    CHECK(out.p_B_bar == 0.0);
  }
  // In range: 2.99 locks is clamped at the lock, 20 m/s (the manoeuvres' limit) accepted (and
  // unused by the preset).
  RtStep edge(request());
  CHECK(edge.step({0.0, 2.99 * lock, RtInputKind::wheel_angle_deg, 20.0}).status ==
        rt_status::end_stop_clamp);
  const RtOutput other_stop = edge.step({0.001, -2.99 * lock, RtInputKind::wheel_angle_deg, -20.0});
  CHECK((other_stop.status & (rt_status::end_stop_clamp | rt_status::input_error)) ==
        rt_status::end_stop_clamp);
  // The refusal names the field, its value and the range.
  CHECK(edge.step({0.002, 3.01 * lock, RtInputKind::wheel_angle_deg, 0.0}).status ==
        (rt_status::input_error | rt_status::not_integrated));
  CHECK(edge.refusal().field == std::string("wheel_angle_deg"));
  CHECK_THAT(edge.refusal().max, WithinRel(3.0 * lock, 1e-12));
  CHECK_THAT(edge.refusal().min, WithinRel(-3.0 * lock, 1e-12));
}

TEST_CASE("rt step: reset starts at rest, the speed passes through, runs are bit-identical", "[rt]") {
  RtStep a(request(ModelPreset::extended)), b(request(ModelPreset::extended));
  const std::vector<RtInput> in = sweep(lock_deg(a));
  for (std::size_t i = 0; i < in.size(); ++i) {
    RtInput moving = in[i];
    moving.v_m_per_s = 3.5;
    const RtOutput x = a.step(in[i]), y = b.step(moving);
    CHECK(y.v_m_per_s == 3.5);
    RtOutput y0 = y;
    y0.v_m_per_s = 0.0;
    CHECK(same_bits(x, y0));  // the static presets do not depend on the speed
  }
  a.reset();
  const RtOutput restarted = a.step({100.0, 90.0, RtInputKind::wheel_angle_deg, 0.0});
  RtStep fresh(request(ModelPreset::extended));
  CHECK(same_bits(restarted, fresh.step({100.0, 90.0, RtInputKind::wheel_angle_deg, 0.0})));
  CHECK(restarted.valve == Valve::none);  // at rest: no flow, no valve, 0 bar
  CHECK(restarted.p_A_bar == 0.0);
  CHECK(restarted.p_B_bar == 0.0);
}

// Every 2nd sample (2 ms samples: half the work); the emulated controller build every 10th.
#ifndef DUTYCYCLE_TRANSIENT_SAMPLE_STRIDE
#define DUTYCYCLE_TRANSIENT_SAMPLE_STRIDE 2
#endif
constexpr std::size_t transient_sample_stride = DUTYCYCLE_TRANSIENT_SAMPLE_STRIDE;

TEST_CASE("rt step: the transient preset drives at the step's speed (model.md §10)", "[rt]") {
  DutyCycleRequest r = request(ModelPreset::extended);
  r.transient = TransientRequest{};
  RtStep moving(r), standing(r);
  // The chain the step should run, built on its own: the transient duty cycle at the same speed.
  const DutyCycleRun run(r);
  TransientDutyCycle reference(run.chain(), *run.transient_wheels());
  const std::vector<RtInput> in = sweep(lock_deg(moving));
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < in.size(); i += transient_sample_stride) {
    RtInput at_speed = in[i];
    at_speed.v_m_per_s = 2.0;
    const RtOutput x = moving.step(at_speed);
    const TransientDutyCycleSample y = reference.step(in[i].t_s, units::deg_to_rad(in[i].value), 2.0);
    REQUIRE(x.status == (x.status & ~(rt_status::not_integrated | rt_status::input_error)));
    CHECK(std::memcmp(&x.force_N, &y.sample.force_N, sizeof(double)) == 0);  // the same bits
    CHECK(x.v_m_per_s == 2.0);
    largest_difference = std::max(largest_difference, std::abs(x.force_N - standing.step(in[i]).force_N));
  }
  // The speed is not passed through unused: rolling at 2 m/s the shear is a fraction of the
  // standing pivot's (model.md §10's speed table: hundreds of N m at the hubs, kN at the rod).
  CHECK(largest_difference > 500.0);
  // A locked wheel cannot drive: an input error, not integrated, the fail-safe outputs.
  DutyCycleRequest locked = r;
  locked.contact_options.wheel = WheelFreedom::locked;
  RtStep braked(locked);
  CHECK(braked.step({0.0, 10.0, RtInputKind::wheel_angle_deg, 0.0}).status == 0);
  const RtOutput refused = braked.step({0.001, 11.0, RtInputKind::wheel_angle_deg, 1.0});
  CHECK(refused.status == (rt_status::input_error | rt_status::not_integrated));
  CHECK(refused.p_A_bar == 0.0);
  // reset, and a gap longer than transient_gap_s, restart both wheels at rest: bit for bit a
  // fresh step's first sample.
  RtStep fresh(r), fresh2(r);
  const RtInput first{100.0, 90.0, RtInputKind::wheel_angle_deg, 1.5};
  moving.reset();
  CHECK(same_bits(moving.step(first), fresh.step(first)));
  const RtInput later{100.0 + 1.01 * RtInputLimits::transient_gap_s, 90.0, RtInputKind::wheel_angle_deg, 1.5};
  CHECK(same_bits(moving.step(later), fresh2.step(later)));
}

TEST_CASE("rt options: the JSON keys map onto the request, every mistake names its key", "[rt]") {
  const DutyCycleRequest defaults = rt_request(nullptr, nullptr, nullptr, nullptr);
  CHECK(defaults.soil == "fertile-loam");
  CHECK(defaults.tractor == "t4-75-4rm");
  CHECK(defaults.bench == "paper-platform");
  const DutyCycleRequest empty = rt_request("", "", "", "");  // LabVIEW's unwired strings
  CHECK(empty.soil == "fertile-loam");
  CHECK(empty.tractor == "t4-75-4rm");
  const DutyCycleRequest r = rt_request(
      "asphalt", "t6-180", nullptr,
      R"({"model":"extended","wheel":"locked","wheel_load_fraction":0.4,"omega_eps_deg_per_s":2,"sample_rate_hz":1000})");
  CHECK(r.soil == "asphalt");
  CHECK(r.contact_options.preset == ModelPreset::extended);
  CHECK(r.contact_options.wheel == WheelFreedom::locked);
  CHECK(*r.contact_options.wheel_load_fraction == 0.4);
  CHECK(r.omega_eps_deg_per_s == 2.0);
  CHECK(!r.transient);
  // The transient preset: the extended preset's contact and the transient wheels (model.md §10).
  const DutyCycleRequest t =
      rt_request("asphalt", nullptr, nullptr, R"({"model":"transient","wheel":"locked"})");
  CHECK(t.transient);
  CHECK(t.contact_options.preset == ModelPreset::extended);
  CHECK(t.contact_options.wheel == WheelFreedom::locked);
  const auto parameter_of = [](const char* soil, const char* options) {
    try {
      rt_request(soil, nullptr, nullptr, options);
    } catch (const ParameterError& e) {
      return e.parameter();
    } catch (const Error& e) {
      return std::string("Error ") + std::to_string(static_cast<int>(e.code()));
    }
    return std::string("accepted");
  };
  CHECK(parameter_of(nullptr, R"({"modell":"paper"})") == "modell");
  CHECK(parameter_of(nullptr, R"({"model":"fancy"})") == "model");
  CHECK(parameter_of(nullptr, R"({"model":1})") == "model");
  CHECK(parameter_of(nullptr, R"({"wheel_load_N":-5})") == "wheel_load_N");
  CHECK(parameter_of(nullptr, R"({"wheel_load_N":"5"})") == "wheel_load_N");
  CHECK(parameter_of(nullptr, R"({"wheel_load_fraction":1.5})") == "wheel_load_fraction");
  CHECK(parameter_of(nullptr, R"({"wheel_load_N":5000,"wheel_load_fraction":0.5})") == "wheel_load_fraction");
  CHECK(parameter_of(nullptr, R"({"sinkage_m":0})") == "sinkage_m");
  CHECK(parameter_of(nullptr, R"({"omega_eps_deg_per_s":0})") == "omega_eps_deg_per_s");
  CHECK(parameter_of(nullptr, R"({"sample_rate_hz":2e6})") == "sample_rate_hz");
  CHECK(parameter_of(nullptr, R"({"model":"paper","model":"extended"})") == "model");
  CHECK(parameter_of(nullptr, R"([1,2])") == "Error 64");
  CHECK(parameter_of(nullptr, R"({"model":)") == "Error 64");
  CHECK(parameter_of(nullptr, R"({"contact":"/no/such/contact.json"})") == "Error 66");
  CHECK(parameter_of(nullptr, "{}") == "accepted");
  // The transient preset solves its own contact (its K_s is not in soil-sinkage's document).
  const std::string with_contact =
      R"({"model":"transient","contact":")" + data_dir + R"(/soils/asphalt.json"})";
  CHECK(parameter_of(nullptr, with_contact.c_str()) == "contact");
  CHECK(parameter_of(nullptr, R"({"model":"transient"})") == "accepted");
}
