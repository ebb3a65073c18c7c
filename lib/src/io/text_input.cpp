#include "dutycycle/io/text_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {
namespace {

[[noreturn]] void too_large(const std::string& path, std::size_t limit,
                            const char* what = "a catalog or option file (is it the right file?)") {
  throw Error(ExitCode::no_input,
              fmt::format("{}: larger than {}, the most {} may hold", path, byte_limit_text(limit), what));
}

/// Closes a descriptor on every path out of read_file_bytes.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string byte_limit_text(std::size_t limit) {
  constexpr std::size_t mib = std::size_t{1} << 20;
  return limit % mib == 0 ? fmt::format("{} MiB", limit / mib) : fmt::format("{} bytes", limit);
}

std::string read_file_bytes(const std::string& path, std::size_t limit) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw Error(ExitCode::no_input, fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  if (S_ISDIR(st.st_mode))
    throw Error(ExitCode::no_input, fmt::format("{}: is a directory, expected a file", path));
  // A device (/dev/zero, /dev/urandom, a terminal) may never end: refused before it is opened.
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
    throw Error(ExitCode::no_input,
                fmt::format("{}: is a device or socket, expected a regular file or a pipe", path));
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > limit) too_large(path, limit);
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0)
    throw Error(ExitCode::no_input, fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  std::string bytes;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw Error(ExitCode::no_input, fmt::format("{}: read failed: {}", path, std::strerror(errno)));
    if (n == 0) break;
    if (bytes.size() + static_cast<std::size_t>(n) > limit)
      too_large(path, limit);  // a pipe, or a growing file
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  return bytes;
}

std::string read_stream_bytes(std::istream& in, const std::string& source, std::size_t limit,
                              const char* what) {
  std::string bytes;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    if (bytes.size() + static_cast<std::size_t>(in.gcount()) > limit) too_large(source, limit, what);
    bytes.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw Error(ExitCode::no_input, fmt::format("{}: read failed", source));
  return bytes;
}

bool is_standard_input(const std::string& path) {
  if (path == "/dev/stdin" || path == "/dev/fd/0" || path == "/proc/self/fd/0") return true;
  struct stat named {
  }, standard{};
  return ::stat(path.c_str(), &named) == 0 && ::fstat(STDIN_FILENO, &standard) == 0 &&
         named.st_dev == standard.st_dev && named.st_ino == standard.st_ino;
}

}  // namespace dutycycle
