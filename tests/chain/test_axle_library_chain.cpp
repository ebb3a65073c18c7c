// The chain for every axle of the library (model.md §13): the steering unit through the metered
// oil, asymmetric end stops and locks, work balance along a manoeuvre, and a differential load
// cylinder's set-point per direction through dutycycle-gen and lut-export.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dutycycle/chain/duty_cycle.hpp"
#include "dutycycle/chain/load_generator.hpp"
#include "dutycycle/chain/maneuver.hpp"
#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/steering_axles.hpp"
#include "dutycycle/kinematics/through_rod_axle.hpp"
#include "dutycycle/usecases/contact_case.hpp"
#include "dutycycle_apps/tool_runner.hpp"
#include "dutycycle_apps/tools.hpp"
#include "support/scratch_dir.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {
const double A_bore = pi / 4 * 0.07 * 0.07, A_annulus = pi / 4 * (0.07 * 0.07 - 0.04 * 0.04);  // 70/40

struct LibraryAxle {
  Tractor tractor;
  Bench bench;
  std::unique_ptr<SteeringAxle> axle;
  explicit LibraryAxle(const std::string& tractor_id, const std::string& bench_id = "paper-platform")
      : tractor(load_tractor(data_dir + "/tractors/" + tractor_id + ".json")),
        bench(load_bench(data_dir + "/share/bench/" + bench_id + ".json")),
        axle(make_steering_axle(tractor, bench, tractor_id)) {}
};

}  // namespace

TEST_CASE("end stops between u_min and u_max", "[chain][axles][stops]") {
  const EndStops stops(-0.09, 0.11);
  bool beyond = false;
  CHECK(stops.clamp(0.2, beyond) == 0.11);
  CHECK(beyond);
  CHECK(stops.clamp(-0.0900000000000001, beyond) == -0.09);  // a rounding hair: the stop, not beyond
  CHECK_FALSE(beyond);
  CHECK(stops.clamp(-0.1, beyond) == -0.09);
  CHECK(beyond);
  CHECK(stops.clamp(0.05, beyond) == 0.05);
  CHECK_FALSE(stops.reach(0.1101));
  CHECK_FALSE(stops.reach(std::nan("")));
  CHECK_THROWS_WITH(stops.require(-0.1), Catch::Contains("(-0.09 <= u <= 0.11 m)"));
  // The through rod's symmetric stops keep their message.
  CHECK_THROWS_WITH(EndStops(0.19).require(0.1), Catch::Contains("(|u| <= 0.095 m)"));
}

TEST_CASE("the steering unit through the metered oil", "[chain][axles][steering-unit]") {
  SECTION("through rod: the same map as the bench's cylinder, bit for bit") {
    const LibraryAxle a("t4-75-4rm");
    const SteeringUnit bench_unit(a.bench), axle_unit(a.bench, *a.axle);
    for (double theta : {-11.87, -3.0, 0.0, 0.4, 11.87}) {
      CHECK(same_bits(axle_unit.rod_position_m(theta), bench_unit.rod_position_m(theta)));
      CHECK(same_bits(axle_unit.wheel_angle_rad(theta / 100), bench_unit.wheel_angle_rad(theta / 100)));
      CHECK(same_bits(axle_unit.rod_rate(theta, 0.01), bench_unit.rod_position_m(theta)));
    }
    CHECK(same_bits(axle_unit.lock_to_lock_turns(), bench_unit.lock_to_lock_turns()));
  }
  SECTION("single differential cylinder: the annulus one way, the bore the other") {
    const LibraryAxle a("t6-180-trapezoid", "differential-platform");
    const SteeringUnit unit(a.bench, *a.axle);
    const double V = 80e-6;  // m³ per turn
    // Steering right the right cylinder retracts (annulus fed), left it extends (bore fed):
    // θw = 2π·A·|u|/V on each side, a kink at straight ahead.
    CHECK_THAT(unit.wheel_angle_rad(0.05), WithinRel(2 * pi * A_annulus * 0.05 / V, 1e-13));
    CHECK_THAT(unit.wheel_angle_rad(-0.05), WithinRel(-2 * pi * A_bore * 0.05 / V, 1e-13));
    CHECK_THAT(unit.rod_rate(1.0, 0.03), WithinRel(V / (2 * pi * A_annulus), 1e-13));
    CHECK_THAT(unit.rod_rate(-1.0, -0.03), WithinRel(-V / (2 * pi * A_bore), 1e-13));
    // Lock to lock: 0.1118 m on the annulus and 0.0900 m on the bore (model.md §13: 8.0 turns).
    CHECK_THAT(unit.lock_to_lock_turns(),
               WithinRel((A_annulus * a.axle->u_max() - A_bore * a.axle->u_min()) / V, 1e-12));
  }
  SECTION("inverse and rate, any axle") {
    for (const char* id : {"t6-180-trapezoid", "t6-180-twin-cylinder"}) {
      const LibraryAxle a(id);
      const SteeringUnit unit(a.bench, *a.axle);
      for (double u : {a.axle->u_min(), -0.07, -1e-4, 0.0, 2e-3, 0.06, a.axle->u_max()}) {
        INFO(id << " u = " << u);
        // Round trip through the root on the metered volume: round-off of the O(0.1 m) travel.
        CHECK_THAT(unit.rod_position_m(unit.wheel_angle_rad(u)), WithinAbs(u, 1e-15));
        // The rate is the inverse's derivative, by central differences (h = 1e-4 rad of
        // steering wheel: truncation h²·u'''/6 and round-off ε·u/h both below 1e-12 m/rad).
        const double theta = unit.wheel_angle_rad(u), side = u != 0 ? u : 1.0, h = 1e-4;
        const double fd =
            u == a.axle->u_max()   ? (unit.rod_position_m(theta) - unit.rod_position_m(theta - h)) / h
            : u == a.axle->u_min() ? (unit.rod_position_m(theta + h) - unit.rod_position_m(theta)) / h
            : u == 0               ? (unit.rod_position_m(h) - unit.rod_position_m(0.0)) / h
                     : (unit.rod_position_m(theta + h) - unit.rod_position_m(theta - h)) / (2 * h);
        // One-sided differences at the stops and at the kink: O(h·u'') ≈ 1e-9 m/rad.
        CHECK_THAT(unit.rod_rate(std::copysign(1.0, side), u) * std::copysign(1.0, side),
                   WithinAbs(fd, 1e-8));
      }
      // Beyond a stop the map continues, so the stops see a demand beyond them.
      CHECK(unit.rod_position_m(unit.wheel_angle_rad(a.axle->u_max()) + 1.0) > a.axle->u_max());
    }
  }
}

