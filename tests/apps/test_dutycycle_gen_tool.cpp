// dutycycle-gen: energy balance, agreement with a direct evaluation, the piped and direct
// contact forms, and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "dutycycle/chain/duty_cycle.hpp"
#include "dutycycle/chain/maneuver.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/through_rod_axle.hpp"
#include "dutycycle/usecases/contact_case.hpp"
#include "dutycycle_apps/tool_runner.hpp"
#include "dutycycle_apps/tools.hpp"
#include "support/independent_chain.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

struct Run {
  int code;
  std::string out, err;
};

Run run(const dutycycle::ToolFunction& tool, std::vector<std::string> args,
        const std::string& stdin_text = "") {
  for (auto& a : args)
    if (a.starts_with("@")) a = data_dir + "/" + a.substr(1);
  std::istringstream in(stdin_text);
  std::ostringstream out, err;
  const int code = run_tool("tool", tool, args, in, out, err);
  return {code, out.str(), err.str()};
}

/// The CSV rows of a duty cycle as columns of numbers (text columns are skipped).
std::map<std::string, std::vector<double>> columns_of(const std::string& csv) {
  std::istringstream in(csv);
  CsvReader reader(in, "output");
  const auto header = reader.read_header();
  std::map<std::string, std::vector<double>> columns;
  std::vector<std::string> fields;
  while (reader.next(fields))
    for (std::size_t i = 0; i < header.size(); ++i) {
      double v = 0;
      if (parse_finite_double(fields[i], v)) columns[header[i]].push_back(v);
    }
  return columns;
}

struct Case {
  Tractor tractor = load_tractor(data_dir + "/tractors/t4-75-4rm.json");
  Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  AxleKinematics kinematics{tractor.linkage, bench.steering_cylinder.stroke_m};
  ThroughRodAxle axle{tractor.linkage, bench.steering_cylinder};
  SteeringUnit unit{bench};
  TorqueTerms terms;
  explicit Case(const std::string& soil, ModelPreset preset = ModelPreset::paper) {
    ContactCaseOptions options;
    options.preset = preset;
    terms = solve_contact_case(read_json_document(data_dir + "/soils/" + soil + ".json"),
                               read_json_document(data_dir + "/tractors/t4-75-4rm.json"), options)
                .terms;
  }
};

/// Actuator work ∫F du and hub work Σ∫M dγ over the full stroke, moving toward +u, for the
/// chain with the given torque terms. Neither side sees dγ/du the same way: the actuator side
/// takes the chain's force F (which the library forms as Σ M·dγ/du) at the nodes of a composite
/// Simpson rule in u; the hub side integrates M in the hub angle itself, from hub angles γ(u)
/// only, by the midpoint rule Σ M(γ̄)·Δγ per side. A wrong dγ/du anywhere (a factor, a sign,
/// the printed cos(β − α)) breaks the balance wherever M is not zero.
std::pair<double, double> stroke_work(const Case& c, const TorqueTerms& terms) {
  const DutyCycleChain chain(c.axle, c.unit, c.bench, terms, 0.5 * deg);
  const double half = c.kinematics.half_stroke(), u_dot = 0.025;  // ≈ 180°/s of steering wheel
  const auto force = [&](double u) {
    return chain.at_rod(0.0, c.unit.wheel_angle_rad(u), u, u_dot, false).force_N;
  };
  constexpr int simpson_intervals = 2000;  // h = 95 µm
  const double h = 2 * half / simpson_intervals;
  double actuator = force(-half) + force(half);
  for (int i = 1; i < simpson_intervals; ++i) actuator += (i % 2 ? 4 : 2) * force(-half + i * h);
  actuator *= h / 3;
  // s = tanh(γ̇/ω_ε) = 1 at these rates (γ̇ ≈ 0.15 rad/s ≫ ω_ε = 0.0087 rad/s), on both sides.
  constexpr int hub_intervals = 20000;
  double hubs = 0.0;
  AxleKinematicState previous = c.kinematics.at(-half);
  for (int i = 1; i <= hub_intervals; ++i) {
    const AxleKinematicState next =
        c.kinematics.at(i == hub_intervals ? half : -half + i * 2 * half / hub_intervals);
    for (const auto& [g0, g1] : {std::pair{previous.gamma_R_rad, next.gamma_R_rad},
                                 std::pair{previous.gamma_L_rad, next.gamma_L_rad}})
      hubs += hub_torque_Nm(terms, (g0 + g1) / 2, 1.0) * (g1 - g0);
    previous = next;
  }
  return {actuator, hubs};
}

