#pragma once
// An RtStepState as bytes (an FMU's serialised state, FMI 2.0 §2.1.8, FMI 3.0 §3.2.4): every
// field in a fixed order, in the machine's own byte order (a state is restored by the same
// build of the unit on the same kind of machine, as the FMI standards require of it).
#include <cstddef>
#include <vector>

#include "dutycycle/rt/rt_step.hpp"

namespace dutycycle {

/// The bytes of `state`, behind a header naming the format and the sizes.
std::vector<unsigned char> rt_state_bytes(const RtStepState& state);

/// Reads bytes written by rt_state_bytes into `into`, which must hold a state of the same step
/// (same preset and grids, e.g. one RtStep::save wrote): Error(data) naming what differs
/// otherwise, `into` unchanged.
void rt_state_from_bytes(const unsigned char* bytes, std::size_t size, RtStepState& into);

}  // namespace dutycycle
