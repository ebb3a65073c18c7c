/* The glibc symbols newer than 2.17 that a portable binary would otherwise need
 * (share/doc/cosim.md, "Portable binaries"): each is defined here, hidden, so that the binary's
 * own code and the static libstdc++ and libgcc it carries call this definition, which calls a
 * version of glibc at or below 2.17 (glibc_pins.h, generated from the target's libc and libm by
 * cmake/glibc_pins.py) or does the work with calls that old. Linked into the portable targets by
 * dutycycle_make_portable (cmake/PortableRuntime.cmake); tests/portable/check_portable.py checks
 * the result with readelf. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "glibc_pins.h"

#define DC_PINNED(symbol, local) __asm__(".symver " #local "," DC_GLIBC_PIN_##symbol)

/* --- libm: glibc 2.29 (exp, exp2, log, pow) and 2.35 (hypot) gave these new versions that
 * dropped the SVID error-handling wrapper; the old versions call the same implementation and
 * differ only in how a domain or range error is reported (errno and the value, as POSIX says, in
 * both), which the library never reaches (it checks its inputs; a NaN is an input error). The
 * results are the same bits (README, "On the controller": the step results against the
 * non-portable library's). */
double dc_glibc_exp(double);
double dc_glibc_exp2(double);
double dc_glibc_log(double);
double dc_glibc_pow(double, double);
double dc_glibc_hypot(double, double);
DC_PINNED(exp, dc_glibc_exp);
DC_PINNED(exp2, dc_glibc_exp2);
DC_PINNED(log, dc_glibc_log);
DC_PINNED(pow, dc_glibc_pow);
DC_PINNED(hypot, dc_glibc_hypot);
double exp(double x) { return dc_glibc_exp(x); }
double exp2(double x) { return dc_glibc_exp2(x); }
double log(double x) { return dc_glibc_log(x); }
double pow(double x, double y) { return dc_glibc_pow(x, y); }
double hypot(double x, double y) { return dc_glibc_hypot(x, y); }

/* --- stat: a function of libc only since 2.33; before, <sys/stat.h> made stat(p, b) a call of
 * __xstat(_STAT_VER, p, b), which libc still exports. std::filesystem calls these. */
#if defined(__x86_64__)
#define DC_STAT_VER 1 /* _STAT_VER_LINUX of x86_64's <bits/stat.h> before 2.33 */
#elif defined(__arm__)
#define DC_STAT_VER 3 /* _STAT_VER_LINUX of ARM's (Linux's generic) <bits/stat.h> before 2.33 */
#else
#error "glibc_compat.c: _STAT_VER of this architecture before glibc 2.33 is not known here"
#endif
int dc_glibc_xstat(int, const char*, struct stat*);
int dc_glibc_lxstat(int, const char*, struct stat*);
int dc_glibc_fxstat(int, int, struct stat*);
int dc_glibc_xstat64(int, const char*, struct stat64*);
int dc_glibc_lxstat64(int, const char*, struct stat64*);
int dc_glibc_fxstat64(int, int, struct stat64*);
DC_PINNED(__xstat, dc_glibc_xstat);
DC_PINNED(__lxstat, dc_glibc_lxstat);
DC_PINNED(__fxstat, dc_glibc_fxstat);
DC_PINNED(__xstat64, dc_glibc_xstat64);
DC_PINNED(__lxstat64, dc_glibc_lxstat64);
DC_PINNED(__fxstat64, dc_glibc_fxstat64);
int stat(const char* path, struct stat* buf) { return dc_glibc_xstat(DC_STAT_VER, path, buf); }
int lstat(const char* path, struct stat* buf) { return dc_glibc_lxstat(DC_STAT_VER, path, buf); }
int fstat(int fd, struct stat* buf) { return dc_glibc_fxstat(DC_STAT_VER, fd, buf); }
int stat64(const char* path, struct stat64* buf) { return dc_glibc_xstat64(DC_STAT_VER, path, buf); }
int lstat64(const char* path, struct stat64* buf) { return dc_glibc_lxstat64(DC_STAT_VER, path, buf); }
int fstat64(int fd, struct stat64* buf) { return dc_glibc_fxstat64(DC_STAT_VER, fd, buf); }

/* --- threads: glibc 2.34 moved libpthread into libc and gave its functions new versions there;
 * the old ones are in libpthread.so.0 of an older glibc (a NEEDED entry of every portable binary,
 * cmake/PortableRuntime.cmake) and still answer in libc of a newer one. */
int dc_glibc_pthread_once(pthread_once_t*, void (*)(void));
int dc_glibc_pthread_key_create(pthread_key_t*, void (*)(void*));
void* dc_glibc_pthread_getspecific(pthread_key_t);
#if defined(__GNUC__) && !defined(__clang__)
/* As glibc declares it: the value is stored, never read through (else GCC warns that it is). */
__attribute__((access(none, 2)))
#endif
int dc_glibc_pthread_setspecific(pthread_key_t, const void*);
DC_PINNED(pthread_once, dc_glibc_pthread_once);
DC_PINNED(pthread_key_create, dc_glibc_pthread_key_create);
DC_PINNED(pthread_getspecific, dc_glibc_pthread_getspecific);
DC_PINNED(pthread_setspecific, dc_glibc_pthread_setspecific);
int pthread_once(pthread_once_t* once, void (*init)(void)) { return dc_glibc_pthread_once(once, init); }
int pthread_key_create(pthread_key_t* key, void (*destructor)(void*)) {
  return dc_glibc_pthread_key_create(key, destructor);
}
/* libstdc++'s and libgcc's test "are threads in use" (a weak reference): they always are. */
int __pthread_key_create(pthread_key_t* key, void (*destructor)(void*));
int __pthread_key_create(pthread_key_t* key, void (*destructor)(void*)) {
  return dc_glibc_pthread_key_create(key, destructor);
}
void* pthread_getspecific(pthread_key_t key) { return dc_glibc_pthread_getspecific(key); }
int pthread_setspecific(pthread_key_t key, const void* value) {
  return dc_glibc_pthread_setspecific(key, value);
}

