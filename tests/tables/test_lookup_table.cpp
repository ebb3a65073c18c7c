// lut-export's tables against a direct evaluation of the model, and the pieces they are built of.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/model/valve_calibration.hpp"
#include "dutycycle/tables/lookup_table.hpp"
#include "dutycycle/usecases/contact_case.hpp"
#include "dutycycle_apps/tool_runner.hpp"
#include "dutycycle_apps/tools.hpp"
#include "support/independent_chain.hpp"
#include "support/scratch_dir.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {

std::string run_tool_text(const ToolFunction& tool, const std::vector<std::string>& args,
                          const std::string& in_text, int expected_code = 0) {
  std::istringstream in(in_text);
  std::ostringstream out, err;
  const int code = run_tool("tool", tool, args, in, out, err);
  INFO(err.str());
  REQUIRE(code == expected_code);
  return out.str();
}

}  // namespace

TEST_CASE("Fig. 5.1 table: every grid point is the model at that position, per direction", "[lut][paper]") {
  const std::string duty_cycle = run_tool_text(
      apps::dutycycle_gen,
      {"--soil", data_dir + "/soils/fertile-loam.json", "--tractor", data_dir + "/tractors/t4-75-4rm.json",
       "--bench", data_dir + "/share/bench/paper-platform.json", "--maneuver", "lock-to-lock", "--return"},
      "");
  const fs::path dir = dutycycle::test::scratch_dir("dutycycle-test-lut");
  const std::string table_path = (dir / "fig51.tsv").string();
  run_tool_text(apps::lut_export,
                {"--bench", data_dir + "/share/bench/paper-platform.json", "-o", table_path}, duty_cycle);
  const auto sidecar = nlohmann::json::parse(slurp(table_path + ".json"));
  const double tolerance = sidecar["grid"]["tolerance_N"];
  CHECK(sidecar["grid"]["max_error_N"].get<double>() <= tolerance);

  // The direct evaluation, independent of the library's torque, statics and chain code
  // (tests/support/independent_chain.hpp), friction at full strength (s = ±1: at 180°/s of
  // steering wheel the hubs turn at ≈ 7°/s, and tanh(7/0.5) = 1 − 1e-12).
  const independent::Chain direct("fertile-loam", "t4-75-4rm", dutycycle_ref::Preset::paper, 1.0);
  const double area = double(direct.bench.load_annulus_m2);
  std::ifstream file(table_path);
  std::string header;
  std::getline(file, header);
  REQUIRE(header.rfind("u_mm\tforce_pos_N\tforce_neg_N\tp_A_bar\tp_B_bar", 0) == 0);
  int rows = 0;
  double worst = 0;
  for (std::string line; std::getline(file, line); ++rows) {
    std::istringstream fields(line);
    double u_mm, pos, neg, pA, pB;
    fields >> u_mm >> pos >> neg >> pA >> pB;  // '.' decimals: the C locale of the test binary
    CAPTURE(u_mm);
    const double F_pos = double(direct.at(u_mm / 1000.0, +1.0).force_N);
    const double F_neg = -double(direct.at(u_mm / 1000.0, -1.0).force_N);
    // A grid value is the linear interpolation of duty-cycle samples Δu = 25 µm apart:
    // Δu²/8·|F''| with |F''| < 1e6 N/m² is < 1e-4 N; u is printed to 1e-6 mm (dF/du < 1e5 N/m:
    // < 1e-4 N) and the force to 1e-3 N (the table's format: 5e-4 N). 1e-3 N covers it (the
    // worst is 5.2e-4 N); the table's own tolerance (1 N) is for the interpolation between grid
    // points, not at them.
    CHECK_THAT(pos, WithinAbs(F_pos, 1e-3));
    CHECK_THAT(neg, WithinAbs(F_neg, 1e-3));
    worst = std::max({worst, std::abs(pos - F_pos), std::abs(neg - F_neg)});
    // Set-points: the force's 1e-3 N over the annulus, plus the printed 1e-4 bar's rounding.
    CHECK_THAT(pA, WithinAbs(std::max(F_pos, 0.0) / area / 1e5, 1e-3 / area / 1e5 + 5e-5));
    CHECK_THAT(pB, WithinAbs(std::max(F_neg, 0.0) / area / 1e5, 1e-3 / area / 1e5 + 5e-5));
  }
  CHECK(worst <= tolerance);  // and so within the sidecar's tolerance, as it claims
  CHECK(rows == sidecar["index"]["points"].get<int>());
  fs::remove_all(dir);
}

