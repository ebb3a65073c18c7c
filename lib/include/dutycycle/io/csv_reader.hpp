#pragma once
// Streaming CSV reader: one record at a time, never the whole input (README, "Hardening").
#include <cstddef>
#include <functional>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace dutycycle {

/// How the records' fields are separated, as the header line shows it: commas (the tools' own
/// CSV), tabs (LabVIEW's Write Delimited Spreadsheet) or semicolons with decimal commas (a
/// spreadsheet in a comma-decimal locale).
enum class CsvDialect { comma, tab, semicolon_decimal_comma };
/// "comma", "tab" or "semicolon-decimal-comma": the name the provenance gives it.
const char* to_string(CsvDialect dialect);

/// Reads delimited records with a header line, the delimiter detected from the header: a comma
/// if it has one, else a tab, else a semicolon (then the fields' decimal separator is ','); a
/// header separated otherwise ('|', spaces, tabs and semicolons mixed) is refused naming what it
/// found. Tolerates CRLF line ends, a UTF-8 byte-order mark, blank lines and '#' comment lines;
/// fields are trimmed of spaces. Lines longer than max_line_bytes are a data error (bounded
/// memory on hostile input).
class CsvReader {
 public:
  CsvReader(std::istream& in, std::string source, std::size_t max_line_bytes = 1 << 20);

  /// Reads the header; throws Error(data) if the input is empty, a column repeats, or (unless
  /// `numbers_allowed`, for readers that also take bare values) the first line holds numbers
  /// instead of column names.
  const std::vector<std::string>& read_header(bool numbers_allowed = false);
  const std::vector<std::string>& header() const { return header_; }
  /// The delimiter read_header detected.
  CsvDialect dialect() const { return dialect_; }

  /// Reads the next record into fields; false at end of input. Throws Error(data) naming
  /// source:line when the number of fields differs from the header's.
  bool next(std::vector<std::string>& fields);

  /// Index of a header column, or -1.
  int column(const std::string& name) const;

  /// The '#' comment lines before the header (without the '#'), e.g. a provenance line.
  const std::vector<std::string>& leading_comments() const { return comments_; }

  /// "<source>:<line>" of the last line read, for messages.
  std::string where() const;
  std::size_t line_number() const { return line_number_; }

  /// Parses a field as a finite number (locale-independent); throws Error(data) naming
  /// source:line, the column and the text otherwise.
  double number(const std::vector<std::string>& fields, std::size_t index) const;

  /// Called whenever the reader is about to wait for more input (the input's buffer is empty):
  /// a streaming filter flushes its answers there, so that a client that waits for each answer
  /// gets it at once, while bulk input is answered in buffer-sized writes.
  void on_wait(std::function<void()> hook) { wait_hook_ = std::move(hook); }

 private:
  bool read_line(std::string& line);

  std::istream& in_;
  std::string source_;
  std::size_t max_line_bytes_;
  std::size_t line_number_ = 0;
  std::vector<std::string> header_;
  CsvDialect dialect_ = CsvDialect::comma;
  std::vector<std::string> comments_;
  std::function<void()> wait_hook_;
};

/// Whether `text` is a decimal number: an optional single sign, digits with an optional point
/// (or a point and digits), an optional exponent. No hex, inf, nan, nor a second sign.
bool is_decimal_number(std::string_view text);

/// Parses the whole text as a finite double with std::from_chars (no locale) when it is a
/// decimal number (is_decimal_number); false otherwise.
bool parse_finite_double(const std::string& text, double& value);

}  // namespace dutycycle
