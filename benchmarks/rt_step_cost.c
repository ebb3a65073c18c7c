/* The cost of dc_rt_step through the C library as a controller calls it: T6.180 on moist heavy
 * clay (the heaviest contact of the catalog, as BM_RtStep), a 1 kHz sweep beyond both locks and
 * back, for one preset. Prints {"preset":..., "steps":N, "cpu_us_per_step":...} (process CPU
 * time of the steps alone). Under valgrind --tool=callgrind --toggle-collect=dc_rt_step, or
 * between the two getppid() markers under qemu's instruction trace, the steps' instructions.
 * WARMUP steps first (default 100: the first steps fill the per-thread quadrature caches), not
 * timed, before the first marker.
 * Usage: rt_step_cost DATA_DIR paper|extended-rolling|transient STEPS [WARMUP] */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "dutycycle_rt.h"

static double cpu_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char** argv) {
  char soil[4096], tractor[4096], bench[4096];
  const char* options;
  dc_rt* h = NULL;
  double force = 0, p_A = 0, p_B = 0, start = 0, spent, sum = 0, speed;
  uint32_t status = 0;
  long steps, warmup, i;
  if (argc < 4 || argc > 5 || (steps = atol(argv[3])) < 1 || (warmup = argc > 4 ? atol(argv[4]) : 100) < 0)
    return fprintf(stderr, "usage: rt_step_cost DATA_DIR paper|extended-rolling|transient STEPS [WARMUP]\n"),
           2;
  if (strcmp(argv[2], "paper") == 0)
    options = "{\"model\":\"paper\"}";
  else if (strcmp(argv[2], "extended-rolling") == 0)
    options = "{\"model\":\"extended\",\"wheel\":\"rolling\"}";
  else if (strcmp(argv[2], "transient") == 0)
    options = "{\"model\":\"transient\"}";
  else
    return fprintf(stderr, "rt_step_cost: %s: expected paper, extended-rolling or transient\n", argv[2]), 2;
  snprintf(soil, sizeof soil, "%s/soils/moist-heavy-clay.json", argv[1]);
  snprintf(tractor, sizeof tractor, "%s/tractors/t6-180.json", argv[1]);
  snprintf(bench, sizeof bench, "%s/share/bench/paper-platform.json", argv[1]);
  if (dc_rt_create(soil, tractor, bench, options, &h) != DC_RT_OK)
    return fprintf(stderr, "rt_step_cost: %s\n", dc_rt_last_error(NULL)), 2;
  /* The transient preset drives at 1 m/s (it integrates the soil under the moving wheel). */
  speed = strcmp(argv[2], "transient") == 0 ? 1.0 : 0.0;
  for (i = 0; i < warmup + steps; ++i) {
    if (i == warmup) {
      (void)getppid(); /* marker: the steps begin */
      start = cpu_seconds();
    }
    if (dc_rt_step(h, 1e-3 * (i + 1), 800.0 * sin(1e-3 * i), DC_RT_INPUT_WHEEL_ANGLE_DEG, speed, &force, &p_A,
                   &p_B, &status) != DC_RT_OK)
      return fprintf(stderr, "rt_step_cost: step %ld: %s\n", i, dc_rt_last_error(h)), 2;
    sum += force;
  }
  spent = cpu_seconds() - start;
  (void)getppid(); /* marker: the steps end */
  printf("{\"preset\":\"%s\",\"steps\":%ld,\"cpu_us_per_step\":%.4f,\"force_sum_N\":%.6e}\n", argv[2], steps,
         1e6 * spent / steps, sum);
  dc_rt_destroy(h);
  return 0;
}
