#pragma once
// Command-line handling shared by the tools: CLI11's outcomes mapped onto our exit codes.
#include <fstream>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "dutycycle/io/output_file.hpp"
#include "dutycycle/io/text_sink.hpp"
#include "dutycycle/usecases/contact_case.hpp"

namespace dutycycle::apps {

/// Parses `args` (without argv[0]). Returns false when --help or --version was answered on
/// `out` (the tool then exits 0); throws Error(usage) with CLI11's message otherwise.
bool parse_command_line(CLI::App& app, const std::vector<std::string>& args, std::ostream& out);

/// A numeric option parsed like every number in this project (is_decimal_number, then
/// std::from_chars: finite, no locale, no hex; CLI11's own conversion takes "nan", "inf", "0x10"
/// and "+-10"); --help shows its type (FLOAT, or `type_name`).
CLI::Option* add_number_option(CLI::App& app, const std::string& name, std::optional<double>& target,
                               const std::string& help, const char* type_name = "FLOAT");
CLI::Option* add_number_option(CLI::App& app, const std::string& name, double& target,
                               const std::string& help);
/// The same grammar for a whole number (INT in --help): "1e3" is 1000, "2.5" is refused.
CLI::Option* add_integer_option(CLI::App& app, const std::string& name, int& target, const std::string& help);

/// The options that only some modes of a tool take, mode by mode: one table per tool, the one
/// place that says which option a mode uses (README, "Options that do not apply"). An option in
/// no row is taken by every mode.
struct ModeOptions {
  std::string mode;                  ///< as the message names it, e.g. "--maneuver sine"
  std::vector<std::string> options;  ///< the mode-specific options it takes
};
using ModeOptionTable = std::vector<ModeOptions>;

/// Refuses (Error(usage)) the first option given on the command line that appears in `table`
/// but not in the row of `mode`; the message lists what that mode takes.
void refuse_options_outside(const CLI::App& app, const ModeOptionTable& table, const std::string& mode);

/// Refuses (Error(usage)) a catalog option whose file is the standard input (`--soil
/// /dev/stdin`) when `stdin_carries` (e.g. "manoeuvre's log") is read from there: the catalog
/// would swallow it. `catalogs`: (option, path) pairs; "-" and "" are not catalogs.
void refuse_catalogs_on_stdin(const std::vector<std::pair<std::string, std::string>>& catalogs,
                              const std::string& stdin_carries);

/// The contact-model options soil-sinkage and dutycycle-gen share, as given on the command line.
struct ContactCliOptions {
  std::string model = "paper";
  std::string wheel;
  std::optional<double> wheel_load_N;
  std::optional<double> wheel_load_fraction;
  std::optional<double> sinkage_m;
  std::string tyre;  ///< "", rigid or flexible
  std::optional<double> inflation_bar;
};
/// `with_transient`: --model also takes `transient` (dutycycle-gen: the preset has a time).
void add_contact_options(CLI::App& app, ContactCliOptions& options, bool with_transient = false);
/// Checks the values (Error(usage) otherwise) and converts them; `transient` takes the extended
/// preset's contact (model.md §10).
ContactCaseOptions contact_case_options(const ContactCliOptions& options);

/// "cannot write to standard output: <why>" (strerror of `error_number`, when there is one).
std::string standard_output_failure(int error_number);

/// A tool's output: standard output, or -o FILE written atomically (dutycycle::AtomicOutputFile).
/// Nothing reaches FILE unless commit() is called.
class OutputSink : public TextSink {
 public:
  OutputSink(const std::string& path, std::ostream& out);
  ~OutputSink() override;
  void write(std::string_view text) override;
  /// Flushes standard output (a streaming filter answers each input line at once).
  void flush() override;
  void commit();

 private:
  std::ostream& out_;
  std::unique_ptr<AtomicOutputFile> file_;
};

/// An input stream: standard input for "-", otherwise the named file (streamed, never read
/// whole). Throws Error(no_input) naming the file if it cannot be read.
class InputSource {
 public:
  InputSource(const std::string& path, std::istream& standard_input);
  std::istream& stream() { return *stream_; }
  const std::string& name() const { return name_; }

 private:
  std::ifstream file_;
  std::istream* stream_;
  std::string name_;
};

}  // namespace dutycycle::apps
