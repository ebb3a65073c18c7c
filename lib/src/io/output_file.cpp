#include "dutycycle/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <vector>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {
namespace {
constexpr std::size_t flush_threshold = 1 << 16;
constexpr int caught_signals[] = {SIGTERM, SIGINT, SIGHUP, SIGQUIT};

// The temporaries in flight, for the signal handler: fixed storage (a handler may not allocate)
// and a flag per slot set after its path is complete and cleared before it changes. A tool has
// at most two at once (a table and its sidecar).
constexpr int slot_count = 8;
struct InFlight {
  char path[PATH_MAX];
  std::atomic<bool> active;
};
InFlight in_flight[slot_count];
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler reads the flags");
std::mutex slots_mutex;  // claiming a slot (never taken in the handler)
void (*stale_reporter)(const std::string&) = nullptr;

extern "C" void unlink_in_flight(int signal_number) {
  // Async-signal-safe only: unlink(2), signal(2), raise(3).
  for (InFlight& slot : in_flight)
    if (slot.active.load()) ::unlink(slot.path);
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);  // ends the process as the signal would have (exit status 128 + n)
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const int s : caught_signals) {
      struct sigaction current {};
      ::sigaction(s, nullptr, &current);
      if (current.sa_handler == SIG_IGN) continue;  // nohup's SIGHUP stays ignored
      struct sigaction action {};
      action.sa_handler = unlink_in_flight;
      sigemptyset(&action.sa_mask);
      for (const int other : caught_signals) sigaddset(&action.sa_mask, other);
      ::sigaction(s, &action, nullptr);
    }
  });
}

int claim_slot(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;  // mkstemp would have refused it already
  install_handlers();
  const std::lock_guard lock(slots_mutex);
  for (int i = 0; i < slot_count; ++i) {
    if (in_flight[i].active.load()) continue;
    std::memcpy(in_flight[i].path, path.c_str(), path.size() + 1);
    in_flight[i].active.store(true);
    return i;
  }
  return -1;  // more outputs at once than slots: that one is cleaned by the next run
}

void release_slot(int& slot) {
  if (slot >= 0) in_flight[slot].active.store(false);
  slot = -1;
}

std::string temporary_prefix(const std::filesystem::path& target) {
  return "." + target.filename().string() + ".tmp.";
}

}  // namespace

void set_stale_temporary_reporter(void (*reporter)(const std::string&)) { stale_reporter = reporter; }

SignalsHeld::SignalsHeld() {
  sigset_t held;
  sigemptyset(&held);
  for (const int s : caught_signals) sigaddset(&held, s);
  ::pthread_sigmask(SIG_BLOCK, &held, &previous_);
}

SignalsHeld::~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

bool is_regular_output(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode);
}

std::vector<std::string> stale_temporaries(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = temporary_prefix(target);
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    // mkstemp's six characters after the prefix, nothing else.
    if (name.size() == prefix.size() + 6 && name.starts_with(prefix) && entry.is_regular_file(ec))
      found.push_back(entry.path().string());
  }
  std::sort(found.begin(), found.end());
  return found;
}

AtomicOutputFile::AtomicOutputFile(std::string path) : path_(std::move(path)) {
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode))
      throw Error(ExitCode::cant_create, fmt::format("{}: is a directory, expected a file", path_));
    fd_ = ::open(path_.c_str(), O_WRONLY);
    if (fd_ < 0)
      throw Error(ExitCode::cant_create,
                  fmt::format("{}: cannot open for writing: {}", path_, std::strerror(errno)));
    return;
  }
  const std::filesystem::path target(path_);
  const std::filesystem::path directory =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  // What a SIGKILL left of an earlier run of this output goes first.
  for (const std::string& stale : stale_temporaries(path_))
    if (::unlink(stale.c_str()) == 0 && stale_reporter)
      stale_reporter(fmt::format("removed {}, a temporary an interrupted run of {} left", stale, path_));
  const std::string pattern = (directory / (temporary_prefix(target) + "XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  {
    const SignalsHeld held;  // between mkstemp and the slot, a signal would miss the file
    fd_ = ::mkstemp(name.data());
    if (fd_ >= 0) slot_ = claim_slot(name.data());
  }
  if (fd_ < 0)
    throw Error(ExitCode::cant_create, fmt::format("{}: cannot create: {}", path_, std::strerror(errno)));
  temporary_ = name.data();
}

AtomicOutputFile::~AtomicOutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temporary_.empty()) forget_temporary();
  release_slot(slot_);
}

void AtomicOutputFile::forget_temporary() {
  const SignalsHeld held;
  ::unlink(temporary_.c_str());
  release_slot(slot_);
  temporary_.clear();
}

void AtomicOutputFile::fail(const std::string& what, int error_number) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) forget_temporary();
  throw Error(ExitCode::io_error, fmt::format("{}: {}: {}", path_, what, std::strerror(error_number)));
}

void AtomicOutputFile::write(std::string_view bytes) {
  buffer_.append(bytes);
  if (buffer_.size() >= flush_threshold) drain();
}

void AtomicOutputFile::drain() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void AtomicOutputFile::sync() {
  if (fd_ < 0) return;  // synced already
  drain();
  if (temporary_.empty()) {  // a device: nothing to rename
    if (::close(fd_) != 0) {
      fd_ = -1;
      fail("close failed", errno);
    }
    fd_ = -1;
    return;
  }
  // Readable like a file the shell creates (mkstemp makes it 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd_, 0666 & ~mask);
  if (::fsync(fd_) != 0) fail("write failed", errno);
  if (::close(fd_) != 0) {
    fd_ = -1;
    fail("write failed", errno);
  }
  fd_ = -1;
}

void AtomicOutputFile::commit() {
  sync();
  if (temporary_.empty()) {
    committed_ = true;
    return;
  }
  const SignalsHeld held;  // renamed and out of the handler's list together
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int saved = errno;
    forget_temporary();
    throw Error(ExitCode::cant_create, fmt::format("{}: cannot create: {}", path_, std::strerror(saved)));
  }
  release_slot(slot_);
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicOutputFile file(path);
  file.write(content);
  file.commit();
}

}  // namespace dutycycle
