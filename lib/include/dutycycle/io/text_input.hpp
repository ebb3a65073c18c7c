#pragma once
// Reading whole (small) input files with errors that name the file.
#include <cstddef>
#include <istream>
#include <string>

namespace dutycycle {

/// The most a catalog or option file (soil, tractor, bench, valve calibration, soil-sinkage's
/// document) may hold: the largest catalog is a few kB, so 16 MiB only stops a wrong file.
inline constexpr std::size_t max_document_bytes = std::size_t{16} << 20;

/// Reads a whole file of at most `limit` bytes: a regular file (its size checked before a byte
/// is read) or a pipe that ends (read up to the limit). Throws Error(no_input) naming the file
/// for a missing file, a directory, a device (/dev/zero never ends: refused at once), a file
/// over the limit (the message states it), or a read failure. Streams (CSV) are never read
/// this way.
std::string read_file_bytes(const std::string& path, std::size_t limit = max_document_bytes);

/// Reads `in` (named `source`) to its end, at most `limit` bytes; Error(no_input) beyond, naming
/// `what` the limit is for.
std::string read_stream_bytes(std::istream& in, const std::string& source,
                              std::size_t limit = max_document_bytes,
                              const char* what = "a catalog or option file (is it the right file?)");

/// Whether `path` names the file standard input reads (/dev/stdin, /proc/self/fd/0, or the
/// same file or pipe by device and inode): a catalog there would swallow a log on stdin.
bool is_standard_input(const std::string& path);

/// "16 MiB" for a limit in whole MiB, else "N bytes": the limits as messages state them.
std::string byte_limit_text(std::size_t limit);

}  // namespace dutycycle
