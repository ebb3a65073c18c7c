// dc_rt_step allocates nothing (model.md §12: no allocation in the real-time step). Every
// malloc, calloc, realloc and aligned allocation of the process, and so every operator new and
// every thrown exception, the library's included, goes through the counter below; the count
// over thousands of steps (moving, clamped, stale, bad input, reset, a NULL pointer) must stay 0.
// A separate program, because it replaces the global allocation functions.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <new>

#include "dutycycle_rt.h"

// The portable library carries its own operator new (libstdc++ linked in, cmake/PortableRuntime.cmake),
// which the replacements below do not reach: it allocates through malloc, so malloc is counted
// instead (glibc's own entry points underneath). Not under AddressSanitizer, which owns malloc.
#if defined(__SANITIZE_ADDRESS__)
#define DUTYCYCLE_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DUTYCYCLE_COUNT_MALLOC 0
#endif
#endif
#ifndef DUTYCYCLE_COUNT_MALLOC
#define DUTYCYCLE_COUNT_MALLOC 1
#endif

namespace {
bool counting = false;
unsigned long allocations = 0;

void* allocate(std::size_t size) {
  if (counting && !DUTYCYCLE_COUNT_MALLOC) ++allocations;  // else malloc counts it
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (counting && !DUTYCYCLE_COUNT_MALLOC) ++allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  if (counting && !DUTYCYCLE_COUNT_MALLOC) ++allocations;
  return std::malloc(size ? size : 1);
}
#if DUTYCYCLE_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  if (counting) ++allocations;
  return __libc_realloc(p, size);
}
// The aligned ones too (libstdc++'s aligned operator new calls aligned_alloc).
void* __libc_memalign(std::size_t, std::size_t);
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  if (counting) ++allocations;
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  if (counting) ++allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (counting) ++allocations;
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : ENOMEM;
}
}
#endif

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

int main(int argc, char** argv) {
  // The sweep's length (20000 steps, then a quarter as many by rod position); fewer under an
  // emulator (tests/controller), still past both locks (after about 850 steps), reset 4 times.
  const int sweep = argc > 1 ? std::atoi(argv[1]) : 20000;
  if (sweep < 2000) return std::printf("FAIL usage: rt_step_allocations [STEPS >= 2000]\n"), 2;
  int failed = 0, passed = 0;
  for (const char* options :
       {"{\"model\":\"paper\"}", "{\"model\":\"extended\",\"wheel\":\"locked\"}", "{\"model\":\"transient\"}",
        "{\"model\":\"transient\",\"wheel\":\"locked\"}"}) {
    dc_rt* h = nullptr;
    if (dc_rt_create(DUTYCYCLE_TEST_DATA_DIR "/soils/fertile-loam.json",
                     DUTYCYCLE_TEST_DATA_DIR "/tractors/t4-75-4rm.json",
                     DUTYCYCLE_TEST_DATA_DIR "/share/bench/paper-platform.json", options, &h) != DC_RT_OK) {
      std::printf("FAIL create: %s\n", dc_rt_last_error(nullptr));
      return 1;
    }
    // The construction allocated; count from here.
    allocations = 0;
    counting = true;
    double force = 0, p_A = 0, p_B = 0;
    uint32_t status = 0;
    double t = 0;
    // The transient preset drives (a locked wheel refuses each such sample: an input error).
    const double speed = std::strstr(options, "transient") ? 1.5 : 0.0;
    for (int i = 0; i < sweep; ++i) {
      t += 1e-3;
      const double angle = 900.0 * std::sin(i * 1e-3);  // beyond the locks (679.6 deg) and back
      dc_rt_step(h, t, angle, DC_RT_INPUT_WHEEL_ANGLE_DEG, speed, &force, &p_A, &p_B, &status);
      if (i % 97 == 0) dc_rt_step(h, t, angle, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &force, &p_A, &p_B, &status);
      if (i % 101 == 0)
        dc_rt_step(h, t + 1, NAN, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &force, &p_A, &p_B, &status);
      if (i % 103 == 0)
        dc_rt_step(h, t + 1, 1.0, DC_RT_INPUT_ROD_POSITION_M, 0.0, &force, &p_A, &p_B, &status);
      if (i % 107 == 0) dc_rt_step(h, t + 1, 0.0, 7, 0.0, &force, &p_A, &p_B, &status);
      if (i % 109 == 0) dc_rt_step(h, t + 1, 0.0, 0, 0.0, nullptr, &p_A, &p_B, &status);
      if (i % (sweep / 4) == 0) dc_rt_reset(h);
    }
    for (int i = 0; i < sweep / 4; ++i) {
      t += 1e-3;
      dc_rt_step(h, t, 0.09 * std::sin(i * 2e-3), DC_RT_INPUT_ROD_POSITION_M, 1.0, &force, &p_A, &p_B,
                 &status);
    }
    counting = false;
    if (allocations == 0) {
      ++passed;
      std::printf("ok no allocation in %d steps (%s)\n", sweep + sweep / 4, options);
    } else {
      ++failed;
      std::printf("FAIL %lu allocations in %d steps (%s)\n", allocations, sweep + sweep / 4, options);
    }
    dc_rt_destroy(h);
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
