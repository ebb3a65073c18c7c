#pragma once
// The status bits of one co-simulation step (model.md §12), shared by the C library
// (dutycycle_rt.h) and the UDP server's reply datagram.
#include <cstdint>

namespace dutycycle::rt_status {

/// Not integrated: a stale, duplicate or out-of-order sample (non-increasing time, or a
/// sequence number not above the last integrated one), or an input error. The outputs are
/// those of the last integrated sample (0 for an input error).
inline constexpr std::uint32_t not_integrated = 0x1;
/// The server's watchdog found no input for its period: fail-safe, both set-points 0 bar.
inline constexpr std::uint32_t watchdog_fail_safe = 0x2;
/// The demanded rod position was beyond an end stop: the rod rests on it (model.md §3).
inline constexpr std::uint32_t end_stop_clamp = 0x4;
/// The model asked the passive load generator to assist: set-point 0 (model.md §7).
inline constexpr std::uint32_t passive_limited = 0x8;
/// The set-point was clamped to the bench's pressure limit (model.md §7).
inline constexpr std::uint32_t bench_limited = 0x10;
/// Valve B is active (the rod moves toward −u); clear: valve A, or none at rest.
inline constexpr std::uint32_t valve_B_active = 0x20;
/// The input was not a number or out of range (model.md §12): every output is 0 (fail-safe).
inline constexpr std::uint32_t input_error = 0x40;
/// Server only: the request waited in the queue longer than --max-queue-ms (a stalled server):
/// not integrated, every output 0 (fail-safe), whatever it asked.
inline constexpr std::uint32_t late = 0x80;

}  // namespace dutycycle::rt_status
