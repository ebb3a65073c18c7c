#include "dutycycle/usecases/axle_kin_run.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/io/catalog_path.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/io/csv_reader.hpp"

namespace dutycycle {
namespace {

Tractor tractor_with_kingpin(const std::string& path, const std::optional<double>& kingpin_angle_deg) {
  Tractor tractor = tractor_from_catalog(read_json_document(path));
  if (kingpin_angle_deg) tractor.kingpin_angle_rad = units::deg_to_rad(*kingpin_angle_deg);
  return tractor;
}

}  // namespace

AxleKinRun::AxleKinRun(const AxleKinRequest& r)
    : request_(r),
      tractor_source_(resolve_catalog(r.tractor, "tractors")),
      tractor_(tractor_with_kingpin(tractor_source_, r.kingpin_angle_deg)),
      bench_(bench_from_catalog(read_json_document(resolve_catalog(r.bench, "bench")))),
      kinematics_(tractor_.linkage, bench_.steering_cylinder.stroke_m, tractor_source_),
      unit_(bench_),
      multibody_(tractor_.linkage, tractor_.kingpin_angle_rad, bench_.steering_cylinder.stroke_m),
      multibody_data_(multibody_.make_data()) {}

AxleSample AxleKinRun::sample(bool multibody, double u, double M_R, double M_L) {
  return multibody ? multibody_sample(multibody_, multibody_data_, unit_, u, M_R, M_L)
                   : closed_form_sample(kinematics_, unit_, u, M_R, M_L);
}

namespace {
/// The k-th of `points` rod positions evenly across the stroke; the last is the stop exactly.
double sweep_u(double half, int k, int points) {
  return k == points - 1 ? half : -half + 2.0 * half * k / (points - 1);
}
}  // namespace

void AxleKinRun::write_sweep(int points, TextSink& out) {
  const double half = kinematics_.half_stroke(), M = request_.hub_torque_Nm;
  out.write(axle_csv_header());
  for (int k = 0; k < points; ++k)
    out.write(axle_csv_row(sample(request_.multibody, sweep_u(half, k, points), M, M)));
}

void AxleKinRun::write_comparison(int points, TextSink& out) {
  const auto& columns = axle_columns();
  const double half = kinematics_.half_stroke(), M = request_.hub_torque_Nm;
  std::vector<double> worst(columns.size(), 0.0), at_u(columns.size(), 0.0);
  for (int k = 0; k < points; ++k) {
    const double u = sweep_u(half, k, points);
    const AxleSample c = sample(false, u, M, M), m = sample(true, u, M, M);
    for (std::size_t i = 1; i < columns.size(); ++i) {
      double d = std::abs(axle_column_value(c, i) - axle_column_value(m, i));
      if (columns[i] == "force_N") d /= std::max(std::abs(axle_column_value(c, i)), 1e-300);
      if (d > worst[i]) {
        worst[i] = d;
        at_u[i] = u;
      }
    }
  }
  out.write("column,max_deviation,unit,at_u_m\n");
  for (std::size_t i = 1; i < columns.size(); ++i) {
    const char* unit =
        columns[i] == "force_N" ? "relative" : (columns[i].ends_with("_deg") ? "deg" : "rad/m");
    out.write(fmt::format("{},{:.3e},{},{:.6f}\n", columns[i], worst[i], unit, at_u[i]));
  }
}

double AxleKinRun::u_from(const std::string& column, double value, const std::string& where) {
  if (column == "gamma_R_deg") {
    const double gamma = units::deg_to_rad(value);
    try {
      return request_.multibody ? multibody_.u_from_gamma_R(multibody_data_, gamma)
                                : kinematics_.u_from_gamma_R(gamma);
    } catch (const Error& e) {
      throw_data(fmt::format("{}: {}", where, e.what()));
    }
  }
  const double u = column == "wheel_angle_deg" ? unit_.rod_position_m(units::deg_to_rad(value)) : value;
  if (!kinematics_.end_stops().reach(u))
    throw_data(fmt::format("{}: {} = {} gives u = {:.6f} m, beyond the end stops (|u| <= {} m)", where,
                           column, value, u, kinematics_.half_stroke()));
  return u;
}

void AxleKinRun::write_filter(std::istream& in, const std::string& source, const std::string& column,
                              TextSink& out) {
  CsvReader reader(in, source);
  const auto& header = reader.read_header(/*numbers_allowed=*/true);
  double first_value = 0.0;
  const bool bare = header.size() == 1 && parse_finite_double(header[0], first_value);
  const int value_column = bare ? 0 : reader.column(column);
  if (value_column < 0)
    throw_data(
        fmt::format("{}:{}: no column \"{}\" in the header ({}); give one value per line or a CSV with "
                    "that column",
                    source, reader.line_number(), column, fmt::join(header, ",")));
  out.write(axle_csv_header());  // only once the input's header was accepted
  // A CSV with M_R_Nm and M_L_Nm (dutycycle-gen's output) gives each row its own hub torques.
  const int M_R_column = bare ? -1 : reader.column("M_R_Nm"),
            M_L_column = bare ? -1 : reader.column("M_L_Nm");
  const bool row_torques = M_R_column >= 0 && M_L_column >= 0;
  const auto emit = [&](double value, const std::vector<std::string>* row) {
    const double u = u_from(column, value, reader.where());
    const double M = request_.hub_torque_Nm;
    const auto torque = [&](int c) { return reader.number(*row, static_cast<std::size_t>(c)); };
    out.write(axle_csv_row(row_torques ? sample(request_.multibody, u, torque(M_R_column), torque(M_L_column))
                                       : sample(request_.multibody, u, M, M)));
    out.flush();
  };
  if (bare) emit(first_value, nullptr);
  std::vector<std::string> fields;
  while (reader.next(fields)) {
    double value = 0.0;
    if (!bare)
      value = reader.number(fields, static_cast<std::size_t>(value_column));
    else if (!parse_finite_double(fields[0], value))
      throw_data(
          fmt::format("{}: column {}: \"{}\" is not a finite number", reader.where(), column, fields[0]));
    emit(value, &fields);
  }
}

}  // namespace dutycycle
