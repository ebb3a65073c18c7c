// axle-kin: steering-linkage kinematics and statics over the bench's stroke, in closed form or
// through the independent multibody model (model.md §3–4). A thin layer over the library.
#include <optional>
#include <ostream>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/usecases/axle_kin_run.hpp"
#include "dutycycle_apps/cli_support.hpp"
#include "dutycycle_apps/tools.hpp"

namespace dutycycle::apps {
namespace {

constexpr const char* description =
    "Steering-linkage kinematics and statics of the front axle over the bench's cylinder stroke\n"
    "(share/doc/model.md sections 3-4). Sweep mode (default) writes --points rows evenly across the full\n"
    "stroke; filter mode (--from COLUMN) reads one value per line, or a CSV with that column, on\n"
    "stdin and writes one row per input row, streamed. force_N is the static actuator force that\n"
    "balances --hub-torque-Nm on each hub (F = M_R dgamma_R/du + M_L dgamma_L/du), or, when the\n"
    "input CSV has M_R_Nm and M_L_Nm columns (dutycycle-gen's output), each row's own torques.\n\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 unreadable input, 73 cannot create output,\n"
    "74 write error, 70 internal error.";

struct Options {
  AxleKinRequest request;
  std::string solver = "closed-form";
  int points = 21;
  std::string from;
  bool compare = false;
  std::string output;
};

void add_options(CLI::App& app, Options& o) {
  AxleKinRequest& r = o.request;
  app.add_option("--tractor", r.tractor, "Tractor catalog (its steering linkage and kingpin angle)")
      ->capture_default_str();
  app.add_option("--bench", r.bench, "Bench catalog (steering unit and cylinder stroke)")
      ->capture_default_str();
  app.add_option("--solver", o.solver,
                 "closed-form (Eq. 3.2-3.6, planar) or multibody (3-D constraint solve with the "
                 "kingpin inclination)")
      ->check(CLI::IsMember({"closed-form", "multibody"}))
      ->capture_default_str();
  app.add_option("--points", o.points, "Sweep mode: rows evenly spaced across the full stroke (>= 2)")
      ->capture_default_str();
  app.add_option("--from", o.from, "Filter mode: read u_m, wheel_angle_deg or gamma_R_deg values on stdin")
      ->check(CLI::IsMember({"u_m", "wheel_angle_deg", "gamma_R_deg"}));
  app.add_flag("--compare", o.compare,
               "Print the largest deviation of each column between the two solvers over the sweep");
  add_number_option(app, "--hub-torque-Nm", r.hub_torque_Nm,
                    "Torque M on each hub, N*m, for the force_N column");
  add_number_option(app, "--kingpin-angle-deg", r.kingpin_angle_deg,
                    "Override the tractor's kingpin angle delta, degrees (e.g. 0 to compare in the plane)");
  app.add_option("-o,--output", o.output, "Write to FILE atomically instead of standard output");
}

void check_options(const Options& o) {
  if (o.points < 2) throw_usage(fmt::format("--points {}: expected at least 2", o.points));
  if (o.points > 10000000) throw_usage(fmt::format("--points {}: expected at most 10000000", o.points));
  if (o.compare && !o.from.empty()) throw_usage("--compare sweeps the stroke; it does not take --from");
  const std::optional<double>& delta = o.request.kingpin_angle_deg;
  if (delta && !(*delta >= 0 && *delta < 30))
    throw_usage(fmt::format("--kingpin-angle-deg {}: expected 0 <= delta < 30", *delta));
}

}  // namespace

int axle_kin(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
             std::ostream& /*err*/) {
  CLI::App app(description, "axle-kin");
  Options o;
  add_options(app, o);
  if (!parse_command_line(app, args, out)) return 0;
  check_options(o);
  o.request.multibody = o.solver == "multibody";
  AxleKinRun run(o.request);
  OutputSink sink(o.output, out);
  if (o.compare)
    run.write_comparison(o.points, sink);
  else if (o.from.empty())
    run.write_sweep(o.points, sink);
  else
    run.write_filter(in, "<stdin>", o.from, sink);
  sink.commit();
  return 0;
}

}  // namespace dutycycle::apps
