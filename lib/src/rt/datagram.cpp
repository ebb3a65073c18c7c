#include "dutycycle/rt/datagram.hpp"

#include <bit>
#include <cmath>

namespace dutycycle {
namespace {

constexpr std::uint32_t byte_swapped_magic = 0x54524344;  // "TRCD": DCRT read little-endian

// Big-endian by shifts, whatever the host's byte order.
template <typename T>
T read_be(const std::uint8_t* p) {
  T value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) value = static_cast<T>((value << 8) | p[i]);
  return value;
}

template <typename T>
void write_be(std::uint8_t* p, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    p[i] = static_cast<std::uint8_t>(value >> (8 * (sizeof(T) - 1 - i)));
}

double read_f64(const std::uint8_t* p) { return std::bit_cast<double>(read_be<std::uint64_t>(p)); }
void write_f64(std::uint8_t* p, double value) { write_be(p, std::bit_cast<std::uint64_t>(value)); }

void write_header(std::uint8_t* p, std::uint16_t word, std::uint32_t sequence) {
  write_be(p, datagram_magic);
  write_be(p + 4, datagram_layout_version);
  write_be(p + 6, word);
  write_be(p + 8, sequence);
  write_be(p + 12, std::uint32_t{0});
}

}  // namespace

const char* to_string(RequestCheck check) {
  switch (check) {
    case RequestCheck::ok: return "ok";
    case RequestCheck::wrong_size: return "wrong_size";
    case RequestCheck::wrong_magic: return "wrong_magic";
    case RequestCheck::byte_swapped: return "byte_swapped";
    case RequestCheck::wrong_version: return "wrong_version";
    case RequestCheck::unknown_flags: return "unknown_flags";
    case RequestCheck::reserved_not_zero: return "reserved_not_zero";
    case RequestCheck::not_finite: return "not_finite";
  }
  return "unknown";
}

RequestCheck decode_request(std::span<const std::uint8_t> bytes, RequestDatagram& r) {
  if (bytes.size() != request_datagram_size) return RequestCheck::wrong_size;
  const std::uint8_t* p = bytes.data();
  const std::uint32_t magic = read_be<std::uint32_t>(p);
  if (magic != datagram_magic)
    return magic == byte_swapped_magic ? RequestCheck::byte_swapped : RequestCheck::wrong_magic;
  r.version = read_be<std::uint16_t>(p + 4);
  if (r.version != datagram_layout_version) return RequestCheck::wrong_version;
  r.flags = read_be<std::uint16_t>(p + 6);
  r.sequence = read_be<std::uint32_t>(p + 8);
  r.reserved = read_be<std::uint32_t>(p + 12);
  r.t_s = read_f64(p + 16);
  r.input = read_f64(p + 24);
  r.v_m_per_s = read_f64(p + 32);
  if ((r.flags & ~request_flag_rod_position) != 0) return RequestCheck::unknown_flags;
  if (r.reserved != 0) return RequestCheck::reserved_not_zero;
  if (!std::isfinite(r.t_s) || !std::isfinite(r.input) || !std::isfinite(r.v_m_per_s))
    return RequestCheck::not_finite;
  return RequestCheck::ok;
}

void encode_request(const RequestDatagram& r, std::span<std::uint8_t, request_datagram_size> out) {
  std::uint8_t* p = out.data();
  write_header(p, r.flags, r.sequence);
  write_be(p + 4, r.version);
  write_be(p + 12, r.reserved);
  write_f64(p + 16, r.t_s);
  write_f64(p + 24, r.input);
  write_f64(p + 32, r.v_m_per_s);
}

void encode_reply(const ReplyDatagram& r, std::span<std::uint8_t, reply_datagram_size> out) {
  std::uint8_t* p = out.data();
  write_header(p, r.status, r.sequence);
  write_f64(p + 16, r.force_N);
  write_f64(p + 24, r.p_A_bar);
  write_f64(p + 32, r.p_B_bar);
  write_f64(p + 40, r.u_m);
  write_f64(p + 48, r.compute_us);
}

bool decode_reply(std::span<const std::uint8_t> bytes, ReplyDatagram& r) {
  if (bytes.size() != reply_datagram_size) return false;
  const std::uint8_t* p = bytes.data();
  if (read_be<std::uint32_t>(p) != datagram_magic || read_be<std::uint16_t>(p + 4) != datagram_layout_version)
    return false;
  r.status = read_be<std::uint16_t>(p + 6);
  r.sequence = read_be<std::uint32_t>(p + 8);
  r.force_N = read_f64(p + 16);
  r.p_A_bar = read_f64(p + 24);
  r.p_B_bar = read_f64(p + 32);
  r.u_m = read_f64(p + 40);
  r.compute_us = read_f64(p + 48);
  return true;
}

}  // namespace dutycycle
