#pragma once
// Bulldozing at the tread's depth (model.md §14, §6/§10's side faces): each side face of a tread
// s deep pushes the soil it moves into down to the tread's depth z_t(x) = s − (r − √(r² − x²))
// (tread_depth.hpp), replacing §10's blended depth. Per column of the shear grid the moment
// ∫x R_b(z_t) dx = D1·[c·∫x z_t dx + D2·ρ_a/2·∫x z_t² dx] in closed form; the direction of each
// column's face is regularised as in §10 by the caller.
#include <vector>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/terramechanics/bulldozing.hpp"

namespace dutycycle {

struct TreadBulldozing {
  HegedusCoefficients hegedus;
  double cohesion_Pa = 0.0, unit_weight_N_per_m3 = 0.0, radius_m = 0.0;
};

TreadBulldozing make_tread_bulldozing(const Soil& soil, double radius_m);

/// ∫x R_b(z_t(x)) dx over each column [x_faces[i], x_faces[i + 1]] for a tread s deep (N·m per
/// side face), into `columns` (x_faces.size() − 1 values).
void tread_bulldozing_columns(const TreadBulldozing& b, double sinkage_m, const std::vector<double>& x_faces,
                              std::vector<double>& columns);

}  // namespace dutycycle
