#pragma once
// Output that is either complete or absent: a temporary file in the target's directory,
// renamed over the target only after every byte was written and flushed.
#include <csignal>
#include <string>
#include <string_view>
#include <vector>

namespace dutycycle {

/// A file written in pieces and published by commit(). Destroyed uncommitted, it leaves no
/// trace; nor does SIGTERM, SIGINT, SIGHUP or SIGQUIT while it is written (a handler unlinks
/// the temporaries in flight, then the signal ends the process as it would have). A temporary
/// that a SIGKILL left, `.NAME.tmp.XXXXXX` beside NAME, is removed by the next AtomicOutputFile
/// of the same NAME and named to the reporter (set_stale_temporary_reporter). A device or pipe
/// (/dev/full, /dev/stdout) is written directly, never replaced.
/// Errors: Error(cant_create) when the file cannot be created, Error(io_error) on a failed
/// write; in both cases no partial file remains.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  void write(std::string_view bytes);
  /// Every byte on disk (written, fsync'd, closed), not yet renamed into place; commit() does it
  /// too. Lets a pair of files be synced before the signals are held for their renames.
  void sync();
  void commit();
  /// The temporary being written ("" for a device).
  const std::string& temporary() const { return temporary_; }

 private:
  void drain();
  void forget_temporary();
  [[noreturn]] void fail(const std::string& what, int error_number);
  std::string path_;
  std::string temporary_;  ///< empty when writing a device directly
  std::string buffer_;
  int fd_ = -1;
  int slot_ = -1;  ///< the temporary's place in the signal handler's list
  bool committed_ = false;
};

/// Writes `content` to `path` through an AtomicOutputFile.
void write_file_atomically(const std::string& path, const std::string& content);

/// Whether `path` is, or would be created as, a regular file (not a device, FIFO or directory):
/// only a regular file gets a sidecar beside it.
bool is_regular_output(const std::string& path);

/// The temporaries `.NAME.tmp.XXXXXX` of `path` that an interrupted run left in its directory.
std::vector<std::string> stale_temporaries(const std::string& path);

/// Called with a message for each stale temporary an AtomicOutputFile removes (a tool prints it
/// on stderr); none by default.
void set_stale_temporary_reporter(void (*reporter)(const std::string& message));

/// Holds SIGTERM, SIGINT, SIGHUP and SIGQUIT back while it lives (delivered when it ends), so
/// that the renames of a table and its sidecar happen both or neither: only SIGKILL can split
/// them, and that leaves the table's temporary for --check and the next run to find.
class SignalsHeld {
 public:
  SignalsHeld();
  ~SignalsHeld();
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace dutycycle
