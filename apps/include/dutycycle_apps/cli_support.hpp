#pragma once
// Command-line handling shared by the tools: CLI11's outcomes mapped onto our exit codes.
#include <iosfwd>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace dutycycle::apps {

/// Parses `args` (without argv[0]). Returns false when --help or --version was answered on
/// `out` (the tool then exits 0); throws Error(usage) with CLI11's message otherwise.
bool parse_command_line(CLI::App& app, const std::vector<std::string>& args, std::ostream& out);

/// Requires a finite value (CLI11 accepts "nan" and "inf" as numbers).
void require_finite(const std::string& option, double value, const char* expected);

}  // namespace dutycycle::apps
