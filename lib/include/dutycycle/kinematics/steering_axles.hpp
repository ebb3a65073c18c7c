#pragma once
// The library of axles (model.md §13): the SteeringAxle and the multibody model for a tractor's
// steering_linkage.type.
#include <memory>
#include <string>

#include "dutycycle/kinematics/steering_axle.hpp"
#include "dutycycle/model/bench.hpp"
#include "dutycycle/model/tractor.hpp"

namespace dutycycle {

/// The closed form of the tractor's axle: the through-rod axle with the bench's steering
/// cylinder (model.md §3), or a trapezoid axle with the tractor's own cylinders (§13). A
/// single-cylinder axle on a bench whose steering cylinder is differential must have that
/// cylinder (the bench tests this steering system). Error(data) names `where` and the key.
std::unique_ptr<SteeringAxle> make_steering_axle(const Tractor& tractor, const Bench& bench,
                                                 const std::string& where);

}  // namespace dutycycle
