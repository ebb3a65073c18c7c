#pragma once
// A logged manoeuvre read row by row: the bench log of a `file` manoeuvre and the samples of a
// co-simulation stream share one reader, so they share every check.
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "dutycycle/io/csv_reader.hpp"

namespace dutycycle {

/// The largest |V| a manoeuvre may drive at (72 km/h, above any tractor's road speed).
inline constexpr double max_vehicle_speed_m_per_s = 20.0;

struct ManeuverLogRow {
  double t_s = 0.0;
  double wheel_angle_deg = 0.0;
  double v_m_per_s = 0.0;  ///< the optional v_m_per_s column (0 without it)
};

/// Reads a CSV with columns t_s and wheel_angle_deg, and v_m_per_s where it has one (others are
/// ignored), streaming. Time must increase strictly from row to row.
class ManeuverLogReader {
 public:
  /// Reads the header; Error(data) naming source:line if a column is missing.
  ManeuverLogReader(std::istream& in, std::string source);

  /// The next row; false at the end of the input. Error(data) naming source:line for a field
  /// that is not a finite number or a time that does not increase.
  bool next(ManeuverLogRow& row);

  /// "<source>:<line>" of the last line read, for messages.
  std::string where() const { return reader_.where(); }
  /// Whether the header has a v_m_per_s column.
  bool has_speed() const { return speed_column_ >= 0; }
  /// The delimiter the header showed (CsvReader).
  CsvDialect dialect() const { return reader_.dialect(); }

  /// See CsvReader::on_wait: called before the reader waits for more input.
  void on_wait(std::function<void()> hook) { reader_.on_wait(std::move(hook)); }

 private:
  CsvReader reader_;
  std::vector<std::string> fields_;
  int t_column_ = -1, angle_column_ = -1, speed_column_ = -1;
  bool started_ = false;
  double previous_t_s_ = 0.0;
};

}  // namespace dutycycle