TEST_CASE("lock to lock between asymmetric locks", "[chain][axles][maneuver]") {
  const WheelLocks locks{-27.2, 22.7};
  auto m = lock_to_lock(locks, 3.0, true, false, 100.0);
  ManeuverSample s;
  REQUIRE(m->next(s));
  CHECK(s.wheel_angle_rad == -27.2);  // starts on the left lock
  double peak = s.wheel_angle_rad, last = 0;
  int samples = 1;
  while (m->next(s)) {
    peak = std::max(peak, s.wheel_angle_rad);
    last = s.wheel_angle_rad;
    ++samples;
  }
  CHECK(peak == 22.7);  // the turning point falls on a sample, exactly on the right lock
  CHECK_THAT(last, WithinAbs(-27.2, 1e-12));
  // 49.9 rad at 3 rad/s is 16.63 s, rounded to whole samples at 100 Hz: 1663 per sweep.
  CHECK(samples == 2 * 1663 + 1);
  // The symmetric form is the same manoeuvre between ±lock.
  auto a = lock_to_lock(11.87, 3.1, true, true, 1000.0);
  auto b = lock_to_lock(WheelLocks{-11.87, 11.87}, 3.1, true, true, 1000.0);
  ManeuverSample x, y;
  while (a->next(x)) {
    REQUIRE(b->next(y));
    CHECK(same_bits(x.wheel_angle_rad, y.wheel_angle_rad));
  }
  CHECK_FALSE(b->next(y));
}

TEST_CASE("a differential load cylinder: each direction's set-point on its own chamber",
          "[chain][axles][load]") {
  const Bench bench = load_bench(data_dir + "/share/bench/differential-platform.json");
  const LoadSetPoint A = load_set_point(bench, 10000.0, 0.01), B = load_set_point(bench, -10000.0, -0.01);
  CHECK(A.valve == Valve::A);
  CHECK(B.valve == Valve::B);
  CHECK_THAT(A.delta_p_Pa, WithinRel(10000.0 / A_annulus, 1e-15));  // valve A: the annulus
  CHECK_THAT(B.delta_p_Pa, WithinRel(10000.0 / A_bore, 1e-15));     // valve B: the bore
}

