#include "dutycycle/chain/maneuver_log.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dutycycle/core/error.hpp"

namespace dutycycle {

ManeuverLogReader::ManeuverLogReader(std::istream& in, std::string source) : reader_(in, std::move(source)) {
  reader_.read_header();
  t_column_ = reader_.column("t_s");
  angle_column_ = reader_.column("wheel_angle_deg");
  speed_column_ = reader_.column("v_m_per_s");
  if (t_column_ < 0 || angle_column_ < 0)
    throw_data(fmt::format("{}: the header needs columns t_s and wheel_angle_deg (found {})", reader_.where(),
                           fmt::join(reader_.header(), ",")));
}

bool ManeuverLogReader::next(ManeuverLogRow& row) {
  if (!reader_.next(fields_)) return false;
  row.t_s = reader_.number(fields_, static_cast<std::size_t>(t_column_));
  row.wheel_angle_deg = reader_.number(fields_, static_cast<std::size_t>(angle_column_));
  row.v_m_per_s = has_speed() ? reader_.number(fields_, static_cast<std::size_t>(speed_column_)) : 0.0;
  if (!(std::abs(row.v_m_per_s) <= max_vehicle_speed_m_per_s))
    throw_data(fmt::format("{}: v_m_per_s = {}: expected a tractor speed within +-{} m/s", reader_.where(),
                           row.v_m_per_s, max_vehicle_speed_m_per_s));
  if (started_ && !(row.t_s > previous_t_s_))
    throw_data(fmt::format("{}: t_s = {} does not increase (previous sample {} s): time must go forward",
                           reader_.where(), row.t_s, previous_t_s_));
  started_ = true;
  previous_t_s_ = row.t_s;
  return true;
}

}  // namespace dutycycle
