// Shipped catalogs load, convert to SI as model.md §1–2 says, and bad catalogs are rejected
// with the file and JSON pointer in the message.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <regex>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/model/bench.hpp"
#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "support/scratch_dir.hpp"
#include "support/test_support.hpp"
#include "terramechanics/reference_catalog.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

std::string read(const std::string& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), {}};
}

/// Writes `text` to a scratch file and returns its path.
std::string scratch(const std::string& name, const std::string& text) {
  const auto dir = dutycycle::test::scratch_dir("dutycycle-test-catalogs", /*fresh=*/false);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The message of the Error that `load` throws, after checking its exit code.
template <class F>
std::string error_of(F&& load, ExitCode expected) {
  try {
    load();
  } catch (const Error& e) {
    CHECK(e.code() == expected);
    return e.what();
  }
  FAIL("no error thrown");
  return {};
}
}  // namespace

TEST_CASE("shipped soils load in SI units", "[catalog][soil]") {
  const Soil fl = load_soil(data_dir + "/soils/fertile-loam.json");
  CHECK_FALSE(fl.rigid);
  // Table 4.1 in kN/m^(n+1), kN/m^(n+2), kN/m^3: x1000 exactly (decimal literals, so exact to
  // the last bit of the parsed double).
  CHECK(fl.k_c == 60.0);
  CHECK(fl.k_phi == 5880000.0);
  CHECK(fl.unit_weight_N_per_m3 == 14000.0);
  CHECK(fl.n == 1.01);
  CHECK_THAT(fl.friction_angle_rad, WithinRel(29.8 * deg, 1e-15));  // one rounding
  const Soil mhc = load_soil(data_dir + "/soils/moist-heavy-clay.json");
  CHECK(mhc.n == 0.11);
  CHECK(mhc.cohesion_Pa == 20690.0);
  const Soil ssl = load_soil(data_dir + "/soils/standard-sandy-loam.json");
  CHECK(ssl.k_phi == 1515040.0);
  const Soil asphalt = load_soil(data_dir + "/soils/asphalt.json");
  CHECK(asphalt.rigid);
  CHECK(asphalt.friction_coefficient == 0.75);
  CHECK(asphalt.rolling_resistance_coefficient == 0.02);
  // K_e (model.md §14): every deformable soil's representative 2e8 Pa/m, none on asphalt.
  for (const Soil* s : {&fl, &mhc, &ssl}) CHECK(s->elastic_unloading_modulus_Pa_per_m == 2e8);
  CHECK_FALSE(asphalt.elastic_unloading_modulus_Pa_per_m);
}

TEST_CASE("shipped tractors and bench load", "[catalog][tractor][bench]") {
  const Tractor t4 = load_tractor(data_dir + "/tractors/t4-75-4rm.json");
  CHECK(t4.front_axle_load_N == 8829.0);
  CHECK(t4.tyre.width_m == 0.280);
  CHECK(t4.tyre.radius_m == 0.450);
  CHECK_THAT(t4.kingpin_angle_rad, WithinRel(7.5 * deg, 1e-15));  // one rounding
  CHECK(t4.linkage.representative);
  const Tractor t6 = load_tractor(data_dir + "/tractors/t6-180.json");
  CHECK(t6.front_axle_load_N == 27755.0);
  CHECK(t6.tyre.radius_m == 0.670);

  const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  // model.md §2: the annulus π/4·(D² − d²) of the Ognibene 57/35 is 1589.6 mm² (given to
  // 0.1 mm²); and the formula itself from the catalog's bore and rod (1e-15: a few roundings).
  CHECK_THAT(bench.steering_cylinder.annulus_area_m2() * 1e6, WithinAbs(1589.6, 0.05));
  CHECK_THAT(bench.steering_cylinder.annulus_area_m2(),
             WithinRel(std::numbers::pi / 4 * (0.057 * 0.057 - 0.035 * 0.035), 1e-15));
  CHECK(bench.load_cylinder.annulus_area_m2() == bench.steering_cylinder.annulus_area_m2());
  CHECK(bench.pressure_limit_Pa == 21e6);
  CHECK(bench.valve_A.direction == "+u");
  CHECK(bench.valve_B.direction == "-u");
}