/* glibc 2.32 moved pthread_sigmask into libc under a new version; the old one (libpthread's,
 * still answered by libc) is the same function. The output files hold the stop signals across
 * their renames with it (io/output_file.cpp). */
int dc_glibc_pthread_sigmask(int, const sigset_t*, sigset_t*);
DC_PINNED(pthread_sigmask, dc_glibc_pthread_sigmask);
int pthread_sigmask(int how, const sigset_t* set, sigset_t* old) {
  return dc_glibc_pthread_sigmask(how, set, old);
}

/* glibc 2.32's flag that lets libstdc++ skip atomic reference counts while a process has one
 * thread. Never set here: the counts are always atomic, correct in any process. */
char __libc_single_threaded = 0;

/* --- thread_local destructors (glibc 2.18): libstdc++ registers each thread_local object with
 * a destructor (the quadrature rules of model.md §8 and §10 keep one per thread) through
 * __cxa_thread_atexit_impl. As libstdc++ does on a glibc without it: a list per thread, run by a
 * pthread key's destructor when the thread ends, and for the thread that unloads the library or
 * ends the process, by this object's destructor. */
struct dc_thread_dtor {
  void (*destructor)(void*);
  void* object;
  struct dc_thread_dtor* next;
};
static pthread_key_t dc_dtor_key;
static pthread_once_t dc_dtor_once = PTHREAD_ONCE_INIT;
static int dc_dtor_key_made = 0;

static void dc_run_thread_dtors(void* list) {
  struct dc_thread_dtor* e = (struct dc_thread_dtor*)list;
  while (e) {
    struct dc_thread_dtor* next = e->next;
    e->destructor(e->object);
    free(e);
    e = next;
  }
}
static void dc_make_dtor_key(void) {
  dc_dtor_key_made = pthread_key_create(&dc_dtor_key, dc_run_thread_dtors) == 0;
}

int __cxa_thread_atexit_impl(void (*destructor)(void*), void* object, void* dso_symbol);
int __cxa_thread_atexit_impl(void (*destructor)(void*), void* object, void* dso_symbol) {
  struct dc_thread_dtor* e;
  (void)dso_symbol; /* the list lives in this binary: it is this binary's objects */
  pthread_once(&dc_dtor_once, dc_make_dtor_key);
  if (!dc_dtor_key_made || !(e = (struct dc_thread_dtor*)malloc(sizeof *e))) return -1;
  e->destructor = destructor;
  e->object = object;
  /* Last registered, first destroyed (as for static objects). */
  e->next = (struct dc_thread_dtor*)pthread_getspecific(dc_dtor_key);
  if (pthread_setspecific(dc_dtor_key, e) != 0) {
    free(e);
    return -1;
  }
  return 0;
}

__attribute__((destructor)) static void dc_run_this_threads_dtors(void) {
  if (!dc_dtor_key_made) return;
  void* list = pthread_getspecific(dc_dtor_key);
  pthread_setspecific(dc_dtor_key, NULL);
  dc_run_thread_dtors(list);
}

/* --- _dl_find_object (glibc 2.35): libgcc's unwinder asks it for the exception tables of the
 * object holding a code address (x86_64: the PT_GNU_EH_FRAME segment; ARM: PT_ARM_EXIDX and its
 * count of 8-byte entries). The same answer, as glibc computes it, from dl_iterate_phdr (which
 * the unwinder used before 2.35). Only a thrown exception comes here, never dc_rt_step's normal
 * path. */
#if defined(DLFO_EH_SEGMENT_TYPE)
#if DLFO_STRUCT_HAS_EH_DBASE
#error "glibc_compat.c: _dl_find_object's dlfo_eh_dbase (i386, nios2) is not filled in here"
#endif
struct dc_find_request {
  uintptr_t pc;
  struct dl_find_object* result;
  int found;
};

static int dc_find_callback(struct dl_phdr_info* info, size_t size, void* data) {
  struct dc_find_request* request = (struct dc_find_request*)data;
  uintptr_t start = UINTPTR_MAX, end = 0;
  const ElfW(Phdr)* eh = NULL;
  int inside = 0;
  (void)size;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)* ph = &info->dlpi_phdr[i];
    const uintptr_t begin = info->dlpi_addr + ph->p_vaddr;
    if (ph->p_type == PT_LOAD) {
      if (begin < start) start = begin;
      if (begin + ph->p_memsz > end) end = begin + ph->p_memsz;
      if (request->pc >= begin && request->pc < begin + ph->p_memsz) inside = 1;
    } else if (ph->p_type == DLFO_EH_SEGMENT_TYPE) {
      eh = ph;
    }
  }
  if (!inside) return 0;
  memset(request->result, 0, sizeof *request->result);
  request->result->dlfo_map_start = (void*)start;
  request->result->dlfo_map_end = (void*)end;
  request->result->dlfo_eh_frame = eh ? (void*)(info->dlpi_addr + eh->p_vaddr) : NULL;
#if DLFO_STRUCT_HAS_EH_COUNT
  request->result->dlfo_eh_count = eh ? (int)(eh->p_memsz / 8) : 0;
#endif
  request->found = 1;
  return 1;
}

int _dl_find_object(void* pc, struct dl_find_object* result) {
  struct dc_find_request request = {(uintptr_t)pc, result, 0};
  dl_iterate_phdr(dc_find_callback, &request);
  return request.found ? 0 : -1;
}
#endif
