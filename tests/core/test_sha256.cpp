// SHA-256 (core/sha256.hpp) against the FIPS 180-4 example vectors (NIST's "SHA256.pdf" and the
// one-million-'a' message), whole and streamed through HashingInput in uneven pieces.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "dutycycle/core/sha256.hpp"

TEST_CASE("sha256_hex: the FIPS 180-4 example messages", "[sha256]") {
  CHECK(dutycycle::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(dutycycle::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(dutycycle::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(dutycycle::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // 55, 56, 63, 64 and 65 bytes: the padding's boundary cases, against the whole-message path.
  for (const std::size_t n : {55u, 56u, 63u, 64u, 65u, 119u, 120u}) {
    CAPTURE(n);
    std::istringstream in(std::string(n, 'x'));
    dutycycle::HashingInput hashing(in);
    std::string read((std::istreambuf_iterator<char>(hashing.stream())), {});
    CHECK(read.size() == n);
    CHECK(hashing.hex() == dutycycle::sha256_hex(std::string(n, 'x')));
  }
}

TEST_CASE("HashingInput: the hash of what was read so far, streamed in pieces", "[sha256]") {
  std::istringstream in(std::string(1000000, 'a'));
  dutycycle::HashingInput hashing(in);
  std::string line(123457, '\0');
  hashing.stream().read(line.data(), static_cast<std::streamsize>(line.size()));
  // The buffer reads ahead in 64 KiB chunks: hex() covers what it pulled from the source.
  hashing.stream().ignore(1 << 30);
  CHECK(hashing.hex() == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}
