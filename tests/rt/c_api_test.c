/* The C library through its header alone, compiled as C99: return codes, the error messages,
 * the status bits, each valve's set-point, stale and bad input, reset, and the per-thread last
 * error of a NULL handle. Prints one line per check and "N passed, N failed". */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dutycycle_rt.h"

static int passed = 0, failed = 0;

static void check(int ok, const char* what) {
  if (ok) {
    ++passed;
    printf("ok %s\n", what);
  } else {
    ++failed;
    printf("FAIL %s\n", what);
  }
}

#define DATA DUTYCYCLE_TEST_DATA_DIR
#define SOIL DATA "/soils/fertile-loam.json"
#define TRACTOR DATA "/tractors/t4-75-4rm.json"
#define BENCH DATA "/share/bench/paper-platform.json"

static void* failing_create_in_a_thread(void* message_out) {
  dc_rt* h = NULL;
  dc_rt_create("no-such-soil-in-thread", TRACTOR, BENCH, NULL, &h);
  strncpy((char*)message_out, dc_rt_last_error(NULL), 255);
  return NULL;
}

/* {"model": [[[...]]]} with `levels` brackets: a hostile option value. */
static char* nested_options(int levels) {
  char* text = malloc((size_t)levels * 2 + 16);
  int n = 0, i;
  n += sprintf(text, "{\"model\": ");
  for (i = 0; i < levels; ++i) text[n++] = '[';
  for (i = 0; i < levels; ++i) text[n++] = ']';
  text[n++] = '}';
  text[n] = 0;
  return text;
}

struct nested_case {
  int levels, code;
  char message[256];
};

static void* create_nested(void* arg) {
  struct nested_case* c = (struct nested_case*)arg;
  dc_rt* h = NULL;
  char* text = nested_options(c->levels);
  c->code = dc_rt_create(SOIL, TRACTOR, BENCH, text, &h);
  strncpy(c->message, dc_rt_last_error(NULL), sizeof c->message - 1);
  free(text);
  dc_rt_destroy(h);
  return NULL;
}

