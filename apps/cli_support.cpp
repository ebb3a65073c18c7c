#include "dutycycle_apps/cli_support.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <ostream>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/core/version.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/io/output_file.hpp"
#include "dutycycle/io/text_input.hpp"
#include "dutycycle/usecases/model_options.hpp"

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

namespace {
CLI::Option* add_parsed(CLI::App& app, const std::string& name, std::function<void(double)> store,
                        const std::string& help, const char* type_name = "FLOAT") {
  return app
      .add_option_function<std::string>(
          name,
          [name, store](const std::string& text) {
            double value = 0.0;
            if (!parse_finite_double(text, value))
              throw CLI::ValidationError(
                  name, fmt::format("\"{}\" is not a finite decimal number (an optional sign, digits, a "
                                    "point, an exponent: e.g. -12.5 or 1e3)",
                                    text));
            store(value);
          },
          help)
      ->type_name(type_name);
}
}  // namespace

CLI::Option* add_number_option(CLI::App& app, const std::string& name, std::optional<double>& target,
                               const std::string& help, const char* type_name) {
  return add_parsed(
      app, name, [&target](double v) { target = v; }, help, type_name);
}

CLI::Option* add_number_option(CLI::App& app, const std::string& name, double& target,
                               const std::string& help) {
  return add_parsed(
             app, name, [&target](double v) { target = v; }, help)
      ->default_str(fmt::format("{}", target));
}

CLI::Option* add_integer_option(CLI::App& app, const std::string& name, int& target,
                                const std::string& help) {
  return add_parsed(
             app, name,
             [name, &target](double v) {
               if (!(v == std::floor(v) && std::abs(v) <= 2147483647.0))
                 throw CLI::ValidationError(name, fmt::format("{} is not a whole number", v));
               target = static_cast<int>(v);
             },
             help, "INT")
      ->default_str(fmt::format("{}", target));
}

void refuse_options_outside(const CLI::App& app, const ModeOptionTable& table, const std::string& mode) {
  const auto row =
      std::find_if(table.begin(), table.end(), [&](const ModeOptions& m) { return m.mode == mode; });
  const std::vector<std::string> none;
  const std::vector<std::string>& taken = row == table.end() ? none : row->options;
  for (const ModeOptions& other : table)
    for (const std::string& option : other.options) {
      if (app.count(option) == 0 || std::find(taken.begin(), taken.end(), option) != taken.end()) continue;
      throw_usage(fmt::format("{} does not apply to {}, which takes {}", option, mode,
                              taken.empty() ? std::string("no mode-specific options")
                                            : fmt::format("{}", fmt::join(taken, ", "))));
    }
}

void refuse_catalogs_on_stdin(const std::vector<std::pair<std::string, std::string>>& catalogs,
                              const std::string& stdin_carries) {
  for (const auto& [option, path] : catalogs)
    if (path != "-" && !path.empty() && is_standard_input(path))
      throw_usage(fmt::format("{} {}: standard input already carries the {}; give the file itself", option,
                              path, stdin_carries));
}

void add_contact_options(CLI::App& app, ContactCliOptions& o, bool with_transient) {
  if (with_transient)
    app.add_option("--model", o.model,
                   "Preset: 'paper' (the equations as printed), 'extended' (physically corrected, "
                   "share/doc/model.md section 6) or 'transient' (steering while driving: shear that builds "
                   "up with displacement on a rolling contact, section 10; needs --soil)")
        ->check(CLI::IsMember({"paper", "extended", "transient"}))
        ->capture_default_str();
  else
    app.add_option("--model", o.model,
                   "Preset: 'paper' (the equations as printed) or 'extended' (physically "
                   "corrected, share/doc/model.md section 6)")
        ->check(CLI::IsMember({"paper", "extended"}))
        ->capture_default_str();
  app.add_option("--wheel", o.wheel,
                 with_transient
                     ? "Extended and transient presets: 'rolling' (default; the wheel turns freely "
                       "about its axle) or 'locked' (a braked wheel; transient: only standing)"
                     : "Extended preset only: 'rolling' (default; the wheel turns freely about its "
                       "axle) or 'locked' (a braked wheel)")
      ->check(CLI::IsMember({"rolling", "locked"}));
  auto* load = add_number_option(app, "--wheel-load", o.wheel_load_N,
                                 "Load W on the modelled wheel, N (default: fraction x front-axle load)");
  auto* fraction = add_number_option(app, "--wheel-load-fraction", o.wheel_load_fraction,
                                     "Share of the front-axle load on the modelled wheel (default "
                                     "1.0 for paper, 0.5 for extended)");
  load->excludes(fraction);
  add_number_option(app, "--sinkage", o.sinkage_m,
                    "Forced static sinkage zs, m: replaces the load balance (a stuck wheel)");
  app.add_option("--tyre", o.tyre,
                 "'rigid' (default: the paper's wheel) or 'flexible' (flattens where its ground pressure "
                 "is below the rigid wheel's peak pressure, and on asphalt; share/doc/model.md section 11)")
      ->check(CLI::IsMember({"rigid", "flexible"}));
  add_number_option(app, "--inflation-bar", o.inflation_bar,
                    "Tyre inflation pressure p_i, bar: overrides the tractor catalog's and implies --tyre "
                    "flexible");
}

