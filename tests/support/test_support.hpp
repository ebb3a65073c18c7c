#pragma once
// What the unit test files share: the source tree's location, angle constants, a bit-exact
// comparison, a central difference and a file reader. One definition here, so that the test
// files can also be compiled together (CMAKE_UNITY_BUILD) without their helpers colliding.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

namespace dutycycle::test {

/// The source tree (catalogs, bench, schemas), set by tests/CMakeLists.txt.
inline const std::string data_dir = DUTYCYCLE_TEST_DATA_DIR;

inline constexpr double pi = std::numbers::pi;
/// One degree in radians, typed here rather than taken from the library's units.hpp.
inline constexpr double deg = pi / 180.0;

/// The same IEEE-754 bits (unlike ==, tells +0 from −0 and holds NaN equal to itself).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Central difference with step h: error ~ h²·f'''/6 from truncation, ~ ε·|f|/h from round-off;
/// each caller chooses h for its function's scale.
template <class F>
double central_difference(F&& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2 * h);
}

/// A whole file as a string (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

}  // namespace dutycycle::test
