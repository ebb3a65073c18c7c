#include "dutycycle/usecases/axle_kin_run.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/number_format.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/io/catalog_path.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/plan_view.hpp"
#include "dutycycle/kinematics/steering_axles.hpp"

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
      axle_(make_steering_axle(tractor_, bench_, tractor_source_)),
      unit_(bench_, *axle_),
      table_(make_axle_table(tractor_, bench_, *axle_, unit_)) {
  if (r.per_hub && r.multibody)
    throw_parameter("per_hub",
                    "the per-hub columns come from the closed form (the multibody model solves first "
                    "derivatives only)");
}

AxleRow AxleKinRun::sample(bool multibody, double u, double M_R, double M_L) {
  return multibody ? table_->multibody(u, M_R, M_L) : table_->closed_form(u, M_R, M_L);
}

std::string AxleKinRun::table_header() const {
  std::string h = table_->csv_header();
  if (request_.per_hub) {
    h.pop_back();  // the newline
    h += ",force_R_N,force_L_N,d2gamma_R_du2_rad_per_m2,d2gamma_L_du2_rad_per_m2\n";
  }
  return h;
}

std::string AxleKinRun::table_row(double u, double M_R, double M_L) {
  std::string line = table_->csv_row(sample(request_.multibody, u, M_R, M_L));
  if (!request_.per_hub) return line;
  // The closed form's own state at u (model.md §3-4, §13): force_N is the sum of these shares.
  const AxleState st = axle_->at(u);
  const HubForceShares f = hub_force_shares(st, M_R, M_L);
  line.pop_back();
  // 1 µN as force_N; 1e-9 rad/m² as the first derivatives' 1e-9 rad/m.
  return line + fmt::format(",{},{},{},{}\n", format_fixed(f.right_N, 6), format_fixed(f.left_N, 6),
                            format_fixed(st.d2gamma_R_du2, 9), format_fixed(st.d2gamma_L_du2, 9));
}

double AxleKinRun::sweep_u(int k, int points) const {
  const double lo = axle_->u_min(), hi = axle_->u_max();
  return k == points - 1 ? hi : lo + (hi - lo) * k / (points - 1);
}

void AxleKinRun::write_sweep(int points, TextSink& sink) {
  const double M = request_.hub_torque_Nm;
  PrefixedSink out(sink, table_header());  // with the first row: a solve refused there writes nothing
  for (int k = 0; k < points; ++k) out.write(table_row(sweep_u(k, points), M, M));
  out.finish();
}

void AxleKinRun::write_comparison(int points, TextSink& out) {
  const auto& columns = table_->columns();
  const double M = request_.hub_torque_Nm;
  std::vector<double> worst(columns.size(), 0.0), at_u(columns.size(), 0.0);
  for (int k = 0; k < points; ++k) {
    const double u = sweep_u(k, points);
    const AxleRow c = sample(false, u, M, M), m = sample(true, u, M, M);
    for (std::size_t i = 1; i < columns.size(); ++i) {
      double d = std::abs(c[i] - m[i]);
      if (columns[i].unit == "relative") d /= std::max(std::abs(c[i]), 1e-300);
      if (d > worst[i]) {
        worst[i] = d;
        at_u[i] = u;
      }
    }
  }
  out.write("column,max_deviation,unit,at_u_m\n");
  for (std::size_t i = 1; i < columns.size(); ++i)
    out.write(fmt::format("{},{:.3e},{},{:.6f}\n", columns[i].name, worst[i], columns[i].unit, at_u[i]));
}

void AxleKinRun::write_plan_view(TextSink& out) {
  if (axle_->type() == LinkageType::through_rod)
    throw_data(
        fmt::format("{}: a plan view needs a trapezoid axle (steering_linkage.type single-cylinder or "
                    "twin-cylinder); a through-rod catalog does not place the kingpins",
                    tractor_source_));
  const auto& axle = static_cast<const TrapezoidAxle&>(*axle_);
  out.write("pose,element,x1_m,y1_m,x2_m,y2_m\n");
  for (const auto& [pose, gamma] :
       {std::pair{"left-lock", axle.gamma_R_min()}, std::pair{"straight-ahead", 0.0},
        std::pair{"right-lock", axle.gamma_R_max()}})
    for (const PlanSegment& s : plan_view(axle, gamma, tractor_))
      out.write(fmt::format("{},{},{},{},{},{}\n", pose, s.element, format_fixed(s.from.x(), 6),
                            format_fixed(s.from.y(), 6), format_fixed(s.to.x(), 6),
                            format_fixed(s.to.y(), 6)));
}

double AxleKinRun::u_from(const std::string& column, double value, const std::string& where) {
  if (column == "gamma_R_deg") {
    const double gamma = units::deg_to_rad(value);
    try {
      return request_.multibody ? table_->multibody_u_from_gamma_R(gamma) : axle_->u_from_gamma_R(gamma);
    } catch (const Error& e) {
      throw_data(fmt::format("{}: {}", where, e.what()));
    }
  }
  const double u = column == "wheel_angle_deg" ? unit_.rod_position_m(units::deg_to_rad(value)) : value;
  if (!axle_->end_stops().reach(u)) {
    if (axle_->type() == LinkageType::through_rod)
      throw_data(fmt::format("{}: {} = {} gives u = {:.6f} m, beyond the end stops (|u| <= {} m)", where,
                             column, value, u, axle_->u_max()));
    throw_data(fmt::format("{}: {} = {} gives u = {:.6f} m, beyond the end stops ({} <= u <= {} m)", where,
                           column, value, u, axle_->u_min(), axle_->u_max()));
  }
  return u;
}

void AxleKinRun::write_filter(std::istream& in, const std::string& source, const std::string& column,
                              TextSink& sink) {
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
  PrefixedSink out(sink, table_header());  // the header goes out with the first valid row
  // A CSV with M_R_Nm and M_L_Nm (dutycycle-gen's output) gives each row its own hub torques.
  const int M_R_column = bare ? -1 : reader.column("M_R_Nm"),
            M_L_column = bare ? -1 : reader.column("M_L_Nm");
  const bool row_torques = M_R_column >= 0 && M_L_column >= 0;
  const auto emit = [&](double value, const std::vector<std::string>* row) {
    const double u = u_from(column, value, reader.where());
    const double M = request_.hub_torque_Nm;
    const auto torque = [&](int c) { return reader.number(*row, static_cast<std::size_t>(c)); };
    out.write(row_torques ? table_row(u, torque(M_R_column), torque(M_L_column)) : table_row(u, M, M));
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
  out.finish();
}

}  // namespace dutycycle
