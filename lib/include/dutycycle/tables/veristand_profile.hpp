#pragma once
// The table as NI VeriStand's Profile Interpolation custom device reads it
// (NIVeriStandAdd-Ons/Profile-Interpolation-Custom-Device, its example tables): a CSV of
//   Profile Name,Position (<unit>),Load (<unit>)[,Lower Limit (<unit>),Upper Limit (<unit>)]
// one row per point, the points of a profile together and in increasing position. The table
// gives one profile per direction of motion, named for its valve; the limit columns (the
// device's limit-checking mode) hold the Monte Carlo p5/p95 force band (share/montecarlo).
#include <istream>
#include <string>
#include <vector>

#include "dutycycle/tables/lookup_table.hpp"

namespace dutycycle {

/// What the profiles' Load column holds.
enum class ProfileLoad {
  set_point,  ///< the active valve's set-point, bar (what the load generator is driven with; default)
  force       ///< the resisting force, N
};
ProfileLoad profile_load_from_name(const std::string& name);  ///< "set-point" or "force"

/// The p5 and p95 force bands per direction along the rod (share/montecarlo/reduce.py's bands.csv:
/// u_mm, pos_p5_N, …, neg_p95_N), increasing in u.
struct ForceBands {
  std::vector<double> u_mm, pos_p5_N, pos_p95_N, neg_p5_N, neg_p95_N;
};
/// Reads a bands file; Error(data) naming file:line for a missing column, a bad number, a u
/// that does not increase or a p5 above its p95.
ForceBands read_force_bands(std::istream& in, const std::string& source);

/// The names of the two profiles (valve A: rod toward +u; valve B: toward −u).
inline constexpr const char* profile_name_A = "Valve A (rod toward +u)";
inline constexpr const char* profile_name_B = "Valve B (rod toward -u)";

/// The profile CSV of the table. With bands (force load only, rod-position index only; each
/// table position within the bands' range), the limits are the bands interpolated linearly
/// onto the table's positions. Error(usage) for a combination that has no meaning.
std::string veristand_profile_bytes(const LookupTable& table, ProfileLoad load, const ForceBands* bands);

/// Whether a file's first line is a profile header ("Profile Name,...").
bool is_veristand_profile(const std::string& bytes);

/// Checks a profile file: the header's columns and units, the two profiles and only those,
/// each position strictly increasing and evenly spaced, every value a finite number, loads
/// (set-points, forces) >= 0, lower limit <= upper limit. Error(data) naming the line;
/// returns a one-line summary.
std::string check_veristand_profile(const std::string& path, const std::string& bytes);

}  // namespace dutycycle