TEST_CASE("the trapezoid tractors and the differential bench load as their JSON says", "[catalog][axles]") {
  const Tractor through = load_tractor(data_dir + "/tractors/t6-180.json");
  CHECK(through.linkage_type == LinkageType::through_rod);  // no type: the default
  CHECK_FALSE(through.single_cylinder);
  // The transient preset's vehicle (model.md §10): the wheelbase of its axle variants, a track.
  REQUIRE(through.wheelbase_m);
  CHECK(*through.wheelbase_m == 2.64);
  REQUIRE(through.front_track_m);
  CHECK(*through.front_track_m == 1.85);
  const Tractor single = load_tractor(data_dir + "/tractors/t6-180-trapezoid.json");
  REQUIRE(single.linkage_type == LinkageType::single_cylinder);
  REQUIRE(single.single_cylinder);
  CHECK_FALSE(single.twin_cylinder);
  const SingleCylinderLinkage& k = *single.single_cylinder;
  CHECK(k.representative);
  CHECK(k.trapezoid.kingpin_R.x_m == 0.725);
  CHECK(k.trapezoid.kingpin_L.x_m == -0.725);
  CHECK(k.trapezoid.arm_R.x_m == 0.672);
  CHECK(k.trapezoid.arm_R.y_m == -0.193);
  CHECK(k.trapezoid.arm_L.x_m == -0.672);
  CHECK(k.trapezoid.track_rod_length_m == 1.344);
  CHECK(k.trapezoid.inner_lock_angle_rad == 50 * deg);  // the same product of two doubles
  CHECK(k.cylinder_side == Side::right);
  CHECK(k.cylinder.cylinder.bore_m == 0.070);
  CHECK(k.cylinder.cylinder.rod_m == 0.040);
  CHECK_FALSE(k.cylinder.cylinder.through_rod);
  CHECK(k.cylinder.retracted_length_m == 0.430);
  CHECK(k.cylinder.base.x_m == 0.155);
  CHECK(k.cylinder.rod_end.y_m == -0.145);
  CHECK(*single.wheelbase_m == 2.64);
  // Its front track (model.md §10) is its own kingpins' spacing (§13), not the through rod's 1.85 m:
  // the transient preset drives the axle this catalog steers. Exact: 2 × 0.725 is 1.45 to the bit.
  REQUIRE(single.front_track_m);
  CHECK(*single.front_track_m == k.trapezoid.kingpin_R.x_m - k.trapezoid.kingpin_L.x_m);
  const Tractor twin = load_tractor(data_dir + "/tractors/t6-180-twin-cylinder.json");
  REQUIRE(twin.linkage_type == LinkageType::twin_cylinder);
  CHECK(twin.twin_cylinder->cylinder_R.base.x_m == 0.155);
  CHECK(twin.twin_cylinder->cylinder_L.base.x_m == -0.155);
  CHECK(twin.twin_cylinder->cylinder_L.cylinder.bore_m == 0.050);
  REQUIRE(twin.front_track_m);
  CHECK(*twin.front_track_m ==
        twin.twin_cylinder->trapezoid.kingpin_R.x_m - twin.twin_cylinder->trapezoid.kingpin_L.x_m);

  const Bench bench = load_bench(data_dir + "/share/bench/differential-platform.json");
  CHECK_FALSE(bench.load_cylinder.through_rod);
  CHECK(bench.valve_A_chamber == Chamber::annulus);
  // π/4·(0.070² − 0.040²) = 2591.8 mm² toward +u (valve A), π/4·0.070² = 3848.5 mm² toward −u.
  CHECK_THAT(bench.load_area_m2(+1) * 1e6, Catch::Matchers::WithinAbs(2591.81393921158, 1e-9));
  CHECK_THAT(bench.load_area_m2(-1) * 1e6, Catch::Matchers::WithinAbs(3848.45100064750, 1e-9));
  CHECK(std::string(bench.load_chamber(+1)) == "annulus");
  CHECK(std::string(bench.load_chamber(-1)) == "bore");
  const Bench paper = load_bench(data_dir + "/share/bench/paper-platform.json");
  CHECK(paper.load_area_m2(+1) == paper.load_cylinder.annulus_area_m2());  // bit for bit
  CHECK(paper.load_area_m2(-1) == paper.load_cylinder.annulus_area_m2());
}

