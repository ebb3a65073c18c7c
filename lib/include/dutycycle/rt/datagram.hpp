#pragma once
// The co-simulation datagrams (model.md §12): fixed layouts of scalars in network byte order
// (big-endian, LabVIEW's Flatten To String default), no padding, no size prefix.
//
// request, 40 bytes              reply, 56 bytes
//   0 u32 magic 0x44435254 "DCRT"  0 u32 magic
//   4 u16 layout version 1         4 u16 layout version 1
//   6 u16 flags (bit 0: rod)       6 u16 status (rt_status bits)
//   8 u32 sequence                 8 u32 sequence (echoed)
//  12 u32 reserved, 0             12 u32 reserved, 0
//  16 f64 t_s                     16 f64 force_N
//  24 f64 input (deg or m)        24 f64 p_A_bar
//  32 f64 v_m_per_s               32 f64 p_B_bar
//                                 40 f64 u_m
//                                 48 f64 compute_us
#include <cstddef>
#include <cstdint>
#include <span>

namespace dutycycle {

inline constexpr std::uint32_t datagram_magic = 0x44435254;  // "DCRT"
inline constexpr std::uint16_t datagram_layout_version = 1;
inline constexpr std::size_t request_datagram_size = 40;
inline constexpr std::size_t reply_datagram_size = 56;
/// Request flag bit 0: the input is the rod position in m (else the steering-wheel angle in deg).
inline constexpr std::uint16_t request_flag_rod_position = 0x1;

struct RequestDatagram {
  std::uint16_t version = datagram_layout_version;
  std::uint16_t flags = 0;
  std::uint32_t sequence = 0;
  std::uint32_t reserved = 0;
  double t_s = 0.0;
  double input = 0.0;
  double v_m_per_s = 0.0;
};

struct ReplyDatagram {
  std::uint16_t status = 0;
  std::uint32_t sequence = 0;
  double force_N = 0.0;
  double p_A_bar = 0.0;
  double p_B_bar = 0.0;
  double u_m = 0.0;
  double compute_us = 0.0;
};

/// What a received datagram is. The first four are dropped unanswered (the header cannot be
/// trusted: another protocol, a stray packet, a sender in the wrong byte order); the last three
/// have a readable header and are answered with rt_status::input_error.
enum class RequestCheck {
  ok,
  wrong_size,
  wrong_magic,
  byte_swapped,  ///< the magic in little-endian order: a sender that does not flatten big-endian
  wrong_version,
  unknown_flags,      ///< flag bits other than bit 0
  reserved_not_zero,  ///< the reserved word is not 0
  not_finite,         ///< t_s, input or v_m_per_s is NaN or infinite
};
const char* to_string(RequestCheck check);
/// Whether a datagram with this check gets a reply.
constexpr bool answered(RequestCheck check) {
  return check == RequestCheck::ok || check == RequestCheck::unknown_flags ||
         check == RequestCheck::reserved_not_zero || check == RequestCheck::not_finite;
}

/// Whether sequence number `a` comes after `b` in serial-number arithmetic (RFC 1982, 32 bits):
/// after 0xFFFFFFFF comes 0, and a number up to 2^31 - 1 ahead is newer. Exactly 2^31 apart is
/// undefined in the RFC; here it is not newer.
constexpr bool serial_after(std::uint32_t a, std::uint32_t b) {
  return a != b && static_cast<std::uint32_t>(a - b) < 0x80000000u;
}

/// Decodes `bytes`; `request` is filled as far as the header is readable (every field for an
/// answered check). No allocation, no exception.
RequestCheck decode_request(std::span<const std::uint8_t> bytes, RequestDatagram& request);
void encode_request(const RequestDatagram& request, std::span<std::uint8_t, request_datagram_size> out);

void encode_reply(const ReplyDatagram& reply, std::span<std::uint8_t, reply_datagram_size> out);
/// Decodes a reply (a client's side); false unless the size, magic and version are right.
bool decode_reply(std::span<const std::uint8_t> bytes, ReplyDatagram& reply);

}  // namespace dutycycle
