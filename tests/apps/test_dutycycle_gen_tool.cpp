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

using namespace dutycycle;

namespace {
const std::string data_dir = DUTYCYCLE_TEST_DATA_DIR;
constexpr double deg = std::numbers::pi / 180.0;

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

/// ∫F du and Σ∫M dγ over a manoeuvre, both by the trapezoidal rule on the samples (in u for
/// the actuator, in each hub angle for the hubs).
std::pair<double, double> work_balance(const Case& c, Maneuver& m) {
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

TEST_CASE("actuator work equals the work on the hubs", "[dutycycle][work]") {
  const std::string soil =
      GENERATE(std::string("fertile-loam"), std::string("moist-heavy-clay"), std::string("asphalt"));
  const ModelPreset preset = GENERATE(ModelPreset::paper, ModelPreset::extended);
  const Case c(soil, preset);
  const double lock = c.unit.wheel_angle_rad(c.kinematics.half_stroke());
  auto ltl = lock_to_lock(lock, 180 * deg, true, false, 1000.0);
  const auto [actuator, hubs] = work_balance(c, *ltl);
  // Both trapezoid sums approximate the same integral; they differ by O(Δu²) per step
  // (Δu = 25 µm at 1 kHz), far below the 1e-6 the issue asks.
  CHECK(actuator == Approx(hubs).epsilon(1e-6));
  CHECK(actuator > 0);  // a lock-to-lock-and-back cycle takes energy out of the actuator
  auto wave = sine(500 * deg, 0.3, 2.0, 1000.0);
  const auto [a2, h2] = work_balance(c, *wave);
  CHECK(a2 == Approx(h2).epsilon(1e-6));
}

TEST_CASE("Fig. 5.1 lock to lock: full stroke, 3.78 turns, force as a direct evaluation",
          "[dutycycle][paper]") {
  const Run r =
      run(apps::dutycycle_gen, {"--soil", "@soils/fertile-loam.json", "--tractor", "@tractors/t4-75-4rm.json",
                                "--maneuver", "lock-to-lock", "--return"});
  REQUIRE(r.code == 0);
  auto cols = columns_of(r.out);
  const auto& u = cols["u_m"];
  const auto& wheel = cols["wheel_angle_deg"];
  REQUIRE(u.size() > 1000);
  CHECK(*std::min_element(u.begin(), u.end()) == Approx(-0.095).margin(1e-9));  // printed to 1 nm
  CHECK(*std::max_element(u.begin(), u.end()) == Approx(0.095).margin(3e-5));   // one 25 µm step
  const double turns =
      (*std::max_element(wheel.begin(), wheel.end()) - *std::min_element(wheel.begin(), wheel.end())) / 360;
  CHECK(turns == Approx(3.78).margin(0.005));  // model.md §3

  const Case c("fertile-loam");
  for (std::size_t i = 0; i < u.size(); ++i) {
    const AxleKinematicState st = c.kinematics.at(u[i]);
    const double u_dot = cols["u_dot_m_per_s"][i];
    const double sR = std::tanh(st.dgamma_R_du * u_dot / (0.5 * deg));
    const double sL = std::tanh(st.dgamma_L_du * u_dot / (0.5 * deg));
    const double F = actuator_force_N(st, hub_torque_Nm(c.terms, st.gamma_R_rad, sR),
                                      hub_torque_Nm(c.terms, st.gamma_L_rad, sL));
    // The row prints u to 1 nm and F to 1 µN; dF/du is below 1e5 N/m here, so 1e-3 N covers both.
    CHECK(cols["force_N"][i] == Approx(F).margin(1e-3));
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
  CHECK(run(apps::dutycycle_gen, {}).code == 64);  // neither --contact nor --soil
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
  CHECK(resist.delta_p_Pa == Approx(1000.0 / A).epsilon(1e-15));
  const LoadSetPoint back = load_set_point(bench, -1000.0, -0.01);  // moving −u against a −u force
  CHECK(back.valve == Valve::B);
  CHECK(back.delta_p_Pa == Approx(1000.0 / A).epsilon(1e-15));
  const LoadSetPoint assist = load_set_point(bench, -500.0, 0.01);  // the model asks for help
  CHECK(assist.passive_limited);
  CHECK(assist.delta_p_Pa == 0.0);
  const LoadSetPoint high = load_set_point(bench, 1e6, 0.01);
  CHECK(high.bench_limited);
  CHECK(high.delta_p_Pa == bench.pressure_limit_Pa);
  CHECK(load_set_point(bench, 1000.0, 0.0).valve == Valve::none);
}
