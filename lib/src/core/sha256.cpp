#include "dutycycle/core/sha256.hpp"

// Nettle's SHA-256 (nettle-dev). Not OpenSSL: linking libcrypto alone (4.7 MB, its relocations
// and initialisers) cost every tool 3–5 ms of start-up even with OpenSSL's low-level
// SHA256_Init/Update/Final, which skip the provider fetch of EVP_sha256 (issue "Performance at
// the limit"; measurements in the README's performance notes). libnettle is 0.3 MB.
#include <nettle/sha2.h>

#include <cstdint>

namespace dutycycle {
namespace {

std::string to_hex(const std::uint8_t (&digest)[SHA256_DIGEST_SIZE]) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string text;
  text.reserve(2 * SHA256_DIGEST_SIZE);
  for (const std::uint8_t byte : digest) {
    text.push_back(hex[byte >> 4]);
    text.push_back(hex[byte & 0x0f]);
  }
  return text;
}

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  sha256_ctx context;
  sha256_init(&context);
  sha256_update(&context, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  std::uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&context, SHA256_DIGEST_SIZE, digest);
  return to_hex(digest);
}

class HashingInput::Buffer : public std::streambuf {
 public:
  explicit Buffer(std::streambuf* source) : source_(source) { sha256_init(&context_); }
  /// The digest of a copy (sha256_digest resets its context): the input may go on being read.
  std::string hex() {
    sha256_ctx copy = context_;
    std::uint8_t digest[SHA256_DIGEST_SIZE];
    sha256_digest(&copy, SHA256_DIGEST_SIZE, digest);
    return to_hex(digest);
  }

 protected:
  int_type underflow() override {
    const std::streamsize n = source_->sgetn(chunk_.data(), static_cast<std::streamsize>(chunk_.size()));
    if (n <= 0) return traits_type::eof();
    sha256_update(&context_, static_cast<std::size_t>(n),
                  reinterpret_cast<const std::uint8_t*>(chunk_.data()));
    setg(chunk_.data(), chunk_.data(), chunk_.data() + n);
    return traits_type::to_int_type(chunk_[0]);
  }

 private:
  std::streambuf* source_;
  sha256_ctx context_;
  std::array<char, 1 << 16> chunk_{};
};

HashingInput::HashingInput(std::istream& source)
    : buffer_(std::make_unique<Buffer>(source.rdbuf())), stream_(buffer_.get()) {}
HashingInput::~HashingInput() = default;
std::string HashingInput::hex() { return buffer_->hex(); }

}  // namespace dutycycle
