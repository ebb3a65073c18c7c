// axle-kin --per-hub: each hub's share of the actuator force and the hub angles' second
// derivatives (model.md §3–4, §13), appended to the default columns, which stay as they were.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/kinematics/steering_axles.hpp"
#include "dutycycle_apps/tool_runner.hpp"
#include "dutycycle_apps/tools.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;

// Named: a unity build compiles the test files together, anonymous namespaces and all.
namespace axle_kin_tool_test {
namespace {

struct Result {
  int code;
  std::string out, err;
};

Result axle_kin(const std::vector<std::string>& args, const std::string& in = "") {
  std::istringstream input(in);
  std::ostringstream out, err;
  const int code = run_tool("axle-kin", apps::axle_kin, args, input, out, err);
  return {code, out.str(), err.str()};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Column `name` of every row.
std::vector<double> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  CsvReader reader(in, "axle-kin");
  reader.read_header();
  const int c = reader.column(name);
  REQUIRE(c >= 0);
  std::vector<double> values;
  std::vector<std::string> fields;
  while (reader.next(fields)) values.push_back(reader.number(fields, static_cast<std::size_t>(c)));
  return values;
}

}  // namespace

TEST_CASE("axle-kin --per-hub: the shares of force_N and d2gamma/du2, every axle", "[axle-kin][per-hub]") {
  for (const char* id : {"t4-75-4rm", "t6-180", "t6-180-trapezoid", "t6-180-twin-cylinder"}) {
    CAPTURE(id);
    const std::string tractor = data_dir + "/tractors/" + id + ".json";
    const std::vector<std::string> sweep = {"--tractor", tractor, "--points", "41", "--hub-torque-Nm", "850"};
    const Result plain = axle_kin(sweep), per_hub = axle_kin({"--tractor", tractor, "--points", "41",
                                                              "--hub-torque-Nm", "850", "--per-hub"});
    REQUIRE(plain.code == 0);
    REQUIRE(per_hub.code == 0);
    // Opt-in: every default row is the start of its per-hub row, byte for byte.
    const auto a = lines_of(plain.out), b = lines_of(per_hub.out);
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) CHECK(b[k].rfind(a[k] + ",", 0) == 0);
    CHECK(b[0].substr(a[0].size()) ==
          ",force_R_N,force_L_N,d2gamma_R_du2_rad_per_m2,d2gamma_L_du2_rad_per_m2");

    const auto u = column(per_hub.out, "u_m"), F = column(per_hub.out, "force_N"),
               F_R = column(per_hub.out, "force_R_N"), F_L = column(per_hub.out, "force_L_N"),
               g_R = column(per_hub.out, "dgamma_R_du_rad_per_m"),
               g_L = column(per_hub.out, "dgamma_L_du_rad_per_m"),
               gg_R = column(per_hub.out, "d2gamma_R_du2_rad_per_m2"),
               gg_L = column(per_hub.out, "d2gamma_L_du2_rad_per_m2");
    // The second derivatives against central differences of the closed form's first ones, in
    // double from the library (h = 1e-5 m: round-off ε·γ'/h ≈ 5e-10 rad/m²; the truncation
    // h²·γ''''/6 grows toward a trapezoid's lock with γ'' (1300 rad/m² there; measured 2.2e-4,
    // 1.7e-7 of γ''): 1e-4 rad/m² plus 1e-6 of |γ''|).
    const Tractor t = load_tractor(tractor);
    const Bench bench =
        load_bench(data_dir + "/share/bench/" +
                   (std::string(id) == "t6-180-trapezoid" ? "differential" : "paper") + "-platform.json");
    const auto axle = make_steering_axle(t, bench, id);
    const double h = 1e-5;
    for (std::size_t k = 0; k < u.size(); ++k) {
      CAPTURE(k, u[k]);
      // Each share is M·dγ/du of its hub, and force_N their sum: printed to 1 µN each (the
      // shares from 1e-9 rad/m times 850 N·m: 1e-6 N).
      CHECK(std::abs(F_R[k] - 850 * g_R[k]) <= 2e-6);
      CHECK(std::abs(F_L[k] - 850 * g_L[k]) <= 2e-6);
      CHECK(std::abs(F_R[k] + F_L[k] - F[k]) <= 2e-6);
      if (k == 0 || k + 1 == u.size()) continue;  // the stops: no central difference
      const auto minus = axle->at(u[k] - h), plus = axle->at(u[k] + h);
      CHECK(std::abs(gg_R[k] - (plus.dgamma_R_du - minus.dgamma_R_du) / (2 * h)) <=
            1e-4 + 1e-6 * std::abs(gg_R[k]));
      CHECK(std::abs(gg_L[k] - (plus.dgamma_L_du - minus.dgamma_L_du) / (2 * h)) <=
            1e-4 + 1e-6 * std::abs(gg_L[k]));
    }
  }

  SECTION("filter mode: each row's own hub torques") {
    const Result r =
        axle_kin({"--from", "u_m", "--per-hub"}, "u_m,M_R_Nm,M_L_Nm\n0.03,900,-200\n-0.08,10,4000\n");
    REQUIRE(r.code == 0);
    const auto F_R = column(r.out, "force_R_N"), F_L = column(r.out, "force_L_N"),
               g_R = column(r.out, "dgamma_R_du_rad_per_m"), g_L = column(r.out, "dgamma_L_du_rad_per_m");
    REQUIRE(F_R.size() == 2);
    CHECK(std::abs(F_R[0] - 900 * g_R[0]) <= 1e-5);  // 1e-9 rad/m printed, times 4000 N·m at most
    CHECK(std::abs(F_L[0] + 200 * g_L[0]) <= 1e-5);
    CHECK(std::abs(F_R[1] - 10 * g_R[1]) <= 1e-5);
    CHECK(std::abs(F_L[1] - 4000 * g_L[1]) <= 1e-5);
  }

  SECTION("closed form only: the multibody model solves first derivatives") {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"--per-hub", "--solver", "multibody"},
          std::vector<std::string>{"--per-hub", "--compare"},
          std::vector<std::string>{"--per-hub", "--plan-view", "--tractor", "t6-180-trapezoid"}}) {
      const Result r = axle_kin(args);
      CHECK(r.code == 64);
      // The multibody solver by its own reason; --compare and --plan-view by the mode table's.
      CHECK_THAT(r.err, Catch::Contains("--per-hub adds the closed form's columns") ||
                            Catch::Contains("--per-hub does not apply to"));
      CHECK(r.out.empty());
    }
  }
}

}  // namespace axle_kin_tool_test
