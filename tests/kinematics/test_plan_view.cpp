// axle-kin --plan-view's segments (model.md §13, share/doc/axles.md) against the geometry they
// draw: each wheel a closed b × 2r rectangle turned by its hub angle and centred the kingpin
// offset outboard of its kingpin, the beam between the kingpins, each arm and knuckle lever of
// its catalog length, the track rod of its length, each cylinder from its base to its rod end.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/kinematics/plan_view.hpp"
#include "dutycycle/kinematics/steering_axles.hpp"
#include "dutycycle/model/bench.hpp"
#include "support/test_support.hpp"

namespace {

using dutycycle::PlanSegment;
using dutycycle::PlanVector;
using dutycycle::test::data_dir;
using dutycycle::test::deg;

std::vector<PlanSegment> segments_named(const std::vector<PlanSegment>& all, const std::string& element) {
  std::vector<PlanSegment> out;
  for (const PlanSegment& s : all)
    if (s.element == element) out.push_back(s);
  return out;
}

}  // namespace

TEST_CASE(
    "plan view: the wheels, beam, arms, track rod and cylinders are the linkage's, turned by the hub angles",
    "[kinematics][plan]") {
  const std::string id = GENERATE(as<std::string>{}, "t6-180-trapezoid", "t6-180-twin-cylinder");
  CAPTURE(id);
  const dutycycle::Tractor tractor = dutycycle::load_tractor(data_dir + "/tractors/" + id + ".json");
  const dutycycle::Bench bench = dutycycle::load_bench(data_dir + "/share/bench/paper-platform.json");
  const auto axle = dutycycle::make_steering_axle(tractor, bench, id);
  const auto& trapezoid = dynamic_cast<const dutycycle::TrapezoidAxle&>(*axle);
  const double r = tractor.tyre.radius_m, b = tractor.tyre.width_m, e = tractor.kingpin_offset_m;
  // 1e-12 m: sums and rotations of sub-metre coordinates, a few ulp each.
  constexpr double tol = 1e-12;
  for (const double gamma_R : {trapezoid.gamma_R_min(), -10 * deg, 0.0, 20 * deg, trapezoid.gamma_R_max()}) {
    CAPTURE(gamma_R);
    const dutycycle::TrapezoidPose p = trapezoid.pose(gamma_R);
    const std::vector<PlanSegment> all = dutycycle::plan_view(trapezoid, gamma_R, tractor);
    std::map<std::string, int> count;
    for (const PlanSegment& s : all) ++count[s.element];
    CHECK(count["beam"] == 1);
    CHECK(count["track_rod"] == 1);
    CHECK(count["wheel_R"] == 4);
    CHECK(count["wheel_L"] == 4);
    CHECK((segments_named(all, "beam")[0].from - p.kingpin_L).norm() < tol);
    CHECK((segments_named(all, "beam")[0].to - p.kingpin_R).norm() < tol);
    CHECK((segments_named(all, "arm_R")[0].to - p.arm_R).norm() < tol);
    CHECK((segments_named(all, "arm_L")[0].to - p.arm_L).norm() < tol);
    const PlanSegment rod = segments_named(all, "track_rod")[0];
    CHECK(std::abs((rod.to - rod.from).norm() - trapezoid.closure().track_rod_length()) < tol);
    // The arms keep their catalog length (O–A straight ahead).
    const dutycycle::SteeringTrapezoid& t =
        id == "t6-180-trapezoid" ? tractor.single_cylinder->trapezoid : tractor.twin_cylinder->trapezoid;
    const auto length = [](const dutycycle::PlanPoint& a, const dutycycle::PlanPoint& b) {
      return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
    };
    CHECK(std::abs((p.arm_R - p.kingpin_R).norm() - length(t.arm_R, t.kingpin_R)) < tol);
    CHECK(std::abs((p.arm_L - p.kingpin_L).norm() - length(t.arm_L, t.kingpin_L)) < tol);
    for (int i = 0; i < p.cylinder_count; ++i) {
      const std::string side = dutycycle::to_string(trapezoid.cylinder_sides()[i]);
      const PlanSegment c = segments_named(all, "cylinder_" + side)[0];
      CHECK((c.from - p.cylinder_base[i]).norm() < tol);
      CHECK((c.to - p.cylinder_rod_end[i]).norm() < tol);
      // The cylinder's drawn length is its length at this pose.
      CHECK(std::abs((c.to - c.from).norm() -
                     trapezoid.cylinders()[i].at(side == "right" ? p.gamma_R_rad : p.gamma_L_rad).L) < tol);
    }
    for (const bool right : {true, false}) {
      const std::vector<PlanSegment> w = segments_named(all, right ? "wheel_R" : "wheel_L");
      const double g = right ? p.gamma_R_rad : p.gamma_L_rad;
      const PlanVector kingpin = right ? p.kingpin_R : p.kingpin_L;
      // Heading (sin γ, cos γ): +y straight ahead, turned clockwise by γ (y forward, x right).
      const PlanVector heading(std::sin(g), std::cos(g));
      const PlanVector centre = kingpin + (right ? e : -e) * PlanVector(std::cos(g), -std::sin(g));
      PlanVector sum(0, 0);
      for (int k = 0; k < 4; ++k) {
        CHECK((w[k].to - w[(k + 1) % 4].from).norm() < tol);  // closed
        sum += w[k].from;
        const PlanVector side = w[k].to - w[k].from;
        // Alternately a diameter along the heading and a width across it.
        const double along = std::abs(side.dot(heading)),
                     across = std::abs(side.x() * heading.y() - side.y() * heading.x());
        CHECK(std::abs(along - (k % 2 == 0 ? 2 * r : 0.0)) < tol);
        CHECK(std::abs(across - (k % 2 == 0 ? 0.0 : b)) < tol);
      }
      CHECK((sum / 4 - centre).norm() < tol);  // centred e outboard of the kingpin
    }
  }
}
