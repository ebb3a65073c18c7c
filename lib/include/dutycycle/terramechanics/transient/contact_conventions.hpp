#pragma once
// The transient preset's comparison conventions (model.md §14): `paper`, the default, is §5–6's
// and §10's contact; `scm` switches the three choices in which Project Chrono's SCM terrain
// differs (the shear limit c + σ tan φ alone, a vertical normal stress with its moment about the
// axle, k_c divided by the loaded patch's effective width; no minimal imprint, no bulldozing), so
// that a comparison with SCM compares like with like. For validation only.
#include <optional>
#include <string_view>

namespace dutycycle {

enum class ContactConventions { paper, scm };

/// "paper" or "scm".
constexpr std::string_view conventions_name(ContactConventions c) {
  return c == ContactConventions::scm ? "scm" : "paper";
}

/// The conventions named `name`; nullopt for any other text.
constexpr std::optional<ContactConventions> parse_conventions(std::string_view name) {
  if (name == "paper") return ContactConventions::paper;
  if (name == "scm") return ContactConventions::scm;
  return std::nullopt;
}

}  // namespace dutycycle
