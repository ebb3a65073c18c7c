#include "dutycycle_apps/cli_support.hpp"

#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "dutycycle/error.hpp"
#include "dutycycle/version.hpp"

namespace dutycycle::apps {

bool parse_command_line(CLI::App& app, const std::vector<std::string>& args, std::ostream& out) {
  app.set_version_flag("--version", fmt::format("{} {}", app.get_name(), dutycycle::version),
                       "Print the tool's name and version and exit");
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return false;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return false;
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << '\n';
    return false;
  } catch (const CLI::ParseError& e) {
    throw_usage(fmt::format("{} (see {} --help)", e.what(), app.get_name()));
  }
  return true;
}

void require_finite(const std::string& option, double value, const char* expected) {
  if (!std::isfinite(value)) throw_usage(fmt::format("{} {}: expected {}", option, value, expected));
}

}  // namespace dutycycle::apps
