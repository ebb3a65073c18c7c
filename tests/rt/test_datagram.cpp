// The co-simulation datagrams (model.md §12) against bytes written out by hand from the layout:
// big-endian fields at fixed offsets, no padding; every rejection reason.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "dutycycle/rt/datagram.hpp"

using namespace dutycycle;

namespace {
// A request: magic "DCRT", version 1, flags 1 (rod), sequence 0x01020304, reserved 0,
// t_s = 1.5 (0x3FF8000000000000), input = -0.095 (0xBFB851EB851EB852), v = 2.0 (0x4000...).
const std::array<std::uint8_t, 40> request_bytes = {
    0x44, 0x43, 0x52, 0x54, 0x00, 0x01, 0x00, 0x01, 0x01, 0x02, 0x03, 0x04, 0x00, 0x00,
    0x00, 0x00, 0x3F, 0xF8, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xBF, 0xB8, 0x51, 0xEB,
    0x85, 0x1E, 0xB8, 0x52, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
}  // namespace

TEST_CASE("datagram: a request decodes field by field from big-endian bytes", "[rt]") {
  RequestDatagram r;
  REQUIRE(decode_request(request_bytes, r) == RequestCheck::ok);
  CHECK(r.version == 1);
  CHECK(r.flags == request_flag_rod_position);
  CHECK(r.sequence == 0x01020304u);
  CHECK(r.t_s == 1.5);
  CHECK(r.input == -0.095);
  CHECK(r.v_m_per_s == 2.0);
  std::array<std::uint8_t, 40> again{};
  encode_request(r, again);
  CHECK(again == request_bytes);
}

TEST_CASE("datagram: a reply encodes to the documented offsets", "[rt]") {
  ReplyDatagram reply;
  reply.status = 0x0025;  // end stop + valve B + not integrated
  reply.sequence = 0xA0B0C0D0u;
  reply.force_N = -1.0;     // 0xBFF0000000000000
  reply.p_A_bar = 0.0;      // all zero
  reply.p_B_bar = 32.5;     // 0x4040400000000000
  reply.u_m = 0.095;        // 0x3FB851EB851EB852
  reply.compute_us = 0.25;  // 0x3FD0000000000000
  std::array<std::uint8_t, 56> bytes{};
  encode_reply(reply, bytes);
  const std::array<std::uint8_t, 56> expected = {
      0x44, 0x43, 0x52, 0x54, 0x00, 0x01, 0x00, 0x25, 0xA0, 0xB0, 0xC0, 0xD0, 0x00, 0x00,
      0x00, 0x00, 0xBF, 0xF0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x40, 0x40, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x3F, 0xB8,
      0x51, 0xEB, 0x85, 0x1E, 0xB8, 0x52, 0x3F, 0xD0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
  CHECK(bytes == expected);
  ReplyDatagram back;
  REQUIRE(decode_reply(bytes, back));
  CHECK(back.status == reply.status);
  CHECK(back.sequence == reply.sequence);
  CHECK(back.p_B_bar == 32.5);
  CHECK(back.u_m == 0.095);
}

TEST_CASE("datagram: every malformed request is told apart, only readable headers are answered", "[rt]") {
  RequestDatagram r;
  const auto check = [&](std::vector<std::uint8_t> bytes) { return decode_request(bytes, r); };
  const std::vector<std::uint8_t> good(request_bytes.begin(), request_bytes.end());
  CHECK(check({}) == RequestCheck::wrong_size);
  CHECK(check(std::vector<std::uint8_t>(good.begin(), good.end() - 1)) == RequestCheck::wrong_size);
  auto longer = good;
  longer.push_back(0);
  CHECK(check(longer) == RequestCheck::wrong_size);
  auto magic = good;
  magic[3] = 'X';
  CHECK(check(magic) == RequestCheck::wrong_magic);
  auto swapped = good;  // a sender that wrote the magic little-endian
  std::swap(swapped[0], swapped[3]);
  std::swap(swapped[1], swapped[2]);
  CHECK(check(swapped) == RequestCheck::byte_swapped);
  auto version = good;
  version[5] = 2;
  CHECK(check(version) == RequestCheck::wrong_version);
  auto little_version = good;  // version 1 written little-endian reads as 256
  little_version[4] = 1;
  little_version[5] = 0;
  CHECK(check(little_version) == RequestCheck::wrong_version);
  auto flags = good;
  flags[6] = 0x80;
  CHECK(check(flags) == RequestCheck::unknown_flags);
  auto reserved = good;
  reserved[15] = 1;
  CHECK(check(reserved) == RequestCheck::reserved_not_zero);
  for (const std::size_t offset : {16u, 24u, 32u}) {
    for (const std::uint64_t bits : {0x7FF8000000000000ull, 0x7FF0000000000000ull, 0xFFF0000000000000ull}) {
      auto not_finite = good;
      for (int i = 0; i < 8; ++i) not_finite[offset + i] = static_cast<std::uint8_t>(bits >> (56 - 8 * i));
      CHECK(check(not_finite) == RequestCheck::not_finite);
      CHECK(r.sequence == 0x01020304u);  // the header was read: the reply can echo it
    }
  }
  CHECK(answered(RequestCheck::ok));
  CHECK(answered(RequestCheck::not_finite));
  CHECK(answered(RequestCheck::unknown_flags));
  CHECK(answered(RequestCheck::reserved_not_zero));
  CHECK_FALSE(answered(RequestCheck::wrong_size));
  CHECK_FALSE(answered(RequestCheck::wrong_magic));
  CHECK_FALSE(answered(RequestCheck::byte_swapped));
  CHECK_FALSE(answered(RequestCheck::wrong_version));
  ReplyDatagram reply;
  CHECK_FALSE(decode_reply(std::vector<std::uint8_t>(55, 0), reply));
}

TEST_CASE("datagram: sequence numbers compare in serial-number arithmetic (RFC 1982, 32 bits)", "[rt]") {
  // Against the RFC's definition written out with 64-bit integers: i1 > i2 iff
  // (i1 < i2 and i2 - i1 > 2^31) or (i1 > i2 and i1 - i2 < 2^31).
  const auto rfc = [](std::uint64_t i1, std::uint64_t i2) {
    const std::uint64_t half = 1ull << 31;
    return (i1 < i2 && i2 - i1 > half) || (i1 > i2 && i1 - i2 < half);
  };
  const std::uint32_t samples[] = {0u,          1u,          2u,          0x7FFFFFFEu,
                                   0x7FFFFFFFu, 0x80000000u, 0x80000001u, 0xFFFFFFFEu,
                                   0xFFFFFFFFu, 12345u,      0xDEADBEEFu};
  for (const std::uint32_t a : samples)
    for (const std::uint32_t b : samples) {
      INFO(a << " after " << b);
      // Exactly 2^31 apart is undefined in the RFC: neither is after the other here.
      const bool undefined = (a > b ? a - b : b - a) == 0x80000000u;
      CHECK(serial_after(a, b) == (!undefined && rfc(a, b)));
    }
  CHECK(serial_after(0u, 0xFFFFFFFFu));        // the wrap: 0 follows 0xFFFFFFFF
  CHECK_FALSE(serial_after(0xFFFFFFFFu, 0u));  // and 0xFFFFFFFF is then old
  CHECK(serial_after(0x7FFFFFFFu, 0u));        // 2^31 - 1 ahead is newer
  CHECK_FALSE(serial_after(0x80000000u, 0u));  // 2^31 ahead: undefined, not newer
}
