// The FMI unit's pieces below the C ABI (share/doc/cosim.md, "FMI units"): the resource URI,
// the state's bytes (round trip, refusal of another preset's or a damaged state), the
// parameter-to-option path and its errors. The unit as an importer sees it is tested by
// tests/fmu/fmu_importer_test.c.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "dutycycle/core/error.hpp"
#include "dutycycle/rt/fmu_unit.hpp"
#include "dutycycle/rt/rt_options.hpp"
#include "dutycycle/rt/rt_state_bytes.hpp"
#include "dutycycle/rt/rt_step.hpp"
#include "support/scratch_dir.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;

namespace {

struct Recorder final : fmu::Log {
  void message(fmu::Status, const char*, const char* text) override { last = text; }
  std::string last;
};

std::uint32_t vr_of(const char* name) {
  const auto vars = fmu::variables();
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (std::string(vars[i].name) == name) return static_cast<std::uint32_t>(i);
  FAIL("no variable " << name);
  return 0;
}

std::unique_ptr<RtStep> transient_step() {
  return std::make_unique<RtStep>(rt_request(
      (data_dir + "/soils/fertile-loam.json").c_str(), (data_dir + "/tractors/t4-75-4rm.json").c_str(),
      (data_dir + "/share/bench/paper-platform.json").c_str(), R"({"model":"transient"})"));
}

}  // namespace

TEST_CASE("fmu: the resource location URI of FMI 2.0 as a folder", "[fmu]") {
  CHECK(fmu::path_of_file_uri("file:///a/b%20c/resources/") == "/a/b c/resources/");
  CHECK(fmu::path_of_file_uri("file:/a/b") == "/a/b");
  CHECK(fmu::path_of_file_uri("file://localhost/a") == "/a");
  CHECK(fmu::path_of_file_uri("file://host/a").empty());  // a remote host: not a local folder
  CHECK(fmu::path_of_file_uri("http://x/a").empty());
  CHECK(fmu::path_of_file_uri("file:relative").empty());
  CHECK(fmu::path_of_file_uri(nullptr).empty());
}

TEST_CASE("fmu: a transient state's bytes restore the same state, and the same steps follow", "[fmu]") {
  auto a = transient_step();
  for (int k = 0; k < 300; ++k) a->step({k * 1e-3, 3.0 * k, RtInputKind::wheel_angle_deg, 2.0});
  RtStepState saved;
  a->save(saved);
  const std::vector<unsigned char> bytes = rt_state_bytes(saved);
  // A second step of the same options, advanced differently, takes the bytes and then follows
  // the first one bit for bit.
  auto b = transient_step();
  b->step({0.0, -100.0, RtInputKind::wheel_angle_deg, 1.0});
  RtStepState into;
  b->save(into);
  rt_state_from_bytes(bytes.data(), bytes.size(), into);
  REQUIRE(b->fits(into));
  b->restore(into);
  for (int k = 300; k < 400; ++k) {
    const RtInput in{k * 1e-3, 900.0 - 2.0 * k, RtInputKind::wheel_angle_deg, 2.0};
    const RtOutput x = a->step(in), y = b->step(in);
    REQUIRE(std::memcmp(&x.force_N, &y.force_N, sizeof(double)) == 0);
    REQUIRE(std::memcmp(&x.u_m, &y.u_m, sizeof(double)) == 0);
  }
  // The bytes follow the state (the comparison above could fail): a later state differs.
  RtStepState later;
  a->save(later);
  CHECK(rt_state_bytes(later) != bytes);
}

TEST_CASE("fmu: a damaged state or another preset's is refused, the target unchanged", "[fmu]") {
  auto a = transient_step();
  a->step({0.0, 10.0, RtInputKind::wheel_angle_deg, 2.0});
  RtStepState state;
  a->save(state);
  std::vector<unsigned char> bytes = rt_state_bytes(state);
  RtStepState target = state;
  CHECK_THROWS_AS(rt_state_from_bytes(bytes.data(), bytes.size() - 1, target), Error);
  std::vector<unsigned char> longer = bytes;
  longer.push_back(0);
  CHECK_THROWS_AS(rt_state_from_bytes(longer.data(), longer.size(), target), Error);
  std::vector<unsigned char> magic = bytes;
  magic[0] ^= 1;
  CHECK_THROWS_AS(rt_state_from_bytes(magic.data(), magic.size(), target), Error);
  // A paper step's state has no shear field: refused by a transient step's target.
  RtStep paper(rt_request((data_dir + "/soils/fertile-loam.json").c_str(), nullptr, nullptr, nullptr));
  RtStepState paper_state;
  paper.save(paper_state);
  const std::vector<unsigned char> paper_bytes = rt_state_bytes(paper_state);
  CHECK_THROWS_AS(rt_state_from_bytes(paper_bytes.data(), paper_bytes.size(), target), Error);
  CHECK_FALSE(paper.fits(state));
  CHECK(rt_state_bytes(target) == bytes);  // unchanged by the refusals
}