TEST_CASE("bad soil catalogs name the file and the JSON pointer", "[catalog][errors]") {
  const std::string fl = read(data_dir + "/soils/fertile-loam.json");
  const std::string asphalt = read(data_dir + "/soils/asphalt.json");

  const auto negative = scratch("negative.json", replaced(fl, "\"n\": 1.01", "\"n\": -1"));
  CHECK_THAT(error_of([&] { load_soil(negative); }, ExitCode::data),
             Catch::Contains("negative.json: /n: value -1"));

  const auto rigid_k = scratch("rigid-k.json", replaced(asphalt, "\"friction_coefficient\": 0.75",
                                                        "\"friction_coefficient\": 0.75, \"k_c\": 1"));
  CHECK_THAT(error_of([&] { load_soil(rigid_k); }, ExitCode::data),
             Catch::Contains("/k_c: a rigid surface has no soil parameters"));

  const auto rigid_ke =
      scratch("rigid-ke.json",
              replaced(asphalt, "\"friction_coefficient\": 0.75",
                       "\"friction_coefficient\": 0.75, \"elastic_unloading_modulus_Pa_per_m\": 2e8"));
  CHECK_THAT(
      error_of([&] { load_soil(rigid_ke); }, ExitCode::data),
      Catch::Contains("rigid-ke.json: /elastic_unloading_modulus_Pa_per_m: a rigid surface does not sink"));
  const auto negative_ke =
      scratch("negative-ke.json", replaced(fl, "\"elastic_unloading_modulus_Pa_per_m\": 2e8",
                                           "\"elastic_unloading_modulus_Pa_per_m\": -2e8"));
  CHECK_THAT(error_of([&] { load_soil(negative_ke); }, ExitCode::data),
             Catch::Contains("negative-ke.json: /elastic_unloading_modulus_Pa_per_m: value -200000000"));

  const auto missing = scratch("missing.json", replaced(fl, "\"k_phi\": 5880000,", ""));
  CHECK_THAT(error_of([&] { load_soil(missing); }, ExitCode::data), Catch::Contains("/k_phi: missing"));

  const auto duplicate = scratch("duplicate.json", replaced(fl, "\"n\": 1.01", "\"n\": 1.01, \"n\": 2"));
  CHECK_THAT(error_of([&] { load_soil(duplicate); }, ExitCode::data), Catch::Contains("/n: duplicate key"));

  const auto unknown = scratch("unknown.json", replaced(fl, "\"n\": 1.01", "\"n\": 1.01, \"k_fi\": 2"));
  CHECK_THAT(error_of([&] { load_soil(unknown); }, ExitCode::data), Catch::Contains("/k_fi: unknown key"));

  const auto truncated = scratch("truncated.json", fl.substr(0, fl.size() / 2));
  CHECK_THAT(error_of([&] { load_soil(truncated); }, ExitCode::data),
             Catch::Matches(".*truncated\\.json:[0-9]+:[0-9]+: malformed JSON.*"));

  // Regression (fuzz_valve_calibration): a number beyond double's range was an internal error.
  const auto overflow = scratch("overflow.json", replaced(fl, "\"k_c\": 60", "\"k_c\": 2.1e790"));
  CHECK_THAT(error_of([&] { load_soil(overflow); }, ExitCode::data),
             Catch::Contains("overflow.json: malformed JSON: number overflow parsing '2.1e790'"));

  const auto wrong_kind = data_dir + "/tractors/t6-180.json";
  CHECK_THAT(error_of([&] { load_soil(wrong_kind); }, ExitCode::data),
             Catch::Contains("/$schema: \"tractor.schema.json\" but expected \"soil.schema.json\""));

  CHECK_THAT(error_of([&] { load_soil(data_dir + "/soils/no-such-soil.json"); }, ExitCode::no_input),
             Catch::Contains("no-such-soil.json: cannot open"));
  CHECK_THAT(error_of([&] { load_soil(data_dir + "/soils"); }, ExitCode::no_input),
             Catch::Contains("is a directory"));
}

TEST_CASE("bad tractors are rejected with the reason", "[catalog][errors]") {
  const std::string t4 = read(data_dir + "/tractors/t4-75-4rm.json");
  const auto wide = scratch("wide.json", replaced(t4, "\"width_m\": 0.280", "\"width_m\": 0.95"));
  CHECK_THAT(error_of([&] { load_tractor(wide); }, ExitCode::data), Catch::Contains("0 < b < 2r"));
  const auto steep =
      scratch("steep.json", replaced(t4, "\"kingpin_angle_deg\": 7.5", "\"kingpin_angle_deg\": 30"));
  CHECK_THAT(error_of([&] { load_tractor(steep); }, ExitCode::data),
             Catch::Contains("/kingpin_angle_deg: value 30"));
  const auto short_rod =
      scratch("short.json", replaced(t4, "\"tie_rod_length_m\": 0.400", "\"tie_rod_length_m\": 0.1"));
  CHECK_THAT(error_of([&] { load_tractor(short_rod); }, ExitCode::data),
             Catch::Contains("cannot reach the cylinder axis straight ahead"));
}

TEST_CASE("a soil's K_e is checked beyond the schema, with the reason (model.md §14)", "[catalog][soil]") {
  Soil soil = load_soil(data_dir + "/soils/fertile-loam.json");
  CHECK_NOTHROW(check_soil(soil, "loam"));
  // The range's ends are accepted, just beyond them and non-finite values are not.
  for (const double K : {min_elastic_unloading_modulus_Pa_per_m, max_elastic_unloading_modulus_Pa_per_m}) {
    soil.elastic_unloading_modulus_Pa_per_m = K;
    CHECK_NOTHROW(check_soil(soil, "loam"));
  }
  for (const double K : {-2e8, 0.0, 0.99e5, 1.01e15, std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()}) {
    soil.elastic_unloading_modulus_Pa_per_m = K;
    CHECK_THAT(error_of([&] { check_soil(soil, "loam"); }, ExitCode::data),
               Catch::Contains("loam: elastic_unloading_modulus_Pa_per_m = ") &&
                   Catch::Contains("expected an elastic unloading modulus K_e in [1e5, 1e15] Pa/m"));
  }
  Soil asphalt = load_soil(data_dir + "/soils/asphalt.json");
  asphalt.elastic_unloading_modulus_Pa_per_m = 2e8;
  CHECK_THAT(error_of([&] { check_soil(asphalt, "asphalt"); }, ExitCode::data),
             Catch::Contains("a rigid surface does not sink"));
}