TEST_CASE("trapezoid axles: the actuator's work along lock to lock equals the hubs'",
          "[chain][axles][work]") {
  const std::string id = GENERATE(std::string("t6-180-trapezoid"), std::string("t6-180-twin-cylinder"));
  const LibraryAxle a(id, id == "t6-180-trapezoid" ? "differential-platform" : "paper-platform");
  const SteeringUnit unit(a.bench, *a.axle);
  const TorqueTerms terms = solve_contact_case(read_json_document(data_dir + "/soils/fertile-loam.json"),
                                               read_json_document(data_dir + "/tractors/" + id + ".json"), {})
                                .terms;
  const DutyCycleChain chain(*a.axle, unit, a.bench, terms, 0.5 * pi / 180);
  const WheelLocks locks{unit.wheel_angle_rad(a.axle->u_min()), unit.wheel_angle_rad(a.axle->u_max())};
  auto m = lock_to_lock(locks, pi, true, false, 1000.0);
  ManeuverSample sample;
  REQUIRE(m->next(sample));
  DutyCycleSample previous = chain.at(sample.t_s, sample.wheel_angle_rad, sample.wheel_rate_rad_per_s);
  CHECK_THAT(previous.u_m, WithinAbs(a.axle->u_min(), 1e-15));  // the manoeuvre starts on the left stop
  double actuator = 0, hubs = 0, u_max = previous.u_m;
  const double deg = pi / 180;
  while (m->next(sample)) {
    const DutyCycleSample s = chain.at(sample.t_s, sample.wheel_angle_rad, sample.wheel_rate_rad_per_s);
    CHECK_FALSE(s.clamped);  // the locks' wheel angles are the stops' own
    actuator += 0.5 * (s.force_N + previous.force_N) * (s.u_m - previous.u_m);
    hubs += 0.5 * (s.M_R_Nm + previous.M_R_Nm) * (s.gamma_R_deg - previous.gamma_R_deg) * deg +
            0.5 * (s.M_L_Nm + previous.M_L_Nm) * (s.gamma_L_deg - previous.gamma_L_deg) * deg;
    u_max = std::max(u_max, s.u_m);
    previous = s;
  }
  CHECK_THAT(u_max, WithinAbs(a.axle->u_max(), 1e-15));  // the far stop is reached exactly
  // Two trapezoidal sums of one integral, computed from different columns (force and travel
  // against torques and hub angles): they differ by O(Δu²) per step; 1e-6 as for the through rod.
  CHECK_THAT(actuator, WithinRel(hubs, 1e-6));
  CHECK(actuator > 0);
}

TEST_CASE("dutycycle-gen and lut-export for the differential single-cylinder axle", "[chain][axles][lut]") {
  const std::string bench = data_dir + "/share/bench/differential-platform.json";
  std::istringstream none;
  std::ostringstream duty, err;
  REQUIRE(run_tool("dutycycle-gen", apps::dutycycle_gen,
                   {"--soil", data_dir + "/soils/fertile-loam.json", "--tractor",
                    data_dir + "/tractors/t6-180-trapezoid.json", "--bench", bench, "--maneuver",
                    "lock-to-lock", "--return"},
                   none, duty, err) == 0);
  const fs::path dir = test::scratch_dir("dutycycle-test-axles-lut");
  const std::string table = (dir / "t.tsv").string();
  std::istringstream in(duty.str());
  std::ostringstream out;
  REQUIRE(run_tool("lut-export", apps::lut_export, {"--bench", bench, "-o", table}, in, out, err) == 0);
  std::ifstream sidecar_file(table + ".json");
  const auto sidecar = nlohmann::json::parse(sidecar_file);
  // The sidecar names the chamber each valve's set-point refers to.
  CHECK(sidecar["bench"]["load_chambers"]["A"]["chamber"] == "annulus");
  CHECK(sidecar["bench"]["load_chambers"]["B"]["chamber"] == "bore");
  CHECK_FALSE(sidecar["bench"].contains("load_cylinder_area_m2"));
  // Every row: the force per direction against a direct evaluation of the closed form and the
  // torques (friction at full strength: the hubs turn at several degrees per second), and each
  // set-point on its own chamber.
  const LibraryAxle a("t6-180-trapezoid", "differential-platform");
  const TorqueTerms terms =
      solve_contact_case(read_json_document(data_dir + "/soils/fertile-loam.json"),
                         read_json_document(data_dir + "/tractors/t6-180-trapezoid.json"), {})
          .terms;
  const double tolerance = sidecar["grid"]["tolerance_N"];
  std::ifstream file(table);
  std::string header;
  std::getline(file, header);
  REQUIRE(header.rfind("u_mm\tforce_pos_N\tforce_neg_N\tp_A_bar\tp_B_bar", 0) == 0);
  int rows = 0;
  for (std::string line; std::getline(file, line); ++rows) {
    std::istringstream fields(line);
    double u_mm, pos, neg, pA, pB;
    fields >> u_mm >> pos >> neg >> pA >> pB;
    const AxleState st = a.axle->at(u_mm / 1000.0);
    const double F_pos = actuator_force_N(st, hub_torque_Nm(terms, st.gamma_R_rad, +1),
                                          hub_torque_Nm(terms, st.gamma_L_rad, +1));
    const double F_neg = -actuator_force_N(st, hub_torque_Nm(terms, st.gamma_R_rad, -1),
                                           hub_torque_Nm(terms, st.gamma_L_rad, -1));
    // The grid interpolates samples about 30 µm apart within the table's tolerance; u printed
    // to 1e-6 mm adds < 1e-4 N.
    CHECK_THAT(pos, WithinAbs(F_pos, tolerance + 1e-3));
    CHECK_THAT(neg, WithinAbs(F_neg, tolerance + 1e-3));
    CHECK_THAT(
        pA, WithinAbs(std::max(F_pos, 0.0) / A_annulus / 1e5, (tolerance + 1e-3) / A_annulus / 1e5 + 1e-4));
    CHECK_THAT(pB, WithinAbs(std::max(F_neg, 0.0) / A_bore / 1e5, (tolerance + 1e-3) / A_bore / 1e5 + 1e-4));
  }
  CHECK(rows == sidecar["index"]["points"].get<int>());
  fs::remove_all(dir);
}
