// The transient CSV's columns (chain/transient_duty_cycle.hpp, model.md §10, §14): each named
// column carries its own wheel's field of the sample, at its printed precision. The physics of
// the columns (M = cos δ·(M_sh + M_roll + M_bu) + M_lift, the sinkage) is checked through the
// executable by tests/cli/test_transient_chain.py.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "dutycycle/chain/transient_duty_cycle.hpp"

using namespace dutycycle;

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line.substr(0, line.find('\n')));
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

}  // namespace

TEST_CASE("transient CSV: each named column is its wheel's output, at its printed precision",
          "[chain][csv]") {
  TransientDutyCycleSample s;
  s.v_m_per_s = 1.25;
  // Every output a distinct value, so that a column that printed another one (a swap, the
  // other wheel's) could not match.
  const auto fill = [](TransientOutputs& o, double base) {
    o.hub_torque_Nm = base + 0.1;
    o.shear_Nm = base + 0.2;
    o.rolling_Nm = base + 0.3;
    o.bulldozing_Nm = base + 0.4;
    o.lift_Nm = base + 0.5;
    o.rolling_resistance_N = base + 0.6;
    o.sinkage_m = base * 1e-3 + 0.012345678;
    o.mobilised_fraction = base * 1e-3 + 0.123456789;
    o.wheel_speed_rad_per_s = base + 0.7;
  };
  fill(s.right, 100.0);
  fill(s.left, 200.0);
  s.right.rolling_Nm = -317.25;  // the signs are kept
  s.left.bulldozing_Nm = -0.000125;

  const std::vector<std::string> header = fields(transient_duty_cycle_csv_header());
  const std::vector<std::string> row = fields(transient_duty_cycle_csv_row(s));
  REQUIRE(header.size() == row.size());
  // The static preset's columns first, unchanged.
  const std::vector<std::string> static_header = fields(duty_cycle_csv_header());
  REQUIRE(header.size() == static_header.size() + 11);
  CHECK(std::vector<std::string>(header.begin(), header.begin() + static_header.size()) == static_header);

  std::map<std::string, std::string> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = row[i];
  REQUIRE(column.size() == header.size());  // no name twice
  // name, value, printed decimals (N·m as the other torques, fractions and metres to 1e-9).
  const std::vector<std::tuple<std::string, double, int>> expected = {
      {"v_m_per_s", s.v_m_per_s, 6},
      {"M_sh_R_Nm", s.right.shear_Nm, 6},
      {"M_sh_L_Nm", s.left.shear_Nm, 6},
      {"mobilised_R", s.right.mobilised_fraction, 9},
      {"mobilised_L", s.left.mobilised_fraction, 9},
      {"sinkage_R_m", s.right.sinkage_m, 9},
      {"sinkage_L_m", s.left.sinkage_m, 9},
      {"M_roll_R_Nm", s.right.rolling_Nm, 6},
      {"M_roll_L_Nm", s.left.rolling_Nm, 6},
      {"M_bu_R_Nm", s.right.bulldozing_Nm, 6},
      {"M_bu_L_Nm", s.left.bulldozing_Nm, 6},
  };
  for (const auto& [name, value, decimals] : expected) {
    INFO(name);
    REQUIRE(column.count(name) == 1);
    const std::string& text = column[name];
    CHECK(text.size() - text.find('.') - 1 == static_cast<std::size_t>(decimals));
    // Within half a unit of the last printed decimal (and a few ulps of the value).
    const double unit = decimals == 6 ? 1e-6 : 1e-9;
    CHECK(std::abs(std::strtod(text.c_str(), nullptr) - value) <= 0.5 * unit + 1e-12);
  }
  // The patch blend λ of model.md §10 is no column (the sinkage field replaces it, §14).
  for (const std::string& name : header) CHECK(name.find("blend") == std::string::npos);
}