TEST_CASE("filter-mode soil parameters are range-checked like catalog values", "[catalog][soil]") {
  Soil soil = load_soil(data_dir + "/soils/fertile-loam.json");
  set_soil_parameter(soil, "n", -0.5);
  CHECK_THROWS_AS(check_soil(soil, "row"), Error);
  Soil asphalt = load_soil(data_dir + "/soils/asphalt.json");
  CHECK_THROWS_AS(set_soil_parameter(asphalt, "k_c", 1.0), Error);
  set_soil_parameter(asphalt, "friction_coefficient", 0.6);
  CHECK(asphalt.friction_coefficient == 0.6);
  Soil fl = load_soil(data_dir + "/soils/fertile-loam.json");
  set_soil_parameter(fl, "friction_angle_deg", 30.0);
  CHECK_THAT(fl.friction_angle_rad, WithinRel(30.0 * deg, 1e-15));  // one rounding
}

TEST_CASE("the loaders agree with an independent reading of every shipped catalog", "[catalog][reference]") {
  // tests/terramechanics/reference_catalog.hpp parses the same files with nlohmann::json into
  // long double and converts to SI itself. A stored SI value is the nearest double to the
  // decimal (1 ulp: 2.3e-16, allowing for double rounding through long double); degrees become
  // radians with one more rounding (4.5e-16); the annulus π/4·(D² − d²) cancels by a factor
  // (D² + d²)/(D² − d²) = 2.2 (1e-15).
  namespace fs = std::filesystem;
  const auto same = [](double library, long double reference, double tolerance) {
    CHECK_THAT(library, WithinRel(double(reference), tolerance));
  };
  int soils = 0, tractors = 0;
  for (const auto& entry : fs::directory_iterator(data_dir + "/soils")) {
    CAPTURE(entry.path().string());
    const Soil s = load_soil(entry.path().string());
    const dutycycle_ref::Soil r = dutycycle_ref::read_soil(entry.path().string());
    CHECK(s.rigid == r.rigid);
    same(s.friction_coefficient, r.mu, 2.3e-16);
    same(s.n, r.n, 2.3e-16);
    same(s.k_c, r.k_c, 2.3e-16);
    same(s.k_phi, r.k_phi, 2.3e-16);
    same(s.cohesion_Pa, r.c, 2.3e-16);
    same(s.friction_angle_rad, r.phi, 4.5e-16);
    same(s.unit_weight_N_per_m3, r.rho, 2.3e-16);
    same(s.rolling_resistance_coefficient, r.f_r, 2.3e-16);
    ++soils;
  }
  for (const auto& entry : fs::directory_iterator(data_dir + "/tractors")) {
    CAPTURE(entry.path().string());
    const Tractor t = load_tractor(entry.path().string());
    const dutycycle_ref::CatalogTractor r = dutycycle_ref::read_tractor(entry.path().string());
    same(t.front_axle_load_N, r.front_axle_load_N, 2.3e-16);
    same(t.tyre.width_m, r.wheel.b, 2.3e-16);
    same(t.tyre.radius_m, r.wheel.r, 2.3e-16);
    same(t.kingpin_offset_m, r.wheel.e, 2.3e-16);
    same(t.kingpin_angle_rad, r.wheel.delta, 4.5e-16);
    ++tractors;
  }
  CHECK(soils == 4);
  CHECK(tractors == 4);  // the paper's two and the T6.180's two trapezoid variants (model.md §13)
  const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  const dutycycle_ref::CatalogBench r =
      dutycycle_ref::read_bench(data_dir + "/share/bench/paper-platform.json");
  same(bench.steering_cylinder.annulus_area_m2(), r.steering_annulus_m2, 1e-15);
  same(bench.load_cylinder.annulus_area_m2(), r.load_annulus_m2, 1e-15);
  same(bench.steering_cylinder.stroke_m, r.stroke_m, 2.3e-16);
  same(bench.steering_unit_displacement_m3_per_rev, r.displacement_m3_per_rev, 2.3e-16);
  same(bench.pressure_limit_Pa, r.pressure_limit_Pa, 2.3e-16);
}