TEST_CASE("table branches: sorting, merging, no extrapolation", "[lut]") {
  TableBranch b;
  b.x = {3, 1, 2, 2};
  b.force_N = {30, 10, 18, 22};
  b.normalise();
  REQUIRE(b.x == std::vector<double>{1, 2, 3});
  CHECK(b.force_N[1] == 20.0);  // the mean of the two samples at x = 2
  CHECK(b.at(1.5) == 15.0);     // linear between (1, 10) and (2, 20)
  // Off the midpoint too (a weight taken from the wrong end agrees at the midpoint only):
  // in binary these weights and values are exact.
  CHECK(b.at(1.25) == 12.5);
  CHECK(b.at(2.75) == 27.5);
  CHECK(b.at(1.0) == 10.0);  // the end points themselves
  CHECK(b.at(3.0) == 30.0);
  CHECK_THROWS_AS(b.at(3.5), Error);
  CHECK_THROWS_AS(b.at(0.5), Error);
}

TEST_CASE("grid by tolerance is the smallest that meets it", "[lut]") {
  // A parabola f = x² on [0, 1]: linear interpolation on n points errs by dx²/4 at cell
  // centres, so the smallest grid within 1e-3 has dx ≤ 0.0632: n = 17 (dx = 0.0625).
  DutyCycleBranches source;
  for (int i = 0; i <= 4000; ++i) {
    const double x = i / 4000.0;
    source.positive.x.push_back(x);
    source.positive.force_N.push_back(1000 * x * x);
    source.negative.x.push_back(x);
    source.negative.force_N.push_back(500.0);
  }
  const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  TableOptions options;
  options.tolerance_N = 1000 * 1e-3;
  const LookupTable t = build_table(source, bench, options);
  CHECK(t.x.size() == 17);
  CHECK(t.max_error_N <= 1.0);
  CHECK(t.max_error_N > 0.9);  // dx²/4·1000 = 0.977 N for dx = 1/16, at a sample near a centre
  options.tolerance_N.reset();
  options.points = 16;
  CHECK(build_table(source, bench, options).max_error_N > 1.0);  // one fewer point misses it
}

TEST_CASE("valve calibration inverts each branch and refuses to extrapolate", "[lut][valves]") {
  CalibrationBranch b{{200, 400, 600}, {0, 50e5, 150e5}};
  bool below = false;
  CHECK_THAT(b.command_for(25e5, below), WithinRel(300.0, 1e-15));  // one interpolation
  CHECK_FALSE(below);
  CHECK_THAT(b.command_for(100e5, below), WithinRel(500.0, 1e-15));
  // Off the midpoints: 10 bar is a fifth of the way from 0 to 50 bar, 125 bar three quarters
  // of the way from 50 to 150 bar (one interpolation each, 1e-15).
  CHECK_THAT(b.command_for(10e5, below), WithinRel(240.0, 1e-15));
  CHECK_THAT(b.command_for(125e5, below), WithinRel(550.0, 1e-15));
  CHECK_THROWS_AS(b.command_for(151e5, below), Error);
  CalibrationBranch offset{{200, 400}, {10e5, 50e5}};
  CHECK(offset.command_for(0.0, below) == 200.0);  // below the lowest pressure: fully open
  CHECK(below);
}

TEST_CASE("a malformed provenance line is refused, not copied", "[lut][errors]") {
  // Regression (fuzz_duty_cycle_table): a '# provenance:' object without "version" reached an
  // unchecked lookup. Every field lut-export copies must have provenance_json's shape.
  const std::string rows =
      "t_s,u_m,u_dot_m_per_s,force_N\n0,-0.01,0.01,100\n1,0,0.01,120\n2,0.01,0.01,140\n"
      "3,0.01,-0.01,-90\n4,0,-0.01,-80\n5,-0.01,-0.01,-70\n";
  for (const std::string& line :
       {std::string(R"({"tool":"dutycycle-gen","tractor":"0.1.0","inputs":[],"parameters":{}})"),
        std::string(R"({"tool":"dutycycle-gen","version":"0.1.0","inputs":[{"role":1}],"parameters":{}})"),
        std::string(R"([1,2])")}) {
    const std::string input = "# provenance: " + line + "\n" + rows;
    std::istringstream in(input);
    CHECK_THROWS_WITH(read_duty_cycle(in, "dc.csv", TableIndex::rod_position),
                      Catch::Contains("dc.csv: the '# provenance:' line is not a dutycycle provenance"));
  }
  std::istringstream good(
      "# provenance: {\"tool\":\"dutycycle-gen\",\"version\":\"0.1.0\",\"inputs\":[],"
      "\"parameters\":{}}\n" +
      rows);
  CHECK(read_duty_cycle(good, "dc.csv", TableIndex::rod_position).positive.x.size() == 3);
}
