// The options table (usecases/model_options.hpp) is the one definition of the co-simulation's
// model options: the documented tables (share/doc/cosim.md, dutycycle_rt.h) are the code's,
// row for row; the C library's options JSON and dutycycle-rt's command line take every option
// of it by its name, and refuse the same out-of-range values.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dutycycle/core/error.hpp"
#include "dutycycle/rt/rt_options.hpp"
#include "dutycycle/usecases/model_options.hpp"
#include "dutycycle_apps/tool_runner.hpp"
#include "dutycycle_apps/tools.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;

namespace {

std::string type_name(OptionType t) { return t == OptionType::number ? "number" : "text"; }

/// The rows as cosim.md prints them.
std::vector<std::string> doc_rows() {
  std::vector<std::string> rows;
  for (const ModelOption& o : model_options())
    rows.push_back("| `" + std::string(o.key) + "` | `" + std::string(o.flag) + "` | " + type_name(o.type) +
                   " | " + std::string(o.range) + " | " + std::string(o.default_value) + " | " +
                   std::string(o.meaning) + " |");
  return rows;
}

/// The rows as the header prints them (narrower: key, type, range, default; no markdown quotes).
std::vector<std::string> header_rows() {
  std::vector<std::string> rows;
  for (const ModelOption& o : model_options()) {
    std::string range(o.range);
    std::erase(range, '`');
    rows.push_back("| " + std::string(o.key) + " | " + type_name(o.type) + " | " + range + " | " +
                   std::string(o.default_value) + " |");
  }
  return rows;
}

/// The table rows of `path` between the marker lines (a leading " * " of a C comment dropped).
std::vector<std::string> documented(const std::string& path, const std::string& begin,
                                    const std::string& end) {
  std::ifstream in(path);
  REQUIRE(in);
  std::vector<std::string> rows;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find(begin) != std::string::npos) {
      inside = true;
      continue;
    }
    if (line.find(end) != std::string::npos) break;
    if (line.rfind(" * ", 0) == 0) line = line.substr(3);
    if (inside && line.rfind("| ", 0) == 0 && line.find("---") == std::string::npos &&
        line.rfind("| key", 0) != 0)
      rows.push_back(line);
  }
  return rows;
}

/// A value within the option's range, and one beyond it (JSON).
std::pair<std::string, std::string> in_and_out(const ModelOption& o) {
  const std::string k(o.key);
  if (k == "model") return {"\"extended\"", "\"transiente\""};
  if (k == "wheel") return {"\"rolling\"", "\"skidding\""};
  if (k == "tyre") return {"\"flexible\"", "\"pneumatic\""};
  if (k == "transient_grid") return {"\"32x16\"", "\"31x16\""};
  if (k == "conventions") return {"\"scm\"", "\"chrono\""};
  if (k == "contact") return {"", ""};  // a file: read, see the contact test
  if (k == "wheel_load_fraction") return {"0.5", "1.5"};
  if (k == "inflation_bar") return {"1.6", "10.5"};
  if (k == "sample_rate_hz") return {"1000", "2e6"};
  return {"0.01", "0"};  // the positive ones
}

}  // namespace

TEST_CASE("model options: the documented tables are the code's, row for row", "[rt][options]") {
  CHECK(documented(data_dir + "/share/doc/cosim.md", "<!-- options table: begin",
                   "<!-- options table: end") == doc_rows());
  CHECK(documented(data_dir + "/lib/include/dutycycle_rt.h", "options table: begin", "options table: end") ==
        header_rows());
}

TEST_CASE("model options: every option by its name at both doors, the same values refused", "[rt][options]") {
  const std::string soil = data_dir + "/soils/fertile-loam.json";
  for (const ModelOption& o : model_options()) {
    const auto [good, bad] = in_and_out(o);
    if (good.empty()) continue;
    const std::string key(o.key);
    // transient_grid and conventions apply to the transient preset only; wheel needs a preset
    // that has it.
    const bool transient = key == "transient_grid" || key == "conventions";
    const std::string with = transient        ? ",\"model\":\"transient\""
                             : key == "wheel" ? ",\"model\":\"extended\""
                                              : "";
    INFO(key);
    CHECK_NOTHROW(
        rt_request(soil.c_str(), nullptr, nullptr, ("{\"" + key + "\":" + good + with + "}").c_str()));
    try {
      rt_request(soil.c_str(), nullptr, nullptr, ("{\"" + key + "\":" + bad + with + "}").c_str());
      FAIL("accepted " << bad);
    } catch (const ParameterError& e) {
      CHECK(e.parameter() == key);
      CHECK(std::string(e.what()).find("expected " + std::string(o.expected)) != std::string::npos);
    }
    // The command line: the same value refused, named by the option, with the same range.
    std::vector<std::string> args = {"--soil", soil, std::string(o.flag),
                                     bad.front() == '"' ? bad.substr(1, bad.size() - 2) : bad};
    if (transient) args.insert(args.end(), {"--model", "transient"});
    if (key == "wheel") args.insert(args.end(), {"--model", "extended"});
    std::istringstream in;
    std::ostringstream out, err;
    CHECK(run_tool("dutycycle-rt", apps::dutycycle_rt, args, in, out, err) == 64);
    CHECK(err.str().find(std::string(o.flag)) != std::string::npos);
    CHECK(err.str().find("expected " + std::string(o.expected)) != std::string::npos);
  }
}

TEST_CASE("model options: dutycycle-rt's --help lists every option of the table", "[rt][options]") {
  std::istringstream in;
  std::ostringstream out, err;
  REQUIRE(run_tool("dutycycle-rt", apps::dutycycle_rt, {"--help"}, in, out, err) == 0);
  for (const ModelOption& o : model_options())
    CHECK(out.str().find(std::string(o.flag)) != std::string::npos);
}

TEST_CASE("model options: conventions reaches the transient request, and only the transient preset takes it",
          "[rt][options]") {
  const std::string soil = data_dir + "/soils/fertile-loam.json";
  const auto request = [&](const char* options) {
    return rt_request(soil.c_str(), nullptr, nullptr, options);
  };
  const DutyCycleRequest by_default = request(R"({"model":"transient"})");
  REQUIRE(by_default.transient);
  CHECK(by_default.transient->conventions == ContactConventions::paper);
  CHECK(request(R"({"model":"transient","conventions":"paper"})").transient->conventions ==
        ContactConventions::paper);
  CHECK(request(R"({"model":"transient","conventions":"scm"})").transient->conventions ==
        ContactConventions::scm);
  for (const char* model : {"paper", "extended"}) {
    INFO(model);
    try {
      request(("{\"model\":\"" + std::string(model) + "\",\"conventions\":\"scm\"}").c_str());
      FAIL("accepted conventions with model " << model);
    } catch (const ParameterError& e) {
      CHECK(e.parameter() == "conventions");
      CHECK(std::string(e.what()).find("conventions applies to model transient only") != std::string::npos);
    }
  }
}