TEST_CASE("fmu: parameters reach the library as its options, a bad one fails initialisation with its name",
          "[fmu]") {
  Recorder log;
  {
    fmu::Unit unit(data_dir, log);
    CHECK(unit.set_real(vr_of("wheel_load_N"), -5.0) == fmu::Status::ok);
    CHECK(unit.enter_initialization(0.0) == fmu::Status::ok);
    CHECK(unit.exit_initialization() == fmu::Status::error);
    CHECK(log.last.find("wheel_load_N") != std::string::npos);
    CHECK_FALSE(unit.initialized());
    CHECK(unit.do_step(0.0, 1e-3) == fmu::Status::error);
  }
  {
    // A given wheel load changes the force: the parameter reached the library's options.
    fmu::Unit light(data_dir, log), heavy(data_dir, log);
    for (fmu::Unit* u : {&light, &heavy}) {
      u->set_real(vr_of("wheel_load_N"), u == &light ? 5000.0 : 15000.0);
      u->set_real(vr_of("input"), 0.0);
      u->enter_initialization(0.0);
      REQUIRE(u->exit_initialization() == fmu::Status::ok);
      u->set_real(vr_of("input"), 50.0);
      REQUIRE(u->do_step(0.0, 1e-3) == fmu::Status::ok);
    }
    double f_light = 0, f_heavy = 0;
    light.get_real(vr_of("force_N"), f_light);
    heavy.get_real(vr_of("force_N"), f_heavy);
    CHECK(f_heavy > f_light);  // a heavier wheel sinks deeper and resists more (model.md §8)
  }
  {
    fmu::Unit unit(data_dir, log);
    CHECK(unit.set_string(vr_of("tractor"), "../tractors/t4-75-4rm") == fmu::Status::ok);
    unit.enter_initialization(0.0);
    CHECK(unit.exit_initialization() == fmu::Status::error);
    CHECK(log.last.find("absolute path") != std::string::npos);
    // A fixed parameter cannot change after initialisation; an output cannot be set.
    CHECK(unit.set_real(vr_of("force_N"), 1.0) == fmu::Status::error);
  }
}

TEST_CASE("fmu: transient_grid reaches the library's option of that name", "[fmu]") {
  Recorder log;
  // The force after a short steer at 2 m/s with the grid given ("" = the library's default).
  const auto force = [&](const char* grid) {
    fmu::Unit unit(data_dir, log);
    unit.set_string(vr_of("model"), "transient");
    unit.set_string(vr_of("transient_grid"), grid);
    unit.set_real(vr_of("v_m_per_s"), 2.0);
    unit.set_real(vr_of("input"), 0.0);
    unit.enter_initialization(0.0);
    REQUIRE(unit.exit_initialization() == fmu::Status::ok);
    for (int k = 0; k < 200; ++k) {
      unit.set_real(vr_of("input"), 1.0 * (k + 1));  // 1000 deg/s at the steering wheel
      REQUIRE(unit.do_step(1e-3 * k, 1e-3) == fmu::Status::ok);
    }
    double f = 0;
    unit.get_real(vr_of("force_N"), f);
    return f;
  };
  const double by_default = force(""), named_default = force("32x16"), coarse = force("8x4");
  CHECK(same_bits(by_default, named_default));  // "" leaves the library's 32x16 (model.md §10)
  CHECK(coarse != by_default);                  // another grid is another discretisation
  CHECK(std::isfinite(coarse));
  fmu::Unit bad(data_dir, log);
  bad.set_string(vr_of("model"), "transient");
  bad.set_string(vr_of("transient_grid"), "3x2");  // NX must be even
  bad.enter_initialization(0.0);
  CHECK(bad.exit_initialization() == fmu::Status::error);
  CHECK(log.last.find("transient_grid") != std::string::npos);
}