/// ∫F du and Σ∫M dγ over a manoeuvre, both by the trapezoidal rule on its samples (in u for
/// the actuator, in each hub angle for the hubs): the sampled chain, reversals and the
/// regularised sign included.
std::pair<double, double> maneuver_work(const Case& c, Maneuver& m) {
  const DutyCycleChain chain(c.axle, c.unit, c.bench, c.terms, 0.5 * deg);
  ManeuverSample sample;
  REQUIRE(m.next(sample));
  DutyCycleSample previous = chain.at(sample.t_s, sample.wheel_angle_rad, sample.wheel_rate_rad_per_s);
  double actuator = 0, hubs = 0;
  while (m.next(sample)) {
    const DutyCycleSample s = chain.at(sample.t_s, sample.wheel_angle_rad, sample.wheel_rate_rad_per_s);
    actuator += 0.5 * (s.force_N + previous.force_N) * (s.u_m - previous.u_m);
    hubs += 0.5 * (s.M_R_Nm + previous.M_R_Nm) * (s.gamma_R_deg - previous.gamma_R_deg) * deg +
            0.5 * (s.M_L_Nm + previous.M_L_Nm) * (s.gamma_L_deg - previous.gamma_L_deg) * deg;
    previous = s;
  }
  return {actuator, hubs};
}
}  // namespace

TEST_CASE("actuator work equals the work on the hubs, for torques that vary along the stroke",
          "[dutycycle][work]") {
  const std::string soil =
      GENERATE(std::string("fertile-loam"), std::string("moist-heavy-clay"), std::string("asphalt"));
  const ModelPreset preset = GENERATE(ModelPreset::paper, ModelPreset::extended);
  CAPTURE(soil, to_string(preset));
  const Case c(soil, preset);
  // The model's own torques (they vary with γ through the lift term), and a made-up set whose
  // lift dominates: M(γ) changes sign across the stroke, so a local error in dγ/du cannot hide
  // behind a constant torque (∫ const·dγ only sees the end points).
  TorqueTerms varying = c.terms;
  varying.shear_Nm = 150.0;
  varying.bulldozing_Nm = varying.rolling_Nm = 0.0;
  varying.lift_amplitude_Nm = 4000.0;
  for (const TorqueTerms& terms : {c.terms, varying}) {
    const auto [actuator, hubs] = stroke_work(c, terms);
    // Simpson in u errs by h⁴·F''''/180 ≈ 1e-14 relative; the midpoint rule in γ by at most
    // Δγ²/24·|M''/M| ≤ 3e-11 (Δγ ≈ 2.7e-5 rad; the lift's sin γ has |M''| ≤ |M|). They agree
    // to 2e-13; 1e-10 is three times the bound.
    CHECK_THAT(actuator, WithinRel(hubs, 1e-10));
  }
  // And through a manoeuvre: both trapezoid sums approximate the same integral; they differ
  // by O(Δu²) per step (Δu = 25 µm at 1 kHz), below 1e-6 of the work.
  const double lock = c.unit.wheel_angle_rad(c.kinematics.half_stroke());
  auto ltl = lock_to_lock(lock, 180 * deg, true, false, 1000.0);
  const auto [actuator, hubs] = maneuver_work(c, *ltl);
  CHECK_THAT(actuator, WithinRel(hubs, 1e-6));
  CHECK(actuator > 0);  // a lock-to-lock-and-back cycle takes energy out of the actuator
  auto wave = sine(500 * deg, 0.3, 2.0, 1000.0);
  const auto [a2, h2] = maneuver_work(c, *wave);
  CHECK_THAT(a2, WithinRel(h2, 1e-6));
}