int main(void) {
  dc_rt* h = NULL;
  double force = -1, p_A = -1, p_B = -1;
  uint32_t status = 0xffffffffu;
  int i, code, saw_A = 0, saw_B = 0, saw_clamp = 0, zero_inactive = 1;
  double t = 0;
  char other_thread[256] = "";
  pthread_t thread;

  check(strcmp(dc_rt_version(), DUTYCYCLE_VERSION) == 0, "dc_rt_version is the project's version");

  /* Errors of creation: code, NULL handle, a message that names the problem. */
  code = dc_rt_create("no-such-soil", TRACTOR, BENCH, NULL, &h);
  check(code == DC_RT_E_NO_INPUT && h == NULL, "an unknown soil id: DC_RT_E_NO_INPUT, no handle");
  check(strstr(dc_rt_last_error(NULL), "no-such-soil") != NULL, "  and the message names it");
  code = dc_rt_create(SOIL, TRACTOR, BENCH, "{\"modell\":\"paper\"}", &h);
  check(code == DC_RT_E_USAGE && h == NULL, "an unknown option: DC_RT_E_USAGE");
  check(strncmp(dc_rt_last_error(NULL), "modell:", 7) == 0, "  and the message starts with the key");
  code = dc_rt_create(SOIL, TRACTOR, BENCH, "{\"model\":", &h);
  check(code == DC_RT_E_USAGE, "options that are not JSON: DC_RT_E_USAGE");
  code = dc_rt_create(SOIL, TRACTOR, BENCH, "{\"model\":\"paper\",\"wheel\":\"locked\"}", &h);
  check(code == DC_RT_E_USAGE && strstr(dc_rt_last_error(NULL), "wheel") != NULL,
        "a wheel freedom with the paper preset: DC_RT_E_USAGE naming wheel");
  {
    /* Nesting is bounded before anything recurses: 10^5 levels on the main thread, 5 000 on a
     * 256 KB stack (a LabVIEW RT thread's), where formatting the value in a message overflowed
     * the stack before. */
    struct nested_case deep = {100000, 0, ""}, small_stack = {5000, 0, ""};
    pthread_attr_t attr;
    create_nested(&deep);
    check(deep.code == DC_RT_E_USAGE && strstr(deep.message, "nesting deeper than 64 levels") != NULL,
          "options nested 10^5 levels deep: DC_RT_E_USAGE, the nesting named");
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, 256 * 1024);
    check(pthread_create(&thread, &attr, create_nested, &small_stack) == 0 && pthread_join(thread, NULL) == 0,
          "  5 000 levels on a thread with a 256 KB stack: no crash");
    check(small_stack.code == DC_RT_E_USAGE && strstr(small_stack.message, "nesting deeper") != NULL,
          "  and DC_RT_E_USAGE there too");
    pthread_attr_destroy(&attr);
  }
  code = dc_rt_create(SOIL, TRACTOR, BENCH, "{\"wheel_load_N\": 1e400}", &h);
  check(code == DC_RT_E_USAGE && strcmp(dc_rt_last_error(NULL),
                                        "wheel_load_N: 1e400: beyond the largest double "
                                        "(1.8e308)") == 0,
        "a number beyond a double: DC_RT_E_USAGE with our message naming the key");
  code = dc_rt_create(SOIL, TRACTOR, BENCH, "{\"sinkage_m\": 1e-400}", &h);
  check(code == DC_RT_E_USAGE && strstr(dc_rt_last_error(NULL), "below the smallest double") != NULL,
        "1e-400: below the smallest double, not zero");
  code = dc_rt_create(SOIL, TRACTOR, BENCH, "{\"model\": \"pa\\u0000per\"}", &h);
  check(code == DC_RT_E_USAGE && strstr(dc_rt_last_error(NULL), "pa\\x00per") != NULL &&
            strstr(dc_rt_last_error(NULL), "expected") != NULL,
        "a NUL in a value: shown escaped, the message whole");
  code = dc_rt_create(SOIL, TRACTOR, DATA "/soils/asphalt.json", NULL, &h);
  check(code == DC_RT_E_DATA, "a soil given as the bench: DC_RT_E_DATA");
  check(dc_rt_create(SOIL, TRACTOR, BENCH, NULL, NULL) == DC_RT_E_ARGUMENT, "out == NULL: DC_RT_E_ARGUMENT");

  /* The per-thread message: another thread's failure leaves this thread's text alone. */
  dc_rt_create("no-such-soil-here", TRACTOR, BENCH, NULL, &h);
  pthread_create(&thread, NULL, failing_create_in_a_thread, other_thread);
  pthread_join(thread, NULL);
  check(strstr(other_thread, "no-such-soil-in-thread") != NULL, "the other thread saw its own error");
  check(strstr(dc_rt_last_error(NULL), "no-such-soil-here") != NULL, "this thread still sees its own");

  code = dc_rt_create(SOIL, TRACTOR, BENCH,
                      "{\"model\":\"extended\",\"wheel\":\"rolling\",\"sample_rate_hz\":1000}", &h);
  check(code == DC_RT_OK && h != NULL, "the issue's example options create a handle");
  check(strcmp(dc_rt_last_error(h), "") == 0, "a new handle has no error");

  /* The first sample is at rest: no valve, 0 bar. */
  code = dc_rt_step(h, 0.0, -800.0, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &force, &p_A, &p_B, &status);
  check(code == DC_RT_OK && p_A == 0.0 && p_B == 0.0 && status == DC_RT_STATUS_END_STOP,
        "first sample beyond the left lock: on the stop, at rest, 0 bar");
  /* Lock to lock (from beyond the left lock to beyond the right), then back to the centre. */
  for (i = 1; i <= 4000; ++i) {
    const double angle = i <= 2000 ? -800.0 + 1600.0 * i / 2000 : 800.0 - 800.0 * (i - 2000) / 2000;
    t = i * 1e-3;
    code = dc_rt_step(h, t, angle, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &force, &p_A, &p_B, &status);
    if (code != DC_RT_OK || !isfinite(force)) break;
    if (status & DC_RT_STATUS_END_STOP) ++saw_clamp;
    if (!(status & DC_RT_STATUS_END_STOP) && (status & DC_RT_STATUS_VALVE_B)) {
      ++saw_B;
      zero_inactive &= p_A == 0.0 && p_B > 0.0;
    } else if (!(status & DC_RT_STATUS_END_STOP)) {
      ++saw_A;
      zero_inactive &= p_B == 0.0 && p_A > 0.0;
    }
  }
  check(i == 4001, "4000 steps, each DC_RT_OK with a finite force");
  check(saw_A > 1500 && saw_B > 1000 && saw_clamp > 100,
        "valve A toward +u, valve B back, the rod on the stops");
  check(zero_inactive, "the inactive valve's set-point is 0, the active one's positive");

  /* A stale time: answered from the last sample, flagged, not integrated. */
  {
    double f2, a2, b2;
    uint32_t s2;
    code = dc_rt_step(h, t, 100.0, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &f2, &a2, &b2, &s2);
    check(code == DC_RT_OK && f2 == force && a2 == p_A && b2 == p_B &&
              s2 == (status | DC_RT_STATUS_NOT_INTEGRATED),
          "a repeated time holds the outputs with DC_RT_STATUS_NOT_INTEGRATED");
  }
  /* Bad input: DC_RT_OK with the fail-safe outputs. */
  code = dc_rt_step(h, t + 1e-3, NAN, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &force, &p_A, &p_B, &status);
  check(code == DC_RT_OK && force == 0.0 && p_A == 0.0 && p_B == 0.0 &&
            status == (DC_RT_STATUS_INPUT_ERROR | DC_RT_STATUS_NOT_INTEGRATED),
        "NaN: the fail-safe outputs, DC_RT_STATUS_INPUT_ERROR");
  code = dc_rt_step(h, t + 1e-3, 0.2, DC_RT_INPUT_ROD_POSITION_M, 0.0, &force, &p_A, &p_B, &status);
  check(code == DC_RT_OK && (status & DC_RT_STATUS_INPUT_ERROR),
        "a rod position beyond the stops: input error");
  check(strstr(dc_rt_last_error(h), "u_m = 0.2") != NULL &&
            strstr(dc_rt_last_error(h), "expected within [") != NULL,
        "  and dc_rt_last_error(h) names the field, the value and the range");
  code = dc_rt_step(h, t + 1e-3, 99999.0, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &force, &p_A, &p_B, &status);
  check(code == DC_RT_OK && status == (DC_RT_STATUS_INPUT_ERROR | DC_RT_STATUS_NOT_INTEGRATED) && p_A == 0.0,
        "a wheel angle of 99999 deg (beyond the locks plus one lock-to-lock travel): input error");
  check(strstr(dc_rt_last_error(h), "wheel_angle_deg = 99999: expected within [-") != NULL,
        "  named with its range");
  code = dc_rt_step(h, t + 1e-3, 0.0, 2, 0.0, &force, &p_A, &p_B, &status);
  check(code == DC_RT_E_ARGUMENT && force == 0.0 && (status & DC_RT_STATUS_INPUT_ERROR),
        "input_kind 2: DC_RT_E_ARGUMENT, the fail-safe outputs");
  check(strstr(dc_rt_last_error(h), "input_kind 2") != NULL, "  and the handle's message says so");
  check(dc_rt_step(h, t + 1e-3, 0.0, 0, 0.0, NULL, &p_A, &p_B, &status) == DC_RT_E_ARGUMENT,
        "a NULL output pointer: DC_RT_E_ARGUMENT");
  check(dc_rt_step(NULL, t, 0.0, 0, 0.0, &force, &p_A, &p_B, &status) == DC_RT_E_ARGUMENT && force == 0.0,
        "a NULL handle: DC_RT_E_ARGUMENT, fail-safe outputs");
  check(strstr(dc_rt_last_error(NULL), "handle is NULL") != NULL, "  and the thread's message says so");

  /* Reset: the next sample starts at rest. */
  check(dc_rt_reset(h) == DC_RT_OK, "dc_rt_reset");
  code = dc_rt_step(h, 0.0, 100.0, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &force, &p_A, &p_B, &status);
  check(code == DC_RT_OK && status == 0 && p_A == 0.0 && p_B == 0.0,
        "after reset: an earlier time is accepted, at rest");
  code = dc_rt_step(h, 1e-3, 100.5, DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &force, &p_A, &p_B, &status);
  check(code == DC_RT_OK && status == 0 && p_A > 0.0, "  and moving again toward +u: valve A");
  check(dc_rt_reset(NULL) == DC_RT_E_ARGUMENT, "dc_rt_reset(NULL): DC_RT_E_ARGUMENT");
  dc_rt_destroy(h);
  dc_rt_destroy(NULL);
  check(1, "dc_rt_destroy, also of NULL");
  printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