TEST_CASE("fmu: conventions reaches the library's option of that name, a bad value fails initialisation",
          "[fmu]") {
  Recorder log;
  for (const char* conventions : {"", "paper", "scm"}) {
    INFO(conventions);
    fmu::Unit unit(data_dir, log);
    unit.set_string(vr_of("model"), "transient");
    unit.set_string(vr_of("conventions"), conventions);
    unit.enter_initialization(0.0);
    CHECK(unit.exit_initialization() == fmu::Status::ok);
  }
  // scm reaches the physics (model.md §14: no bulldozing, SCM's shear limit, ...): another force
  // after a short steer at 2 m/s than paper's, which "" gives bit for bit.
  const auto force = [&](const char* conventions) {
    fmu::Unit unit(data_dir, log);
    unit.set_string(vr_of("model"), "transient");
    unit.set_string(vr_of("conventions"), conventions);
    unit.set_real(vr_of("v_m_per_s"), 2.0);
    unit.set_real(vr_of("input"), 0.0);
    unit.enter_initialization(0.0);
    REQUIRE(unit.exit_initialization() == fmu::Status::ok);
    for (int k = 0; k < 100; ++k) {
      unit.set_real(vr_of("input"), 2.0 * (k + 1));  // 2000 deg/s at the steering wheel
      REQUIRE(unit.do_step(1e-3 * k, 1e-3) == fmu::Status::ok);
    }
    double f = 0;
    unit.get_real(vr_of("force_N"), f);
    return f;
  };
  const double by_default = force(""), paper = force("paper"), scm = force("scm");
  CHECK(same_bits(by_default, paper));
  CHECK(std::isfinite(scm));
  CHECK(std::abs(scm - paper) > 1.0);  // N: a different contact, not round-off
  for (const char* model : {"transient", "extended"}) {
    INFO(model);
    fmu::Unit bad(data_dir, log);
    bad.set_string(vr_of("model"), model);
    bad.set_string(vr_of("conventions"), std::string(model) == "transient" ? "chrono" : "scm");
    bad.enter_initialization(0.0);
    CHECK(bad.exit_initialization() == fmu::Status::error);
    CHECK(log.last.find("conventions") != std::string::npos);
  }
}

TEST_CASE("fmu: the transient preset on a soil without K_e fails initialisation naming the key", "[fmu]") {
  // The loam's catalog without its K_e block (model.md §14): the static presets take it, the
  // transient preset refuses it with the file and the JSON pointer, as dutycycle-gen does.
  std::ifstream in(data_dir + "/soils/fertile-loam.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t from = text.find(",\n  \"elastic_unloading_modulus_Pa_per_m\"");
  REQUIRE(from != std::string::npos);
  text = text.substr(0, from) + "\n}\n";
  const std::string path = (test::scratch_dir("dutycycle-test-fmu-no-ke") / "no-ke.json").string();
  std::ofstream(path) << text;
  Recorder log;
  for (const char* model : {"extended", "transient"}) {
    INFO(model);
    fmu::Unit unit(data_dir, log);
    unit.set_string(vr_of("soil"), path.c_str());
    unit.set_string(vr_of("model"), model);
    unit.enter_initialization(0.0);
    const bool transient = std::string(model) == "transient";
    CHECK(unit.exit_initialization() == (transient ? fmu::Status::error : fmu::Status::ok));
    if (transient)
      CHECK(log.last.find("no-ke.json: /elastic_unloading_modulus_Pa_per_m: missing") != std::string::npos);
  }
}

TEST_CASE(
    "fmu: input_kind 1 takes the rod position, and the wheel angle's rod positions give its forces again",
    "[fmu]") {
  Recorder log;
  fmu::Unit by_angle(data_dir, log), by_rod(data_dir, log);
  REQUIRE(by_rod.set_integer(vr_of("input_kind"), 1) == fmu::Status::ok);
  for (fmu::Unit* u : {&by_angle, &by_rod}) {
    u->enter_initialization(0.0);
    REQUIRE(u->exit_initialization() == fmu::Status::ok);
  }
  double worst = 0.0;
  for (int k = 1; k <= 400; ++k) {
    // 0.5 turn of the steering wheel per second: well within the stroke, always moving.
    by_angle.set_real(vr_of("input"), 180.0 * k * 1e-3);
    REQUIRE(by_angle.do_step((k - 1) * 1e-3, 1e-3) == fmu::Status::ok);
    double u = 0, f_angle = 0, f_rod = 0, u_rod = 0;
    by_angle.get_real(vr_of("u_m"), u);
    by_angle.get_real(vr_of("force_N"), f_angle);
    by_rod.set_real(vr_of("input"), u);
    REQUIRE(by_rod.do_step((k - 1) * 1e-3, 1e-3) == fmu::Status::ok);
    by_rod.get_real(vr_of("force_N"), f_rod);
    by_rod.get_real(vr_of("u_m"), u_rod);
    REQUIRE(u_rod == u);  // the rod input is the rod position, unchanged
    // The same u and the same backward-difference rate: the same chain (dc_rt_step's
    // step_at_rod); only the steering unit's inverse is not involved, so to rounding.
    if (k > 1) worst = std::max(worst, std::abs(f_rod - f_angle) / std::max(1.0, std::abs(f_angle)));
  }
  CHECK(worst <= 1e-9);
}