TEST_CASE("Fig. 5.1 lock to lock: full stroke, 3.78 turns, every physics column as a direct evaluation",
          "[dutycycle][paper]") {
  const Run r =
      run(apps::dutycycle_gen, {"--soil", "@soils/fertile-loam.json", "--tractor", "@tractors/t4-75-4rm.json",
                                "--maneuver", "lock-to-lock", "--return"});
  REQUIRE(r.code == 0);
  auto cols = columns_of(r.out);
  const auto& u = cols["u_m"];
  const auto& wheel = cols["wheel_angle_deg"];
  REQUIRE(u.size() > 1000);
  const Case c("fertile-loam");
  const double half = c.kinematics.half_stroke();
  const double step = c.unit.rod_position_m(180 * deg) / 1000;  // 180°/s at 1 kHz: 25.2 µm
  // The manoeuvre starts on one stop (printed to 1 nm) and turns round within a step of the
  // other, never past it.
  CHECK_THAT(*std::min_element(u.begin(), u.end()), WithinAbs(-half, 1e-9));
  CHECK(*std::max_element(u.begin(), u.end()) <= half + 1e-9);
  CHECK(*std::max_element(u.begin(), u.end()) > half - step);
  const double turns =
      (*std::max_element(wheel.begin(), wheel.end()) - *std::min_element(wheel.begin(), wheel.end())) / 360;
  CHECK_THAT(turns, WithinAbs(3.78, 0.005));  // model.md §3, quoted to 0.01 turn
  CHECK_THAT(turns, WithinAbs(c.unit.lock_to_lock_turns(), 180.0 / 1000 / 360));  // within one sample

  // Independently of the library's torque, statics and chain code (tests/support).
  const independent::Chain direct("fertile-loam", "t4-75-4rm", dutycycle_ref::Preset::paper, 1.0);
  for (std::size_t i = 0; i < u.size(); ++i) {
    CAPTURE(i, u[i]);
    const double u_dot = cols["u_dot_m_per_s"][i];
    const independent::Chain::Sample s = direct.at(u[i], u_dot);
    // The row prints u to 1 nm (γ' ≤ 8 rad/m: 1e-8 rad = 6e-7°) and angles to 1e-6°.
    CHECK_THAT(cols["gamma_R_deg"][i], WithinAbs(double(s.gamma_R) / deg, 2e-6));
    CHECK_THAT(cols["gamma_L_deg"][i], WithinAbs(double(s.gamma_L) / deg, 2e-6));
    // Torques: the reference's terms agree to 1e-9 (≈ 3e-7 N·m); u rounded to 1 nm moves the
    // lift by (A/2)·cos(γ/2)·γ'·0.5 nm ≈ 1.3e-6 N·m; printed to 1e-6 N·m. 1e-5 N·m.
    CHECK_THAT(cols["M_R_Nm"][i], WithinAbs(double(s.M_R), 1e-5));
    CHECK_THAT(cols["M_L_Nm"][i], WithinAbs(double(s.M_L), 1e-5));
    // Force: dF/du < 1e5 N/m over the 0.5 nm rounding of u is 5e-5 N; the differenced dγ/du
    // 2e-11 relative of ≤ 5 kN; printed to 1e-6 N. 2e-4 N.
    CHECK_THAT(cols["force_N"][i], WithinAbs(double(s.force_N), 2e-4));
    // Δp: 2e-4 N over 1589.6 mm² is 1.3e-6 bar, printed to 1e-6 bar. 3e-6 bar.
    CHECK_THAT(cols["delta_p_bar"][i], WithinAbs(double(direct.delta_p_Pa(s.force_N, u_dot)) / 1e5, 3e-6));
  }
}

