#include "dutycycle/tables/veristand_profile.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/number_format.hpp"
#include "dutycycle/io/csv_reader.hpp"

namespace dutycycle {
namespace {

/// The unit of the table's index as the Position column names it.
const char* position_unit(TableIndex index) { return index == TableIndex::rod_position ? "mm" : "deg"; }

const char* load_unit(ProfileLoad load) { return load == ProfileLoad::set_point ? "bar" : "N"; }

/// Linear interpolation in the bands (u increasing); the caller checked the range.
double band_at(const std::vector<double>& u, const std::vector<double>& v, double x) {
  std::size_t k = 1;
  while (k + 1 < u.size() && u[k] < x) ++k;
  const double w = (x - u[k - 1]) / (u[k] - u[k - 1]);
  return v[k - 1] + w * (v[k] - v[k - 1]);
}

}  // namespace

ProfileLoad profile_load_from_name(const std::string& name) {
  if (name == "set-point") return ProfileLoad::set_point;
  if (name == "force") return ProfileLoad::force;
  throw_usage(fmt::format("--load {}: expected set-point or force", name));
}

ForceBands read_force_bands(std::istream& in, const std::string& source) {
  CsvReader csv(in, source);
  csv.read_header();
  const char* names[] = {"u_mm", "pos_p5_N", "pos_p95_N", "neg_p5_N", "neg_p95_N"};
  int columns[5];
  for (int c = 0; c < 5; ++c) {
    columns[c] = csv.column(names[c]);
    if (columns[c] < 0)
      throw_data(
          fmt::format("{}: no column {} (expected share/montecarlo's bands: u_mm, pos_p5_N, pos_p95_N, "
                      "neg_p5_N, neg_p95_N)",
                      source, names[c]));
  }
  ForceBands b;
  std::vector<std::string> fields;
  while (csv.next(fields)) {
    double v[5];
    for (int c = 0; c < 5; ++c) v[c] = csv.number(fields, static_cast<std::size_t>(columns[c]));
    if (!b.u_mm.empty() && !(v[0] > b.u_mm.back()))
      throw_data(
          fmt::format("{}: u_mm {} does not increase (previous {})", csv.where(), v[0], b.u_mm.back()));
    if (v[1] > v[2] || v[3] > v[4])
      throw_data(fmt::format("{}: a p5 above its p95 (pos {} > {} or neg {} > {})", csv.where(), v[1], v[2],
                             v[3], v[4]));
    b.u_mm.push_back(v[0]);
    b.pos_p5_N.push_back(v[1]);
    b.pos_p95_N.push_back(v[2]);
    b.neg_p5_N.push_back(v[3]);
    b.neg_p95_N.push_back(v[4]);
  }
  if (b.u_mm.size() < 2) throw_data(fmt::format("{}: fewer than two band points", source));
  return b;
}

std::string veristand_profile_bytes(const LookupTable& t, ProfileLoad load, const ForceBands* bands) {
  if (bands && load != ProfileLoad::force)
    throw_usage("--limits: the bands are forces; give --load force for a profile with limits");
  if (bands && t.index != TableIndex::rod_position)
    throw_usage("--limits: the bands are along the rod (u_mm); give --index u");
  if (bands && (t.x.front() < bands->u_mm.front() - 1e-9 || t.x.back() > bands->u_mm.back() + 1e-9))
    throw_data(fmt::format("--limits: the table spans u = {} .. {} mm, the bands only {} .. {} mm",
                           t.x.front(), t.x.back(), bands->u_mm.front(), bands->u_mm.back()));
  const char* pu = position_unit(t.index);
  const char* lu = load_unit(load);
  std::string out = fmt::format("Profile Name,Position ({}),Load ({})", pu, lu);
  if (bands) out += fmt::format(",Lower Limit ({}),Upper Limit ({})", lu, lu);
  out += "\n";
  const int position_decimals = column_decimals(index_column_name(t.index));
  const int load_decimals = column_decimals(load == ProfileLoad::set_point ? "p_A_bar" : "force_pos_N");
  for (const bool a : {true, false}) {
    const std::vector<double>& values =
        load == ProfileLoad::set_point ? (a ? t.p_A_bar : t.p_B_bar) : (a ? t.force_pos_N : t.force_neg_N);
    for (std::size_t k = 0; k < t.x.size(); ++k) {
      out += a ? profile_name_A : profile_name_B;
      out += ',';
      append_fixed(out, t.x[k], position_decimals);
      out += ',';
      append_fixed(out, values[k], load_decimals);
      if (bands) {
        const double x = std::min(std::max(t.x[k], bands->u_mm.front()), bands->u_mm.back());
        out += ',';
        append_fixed(out, band_at(bands->u_mm, a ? bands->pos_p5_N : bands->neg_p5_N, x), load_decimals);
        out += ',';
        append_fixed(out, band_at(bands->u_mm, a ? bands->pos_p95_N : bands->neg_p95_N, x), load_decimals);
      }
      out += '\n';
    }
  }
  return out;
}

bool is_veristand_profile(const std::string& bytes) { return bytes.compare(0, 13, "Profile Name,") == 0; }

std::string check_veristand_profile(const std::string& path, const std::string& bytes) {
  std::istringstream in(bytes);
  CsvReader csv(in, path);
  const std::vector<std::string>& header = csv.read_header();
  const auto unit_of = [&](std::size_t c, const std::string& label) -> std::string {
    const std::string& h = header[c];
    if (h.size() < label.size() + 3 || h.compare(0, label.size() + 2, label + " (") != 0 || h.back() != ')')
      throw_data(fmt::format("{}:1: column {} is \"{}\", expected \"{} (<unit>)\"", path, c + 1, h, label));
    return h.substr(label.size() + 2, h.size() - label.size() - 3);
  };
  if (header.size() != 3 && header.size() != 5)
    throw_data(
        fmt::format("{}:1: {} columns, expected 3 (Profile Name, Position, Load) or 5 (with Lower Limit, "
                    "Upper Limit)",
                    path, header.size()));
  if (header[0] != "Profile Name")
    throw_data(fmt::format("{}:1: the first column is not Profile Name", path));
  const std::string pu = unit_of(1, "Position"), lu = unit_of(2, "Load");
  if (pu != "mm" && pu != "deg")
    throw_data(fmt::format("{}:1: position unit \"{}\", expected mm or deg", path, pu));
  if (lu != "bar" && lu != "N")
    throw_data(fmt::format("{}:1: load unit \"{}\", expected bar or N", path, lu));
  const bool limits = header.size() == 5;
  if (limits && (unit_of(3, "Lower Limit") != lu || unit_of(4, "Upper Limit") != lu))
    throw_data(fmt::format("{}:1: the limits' unit is not the load's ({})", path, lu));
  struct Profile {
    std::string name;
    std::vector<double> x;
  };
  std::vector<Profile> profiles;
  std::vector<std::string> fields;
  std::size_t rows = 0;
  while (csv.next(fields)) {
    ++rows;
    const std::string& name = fields[0];
    if (name != profile_name_A && name != profile_name_B)
      throw_data(fmt::format("{}: profile \"{}\", expected \"{}\" or \"{}\"", csv.where(), name,
                             profile_name_A, profile_name_B));
    if (profiles.empty() || profiles.back().name != name) {
      for (const Profile& p : profiles)
        if (p.name == name)
          throw_data(
              fmt::format("{}: profile \"{}\" resumes after another: a profile's points must be together",
                          csv.where(), name));
      profiles.push_back({name, {}});
    }
    const double x = csv.number(fields, 1), load = csv.number(fields, 2);
    std::vector<double>& xs = profiles.back().x;
    if (!xs.empty() && !(x > xs.back()))
      throw_data(fmt::format("{}: position {} does not increase (previous {})", csv.where(), x, xs.back()));
    xs.push_back(x);
    if (load < 0) throw_data(fmt::format("{}: load {} {}: expected >= 0", csv.where(), load, lu));
    if (limits) {
      const double lower = csv.number(fields, 3), upper = csv.number(fields, 4);
      if (lower > upper)
        throw_data(fmt::format("{}: lower limit {} above the upper limit {}", csv.where(), lower, upper));
    }
  }
  if (profiles.size() != 2)
    throw_data(fmt::format("{}: {} profile(s), expected two: \"{}\" and \"{}\"", path, profiles.size(),
                           profile_name_A, profile_name_B));
  for (const Profile& p : profiles) {
    if (p.x.size() < 2) throw_data(fmt::format("{}: profile \"{}\" has fewer than two points", path, p.name));
    // Positions are printed to 1e-6: an even grid within that rounding.
    const double dx = (p.x.back() - p.x.front()) / static_cast<double>(p.x.size() - 1);
    for (std::size_t k = 0; k < p.x.size(); ++k)
      if (std::abs(p.x[k] - (p.x.front() + dx * static_cast<double>(k))) > 1.1e-6 + 1e-12 * std::abs(p.x[k]))
        throw_data(fmt::format("{}: profile \"{}\": position {} is off the even grid (step {:.6f})", path,
                               p.name, p.x[k], dx));
  }
  return fmt::format("{}: VeriStand profile table ok: 2 profiles x {} points, position in {}, load in {}{}",
                     path, profiles[0].x.size(), pu, lu, limits ? ", with limits" : "");
}

}  // namespace dutycycle
