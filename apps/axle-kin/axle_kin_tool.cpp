// axle-kin: steering-linkage kinematics and statics between the end stops, for any axle of the
// library, in closed form or through the independent multibody model (model.md §3–4, §13). A
// thin layer over the library.
#include <optional>
#include <ostream>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/usecases/axle_kin_run.hpp"
#include "dutycycle_apps/cli_support.hpp"
#include "dutycycle_apps/tools.hpp"

namespace dutycycle::apps {
// The tool's options and help text, in a namespace of their own so that the tools' files can
// be compiled together (CMAKE_UNITY_BUILD).
namespace axle_kin_cli {

constexpr const char* description =
    "Steering-linkage kinematics and statics of the front axle between its end stops, for any layout\n"
    "of the library (share/doc/model.md sections 3-4 and 13, steering_linkage.type in the tractor\n"
    "catalog): the paper's through-rod axle (u is the rod position, the stops the bench cylinder's\n"
    "stroke) or a steering trapezoid with one cylinder or with twin cross-plumbed cylinders (u is the\n"
    "cylinder's travel toward steering right, the twins' mean travel; the stops are the locks).\n"
    "Sweep mode (default) writes --points rows evenly between the stops; filter mode (--from COLUMN)\n"
    "reads one value per line, or a CSV with that column, on stdin and writes one row per input row,\n"
    "streamed. force_N is the static generalised force that balances --hub-torque-Nm on each hub\n"
    "(F = M_R dgamma_R/du + M_L dgamma_L/du), or, when the input CSV has M_R_Nm and M_L_Nm columns\n"
    "(dutycycle-gen's output), each row's own torques. A trapezoid's rows give each cylinder's\n"
    "pin-to-pin length instead of the tie-rod angles, and p_plus_u_bar / p_minus_u_bar: the static\n"
    "pressure of the line whose chambers push toward +u (toward -u) that holds force_N, the other\n"
    "line at tank. --plan-view writes a trapezoid's parts as line segments at both locks and straight\n"
    "ahead (share/plots/plan_view.gp draws them).\n\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 unreadable input, 73 cannot create output,\n"
    "74 write error, 70 internal error.";

struct Options {
  AxleKinRequest request;
  std::string solver = "closed-form";
  int points = 21;
  std::string from;
  bool compare = false;
  bool plan_view = false;
  std::string output;
};

void add_options(CLI::App& app, Options& o) {
  AxleKinRequest& r = o.request;
  app.add_option("--tractor", r.tractor,
                 "Tractor catalog (its steering linkage, of any type, and kingpin angle)")
      ->capture_default_str();
  app.add_option("--bench", r.bench,
                 "Bench catalog (steering unit; the through-rod axle's cylinder and stroke)")
      ->capture_default_str();
  app.add_option("--solver", o.solver,
                 "closed-form (Eq. 3.2-3.6, planar) or multibody (3-D constraint solve with the "
                 "kingpin inclination)")
      ->check(CLI::IsMember({"closed-form", "multibody"}))
      ->capture_default_str();
  add_integer_option(app, "--points", o.points,
                     "Sweep mode: rows evenly spaced between the end stops (>= 2)");
  app.add_option("--from", o.from, "Filter mode: read u_m, wheel_angle_deg or gamma_R_deg values on stdin")
      ->check(CLI::IsMember({"u_m", "wheel_angle_deg", "gamma_R_deg"}));
  app.add_flag("--compare", o.compare,
               "Print the largest deviation of each column between the two solvers over the sweep");
  app.add_flag("--plan-view", o.plan_view,
               "Write a trapezoid axle's parts as segments (pose,element,x1_m,y1_m,x2_m,y2_m) at the left "
               "lock, straight ahead and the right lock");
  app.add_flag("--per-hub", r.per_hub,
               "Append each hub's share of force_N (force_R_N, force_L_N: M dgamma/du of that hub) and the "
               "hub angles' second derivatives (d2gamma_R_du2_rad_per_m2, d2gamma_L_du2_rad_per_m2); closed "
               "form only");
  add_number_option(app, "--hub-torque-Nm", r.hub_torque_Nm,
                    "Torque M on each hub, N*m, for the force_N column");
  add_number_option(app, "--kingpin-angle-deg", r.kingpin_angle_deg,
                    "Override the tractor's kingpin angle delta, degrees (e.g. 0 to compare in the plane)");
  app.add_option("-o,--output", o.output, "Write to FILE atomically instead of standard output");
}

/// The options each mode takes beyond the common ones (README, "Options that do not apply").
const ModeOptionTable axle_kin_modes = {
    {"the sweep", {"--points", "--solver", "--hub-torque-Nm", "--per-hub"}},
    {"--from", {"--from", "--solver", "--hub-torque-Nm", "--per-hub"}},
    {"--compare", {"--compare", "--points", "--hub-torque-Nm"}},  // both solvers
    {"--plan-view", {"--plan-view"}},                             // poses: no stroke, no load
};

void check_options(const CLI::App& app, const Options& o) {
  if (o.points < 2) throw_usage(fmt::format("--points {}: expected at least 2", o.points));
  if (o.points > 10000000) throw_usage(fmt::format("--points {}: expected at most 10000000", o.points));
  if (o.compare && !o.from.empty()) throw_usage("--compare sweeps the stroke; it does not take --from");
  if (o.plan_view && (o.compare || !o.from.empty()))
    throw_usage("--plan-view writes the linkage's poses; it takes neither --compare nor --from");
  refuse_options_outside(app, axle_kin_modes,
                         o.plan_view       ? "--plan-view"
                         : o.compare       ? "--compare"
                         : !o.from.empty() ? "--from"
                                           : "the sweep");
  if (o.request.per_hub && (o.solver == "multibody" || o.compare || o.plan_view))
    throw_usage(
        "--per-hub adds the closed form's columns (the multibody model solves first derivatives only); it "
        "takes neither --solver multibody, --compare nor --plan-view");
  const std::optional<double>& delta = o.request.kingpin_angle_deg;
  if (delta && !(*delta >= 0 && *delta < 30))
    throw_usage(fmt::format("--kingpin-angle-deg {}: expected 0 <= delta < 30", *delta));
}

}  // namespace axle_kin_cli

int axle_kin(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
             std::ostream& /*err*/) {
  using namespace axle_kin_cli;
  CLI::App app(description, "axle-kin");
  Options o;
  add_options(app, o);
  if (!parse_command_line(app, args, out)) return 0;
  check_options(app, o);
  if (!o.from.empty())
    refuse_catalogs_on_stdin({{"--tractor", o.request.tractor}, {"--bench", o.request.bench}},
                             "filter's values");
  o.request.multibody = o.solver == "multibody";
  AxleKinRun run(o.request);
  OutputSink sink(o.output, out);
  if (o.plan_view)
    run.write_plan_view(sink);
  else if (o.compare)
    run.write_comparison(o.points, sink);
  else if (o.from.empty())
    run.write_sweep(o.points, sink);
  else
    run.write_filter(in, "<stdin>", o.from, sink);
  sink.commit();
  return 0;
}

}  // namespace dutycycle::apps