ContactCaseOptions contact_case_options(const ContactCliOptions& o) {
  ContactCaseOptions c;
  c.preset =
      o.model == "paper" ? ModelPreset::paper : ModelPreset::extended;  // transient: extended's contact
  if (!o.wheel.empty()) c.wheel = o.wheel == "locked" ? WheelFreedom::locked : WheelFreedom::rolling;
  // The ranges are the options table's (usecases/model_options.hpp), shared with the C library.
  if (o.wheel_load_N) check_option_number("wheel_load_N", *o.wheel_load_N, OptionDoor::command_line);
  if (o.wheel_load_fraction)
    check_option_number("wheel_load_fraction", *o.wheel_load_fraction, OptionDoor::command_line);
  if (o.sinkage_m) check_option_number("sinkage_m", *o.sinkage_m, OptionDoor::command_line);
  if (o.tyre == "rigid" && o.inflation_bar)
    throw_usage("--inflation-bar implies --tyre flexible; it cannot be combined with --tyre rigid");
  if (o.inflation_bar) check_option_number("inflation_bar", *o.inflation_bar, OptionDoor::command_line);
  if (!o.tyre.empty()) c.tyre = o.tyre == "rigid" ? TyreModel::rigid : TyreModel::flexible;
  if (o.inflation_bar) c.inflation_pressure_Pa = units::bar_to_Pa(*o.inflation_bar);
  c.wheel_load_N = o.wheel_load_N;
  c.wheel_load_fraction = o.wheel_load_fraction;
  c.sinkage_m = o.sinkage_m;
  return c;
}

OutputSink::OutputSink(const std::string& path, std::ostream& out) : out_(out) {
  if (!path.empty()) file_ = std::make_unique<AtomicOutputFile>(path);
}

OutputSink::~OutputSink() = default;

std::string standard_output_failure(int error_number) {
  // The stream keeps no errno of its own: the one write(2) left is the reason (a full disk).
  return error_number != 0 ? fmt::format("cannot write to standard output: {}", std::strerror(error_number))
                           : "cannot write to standard output";
}

void OutputSink::write(std::string_view text) {
  if (file_) {
    file_->write(text);
    return;
  }
  errno = 0;
  out_ << text;
  if (!out_) throw Error(ExitCode::io_error, standard_output_failure(errno));
}

void OutputSink::flush() {
  if (!file_) out_.flush();
}

void OutputSink::commit() {
  if (file_) {
    file_->commit();
    return;
  }
  errno = 0;
  out_.flush();  // a full disk shows here, before the tool reports success
  if (!out_) throw Error(ExitCode::io_error, standard_output_failure(errno));
}

InputSource::InputSource(const std::string& path, std::istream& standard_input)
    : stream_(&standard_input), name_("<stdin>") {
  if (path == "-") return;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(ExitCode::no_input, fmt::format("{}: is a directory, expected a file", path));
  file_.open(path, std::ios::binary);
  if (!file_) throw Error(ExitCode::no_input, fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  stream_ = &file_;
  name_ = path;
}

}  // namespace dutycycle::apps
