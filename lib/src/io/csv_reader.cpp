#include "dutycycle/io/csv_reader.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

char delimiter_of(CsvDialect dialect) {
  return dialect == CsvDialect::tab ? '\t' : dialect == CsvDialect::comma ? ',' : ';';
}

void split(const std::string& line, char delimiter, std::vector<std::string>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(delimiter, start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

/// The delimiter of a header line (CsvReader's rule); Error(data) for one it does not take.
CsvDialect detect_dialect(const std::string& line, const std::string& where) {
  if (line.find(',') != std::string::npos) return CsvDialect::comma;  // as always: tabs are spaces there
  const bool tab = line.find('\t') != std::string::npos, semicolon = line.find(';') != std::string::npos;
  const auto refuse = [&](const std::string& found) {
    throw_data(
        fmt::format("{}: the header line is {}: expected columns separated by commas, by tabs, or "
                    "by semicolons (with decimal commas)",
                    where, found));
  };
  if (tab && semicolon) refuse("separated by both tabs and semicolons");
  if (tab) return CsvDialect::tab;
  if (semicolon) return CsvDialect::semicolon_decimal_comma;
  if (line.find('|') != std::string::npos) refuse("separated by '|'");
  const std::string content = trim(line);
  if (content.find(' ') != std::string::npos) refuse("separated by spaces");
  return CsvDialect::comma;  // one column
}

}  // namespace

const char* to_string(CsvDialect dialect) {
  switch (dialect) {
    case CsvDialect::comma: return "comma";
    case CsvDialect::tab: return "tab";
    case CsvDialect::semicolon_decimal_comma: break;
  }
  return "semicolon-decimal-comma";
}

bool is_decimal_number(std::string_view text) {
  // [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?: the one grammar of every number
  // a tool reads (README, "Numbers"); "+-10", "--10", hex, inf and nan are not numbers.
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i > start;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  const bool integer_part = digits();
  bool fraction_part = false;
  if (i < text.size() && text[i] == '.') {
    ++i;
    fraction_part = digits();
  }
  if (!integer_part && !fraction_part) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == text.size();
}

bool parse_finite_double(const std::string& text, double& value) {
  if (!is_decimal_number(text)) return false;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;  // from_chars rejects a leading '+'
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

CsvReader::CsvReader(std::istream& in, std::string source, std::size_t max_line_bytes)
    : in_(in), source_(std::move(source)), max_line_bytes_(max_line_bytes) {}

std::string CsvReader::where() const { return fmt::format("{}:{}", source_, line_number_); }

bool CsvReader::read_line(std::string& line) {
  while (true) {
    line.clear();
    // Read at most max_line_bytes_ + 1 characters so that a hostile line cannot grow memory.
    // Straight from the stream buffer: no sentry per character (which would flush a tied
    // output stream each time).
    std::streambuf& buffer = *in_.rdbuf();
    int ch;
    bool any = false;
    while (true) {
      if (wait_hook_ && buffer.in_avail() <= 0) wait_hook_();
      ch = buffer.sbumpc();
      if (ch == std::char_traits<char>::eof()) {
        in_.setstate(std::ios::eofbit);
        break;
      }
      any = true;
      if (ch == '\n') break;
      if (line.size() >= max_line_bytes_) {
        ++line_number_;
        throw_data(fmt::format("{}: line longer than {} bytes (not a CSV record)", where(), max_line_bytes_));
      }
      line.push_back(static_cast<char>(ch));
    }
    if (!any) return false;
    ++line_number_;
    if (line_number_ == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);  // UTF-8 BOM
    if (!line.empty() && line.back() == '\r') line.pop_back();                    // CRLF
    const std::string content = trim(line);
    if (!content.empty() && content.front() == '#' && header_.empty() && comments_.size() < 64)
      comments_.push_back(content.substr(1));
    if (content.empty() || content.front() == '#') continue;
    return true;
  }
}

const std::vector<std::string>& CsvReader::read_header(bool numbers_allowed) {
  std::string line;
  if (!read_line(line)) throw_data(fmt::format("{}: empty input, expected a CSV header line", source_));
  dialect_ = detect_dialect(line, where());
  split(line, delimiter_of(dialect_), header_);
  double number = 0.0;
  if (!numbers_allowed && parse_finite_double(header_.front(), number))
    throw_data(
        fmt::format("{}: the first line holds numbers ({}), not column names: a header line naming the "
                    "columns must come first",
                    where(), line.size() > 60 ? line.substr(0, 57) + "..." : line));
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i].empty()) throw_data(fmt::format("{}: header column {} is empty", where(), i + 1));
    for (std::size_t j = 0; j < i; ++j)
      if (header_[i] == header_[j])
        throw_data(fmt::format("{}: header column \"{}\" appears twice", where(), header_[i]));
  }
  return header_;
}

bool CsvReader::next(std::vector<std::string>& fields) {
  std::string line;
  if (!read_line(line)) return false;
  split(line, delimiter_of(dialect_), fields);
  if (fields.size() != header_.size())
    throw_data(fmt::format("{}: {} fields, expected {} as in the header ({})", where(), fields.size(),
                           header_.size(), fmt::join(header_, ",")));
  return true;
}

int CsvReader::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  return -1;
}

double CsvReader::number(const std::vector<std::string>& fields, std::size_t index) const {
  double value = 0.0;
  if (dialect_ == CsvDialect::semicolon_decimal_comma) {
    // The decimal comma is the point; a '.' there (a thousands separator?) is not a number.
    std::string text = fields[index];
    const bool point = text.find('.') != std::string::npos;
    for (char& c : text)
      if (c == ',') c = '.';
    if (!point && parse_finite_double(text, value)) return value;
    throw_data(
        fmt::format("{}: column {}: \"{}\" is not a finite number with a decimal comma (the header is "
                    "semicolon-separated)",
                    where(), header_[index],
                    fields[index].size() > 40 ? fields[index].substr(0, 40) + "..." : fields[index]));
  }
  if (!parse_finite_double(fields[index], value))
    throw_data(fmt::format("{}: column {}: \"{}\" is not a finite number", where(), header_[index],
                           fields[index].size() > 40 ? fields[index].substr(0, 40) + "..." : fields[index]));
  return value;
}

}  // namespace dutycycle
