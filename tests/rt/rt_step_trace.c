/* Prints every output of dc_rt_step, as hexadecimal floats (every bit), for a fixed input
 * sequence through three presets: the paper's, the extended one on a rolling wheel, and the
 * transient one driving. Two builds of the library (the portable against the one before, the
 * armel build under emulation against the x86_64 one) are compared with compare_traces.py.
 * Usage: rt_step_trace DATA_DIR [SAMPLES_PER_PRESET]; exit 0 unless a call fails. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dutycycle_rt.h"

int main(int argc, char** argv) {
  static const char* presets[][2] = {{"paper", "{\"model\":\"paper\"}"},
                                     {"extended-rolling", "{\"model\":\"extended\",\"wheel\":\"rolling\"}"},
                                     {"transient", "{\"model\":\"transient\"}"}};
  char soil[4096], tractor[4096], bench[4096];
  const int n = argc > 2 ? atoi(argv[2]) : 3000;
  const double pi = 3.14159265358979323846;
  int p, i;
  if (argc < 2 || n < 1) return fprintf(stderr, "usage: rt_step_trace DATA_DIR [SAMPLES_PER_PRESET]\n"), 2;
  snprintf(soil, sizeof soil, "%s/soils/fertile-loam.json", argv[1]);
  snprintf(tractor, sizeof tractor, "%s/tractors/t4-75-4rm.json", argv[1]);
  snprintf(bench, sizeof bench, "%s/share/bench/paper-platform.json", argv[1]);
  for (p = 0; p < 3; ++p) {
    dc_rt* h = NULL;
    if (dc_rt_create(soil, tractor, bench, presets[p][1], &h) != DC_RT_OK)
      return fprintf(stderr, "rt_step_trace: %s: %s\n", presets[p][0], dc_rt_last_error(NULL)), 2;
    for (i = 0; i < n; ++i) {
      /* 1 kHz: lock to lock beyond both stops (±800 deg, the locks are at ±679.6), a reversal
       * every 1.5 s; the transient preset drives at up to 2 m/s and reverses at the end. */
      const double t = i * 1e-3, s = (double)i / n;
      const double angle = 800.0 * sin(2.0 * pi * t / 3.0);
      const double speed = p == 2 ? 2.0 * sin(pi * s) - (s > 0.8 ? 1.0 : 0.0) : 0.0;
      double force = 0, p_A = 0, p_B = 0;
      uint32_t status = 0;
      if (dc_rt_step(h, t, angle, DC_RT_INPUT_WHEEL_ANGLE_DEG, speed, &force, &p_A, &p_B, &status) !=
          DC_RT_OK)
        return fprintf(stderr, "rt_step_trace: %s, step %d: %s\n", presets[p][0], i, dc_rt_last_error(h)), 2;
      printf("%s %d %a %a %a %u\n", presets[p][0], i, force, p_A, p_B, (unsigned)status);
    }
    dc_rt_destroy(h);
  }
  return 0;
}
