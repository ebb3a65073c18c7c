// soil-sinkage called in-process (PROJ's pattern): exit codes, streams, determinism.
#include <catch2/catch.hpp>

#include <sstream>

#include <nlohmann/json.hpp>

#include "dutycycle/core/version.hpp"
#include "dutycycle_apps/tool_runner.hpp"
#include "dutycycle_apps/tools.hpp"

namespace {
struct SinkageRun {
  int code;
  std::string out, err;
};

SinkageRun run_sinkage(std::vector<std::string> args, const std::string& stdin_text = "") {
  const std::string data = DUTYCYCLE_TEST_DATA_DIR;
  for (auto& a : args) {
    if (a.starts_with("@")) a = data + "/" + a.substr(1);
  }
  std::istringstream in(stdin_text);
  std::ostringstream out, err;
  const int code = dutycycle::run_tool("soil-sinkage", dutycycle::apps::soil_sinkage, args, in, out, err);
  return {code, out.str(), err.str()};
}
}  // namespace

TEST_CASE("soil-sinkage: default run and its JSON", "[app][soil-sinkage]") {
  const SinkageRun r =
      run_sinkage({"--soil", "@soils/fertile-loam.json", "--tractor", "@tractors/t4-75-4rm.json"});
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["$schema"] == "soil-sinkage.schema.json");
  CHECK(j["model"]["preset"] == "paper");
  CHECK(j["wheel_load_N"] == 8829.0);  // paper preset: W = 1.0 × front-axle load
  CHECK(j["provenance"]["inputs"][0]["sha256"].get<std::string>().size() == 64);
  // Same inputs, same bytes.
  CHECK(run_sinkage({"--soil", "@soils/fertile-loam.json", "--tractor", "@tractors/t4-75-4rm.json"}).out ==
        r.out);
}

TEST_CASE("soil-sinkage: the paper's ≈ 10 cm for the T6.180 on moist heavy clay", "[app][soil-sinkage]") {
  const SinkageRun r =
      run_sinkage({"--soil", "@soils/moist-heavy-clay.json", "--tractor", "@tractors/t6-180.json"});
  REQUIRE(r.code == 0);
  const double zs = nlohmann::json::parse(r.out)["sinkage_m"];
  // model.md §5: 10.9 cm with the whole front load on the wheel; the paper says ≈ 10 cm.
  CHECK_THAT(zs, Catch::Matchers::WithinAbs(0.109, 0.0005));  // quoted to 1 mm
}

TEST_CASE("soil-sinkage: extended preset takes half the load", "[app][soil-sinkage]") {
  const SinkageRun r = run_sinkage({"--soil", "@soils/moist-heavy-clay.json", "--tractor",
                                    "@tractors/t6-180.json", "--model", "extended"});
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["wheel_load_N"] == 27755.0 / 2);
  CHECK(j["model"]["wheel"] == "rolling");
  // model.md §5: half the load gives 3.3 cm, which the minimal imprint lifts to 4.4 cm.
  CHECK(j["minimal_imprint"] == true);
  CHECK_THAT(j["sinkage_m"].get<double>(), Catch::Matchers::WithinAbs(0.044, 0.0005));  // quoted to 1 mm
  CHECK(j["torque"]["rolling_Nm"].get<double>() > 0);
  CHECK(j["model"]["changes_from_paper"].size() == 3);
}

TEST_CASE("soil-sinkage: filter mode gives one row per input row", "[app][soil-sinkage][filter]") {
  const SinkageRun single = run_sinkage({"--format", "csv", "--wheel-load", "5000"});
  REQUIRE(single.code == 0);
  const SinkageRun r = run_sinkage({"--from", "-"}, "wheel_load_N,k_c\n5000,60\n6000,60\n\n7000,60\n");
  REQUIRE(r.code == 0);
  std::istringstream lines(r.out);
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  REQUIRE(rows.size() == 4);  // header + three rows (the blank line is not a record)
  // The row for the catalog's own k_c equals the single-case CSV row.
  CHECK(rows[0] + "\n" + rows[1] + "\n" == single.out);

  const SinkageRun bad = run_sinkage({"--from", "-"}, "wheel_load_N,k_c\n5000,60\n6000,abc\n");
  CHECK(bad.code == 65);
  CHECK_THAT(bad.err, Catch::Contains("<stdin>:3: column k_c: \"abc\" is not a finite number"));
  const SinkageRun unknown = run_sinkage({"--from", "-"}, "wheel_load_N,kc\n5000,60\n");
  CHECK(unknown.code == 65);
  CHECK_THAT(unknown.err, Catch::Contains("unknown column \"kc\""));
}

TEST_CASE("soil-sinkage: usage errors and help", "[app][soil-sinkage][errors]") {
  CHECK(run_sinkage({"--no-such-option"}).code == 64);
  CHECK(run_sinkage({"--model", "paper", "--wheel", "locked"}).code == 64);
  CHECK(run_sinkage({"--wheel-load", "inf"}).code == 64);
  const SinkageRun help = run_sinkage({"--help"});
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Catch::Contains("--wheel-load-fraction"));
  const SinkageRun version = run_sinkage({"--version"});
  CHECK(version.code == 0);
  CHECK(version.out == std::string("soil-sinkage ") + dutycycle::version + "\n");
}