TEST_CASE("soil-sinkage | dutycycle-gen --contact - gives the direct form's bytes", "[dutycycle][pipe]") {
  for (const std::vector<std::string>& contact_options :
       {std::vector<std::string>{}, std::vector<std::string>{"--model", "extended", "--wheel", "locked"}}) {
    std::vector<std::string> sinkage_args = {"--soil", "@soils/moist-heavy-clay.json", "--tractor",
                                             "@tractors/t6-180.json"};
    sinkage_args.insert(sinkage_args.end(), contact_options.begin(), contact_options.end());
    const Run contact = run(apps::soil_sinkage, sinkage_args);
    REQUIRE(contact.code == 0);
    const Run piped = run(apps::dutycycle_gen,
                          {"--contact", "-", "--tractor", "@tractors/t6-180.json", "--return"}, contact.out);
    std::vector<std::string> direct_args = sinkage_args;
    direct_args.insert(direct_args.end(), {"--return"});
    const Run direct = run(apps::dutycycle_gen, direct_args);
    REQUIRE(piped.code == 0);
    REQUIRE(direct.code == 0);
    CHECK(piped.out == direct.out);
  }
}

TEST_CASE("dutycycle-gen: bad input", "[dutycycle][errors]") {
  const auto file_run = [](const std::string& log) {
    return run(apps::dutycycle_gen, {"--soil", "@soils/fertile-loam.json", "--maneuver", "file"}, log);
  };
  CHECK_THAT(file_run("t_s,wheel_angle_deg\n0,0\n1,10\n0.5,5\n").err,
             Catch::Contains("<stdin>:4: t_s = 0.5 does not increase"));
  CHECK_THAT(file_run("t_s,wheel_angle_deg\n0,0\n0,10\n").err, Catch::Contains("does not increase"));
  CHECK_THAT(file_run("t_s,angle\n0,0\n").err, Catch::Contains("needs columns t_s and wheel_angle_deg"));
  CHECK_THAT(file_run("t_s,wheel_angle_deg\n0,nan\n").err, Catch::Contains("is not a finite number"));
  CHECK_THAT(file_run("t_s,wheel_angle_deg\n").err, Catch::Contains("no samples"));
  CHECK_THAT(file_run("").err, Catch::Contains("empty input"));
  CHECK_THAT(file_run("t_s,wheel_angle_deg\n0," + std::string(4 << 20, '1') + "\n").err,
             Catch::Contains("line longer than"));
  CHECK(file_run("t_s,wheel_angle_deg\n0,0\n1,10\n0.5,5\n").code == 65);
  const Run zero =
      run(apps::dutycycle_gen, {"--soil", "@soils/fertile-loam.json", "--wheel-rate-deg-per-s", "0"});
  CHECK(zero.code == 64);
  const Run slow = run(apps::dutycycle_gen, {"--soil", "@soils/fertile-loam.json", "--sample-rate-hz", "1"});
  CHECK(slow.code == 64);
  CHECK_THAT(slow.err, Catch::Contains("cannot resolve"));
  CHECK(run(apps::dutycycle_gen, {"--soil", "fertile-loam", "--contact", "-"}).code == 64);  // both
  const Run bad_contact =
      run(apps::dutycycle_gen, {"--contact", "-"}, "{\"$schema\": \"soil-sinkage.schema.json\"}");
  CHECK(bad_contact.code == 65);
  CHECK_THAT(bad_contact.err, Catch::Contains("<stdin>"));
}

TEST_CASE("load generator: passive and bench limits are flagged", "[dutycycle][valves]") {
  const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  const double A = bench.load_cylinder.annulus_area_m2();
  const LoadSetPoint resist = load_set_point(bench, 1000.0, 0.01);
  CHECK(resist.valve == Valve::A);
  CHECK_THAT(resist.delta_p_Pa, WithinRel(1000.0 / A, 1e-15));      // one division
  const LoadSetPoint back = load_set_point(bench, -1000.0, -0.01);  // moving −u against a −u force
  CHECK(back.valve == Valve::B);
  CHECK_THAT(back.delta_p_Pa, WithinRel(1000.0 / A, 1e-15));
  const LoadSetPoint assist = load_set_point(bench, -500.0, 0.01);  // the model asks for help
  CHECK(assist.passive_limited);
  CHECK(assist.delta_p_Pa == 0.0);
  const LoadSetPoint high = load_set_point(bench, 1e6, 0.01);
  CHECK(high.bench_limited);
  CHECK(high.delta_p_Pa == bench.pressure_limit_Pa);
  CHECK(load_set_point(bench, 1000.0, 0.0).valve == Valve::none);
}
