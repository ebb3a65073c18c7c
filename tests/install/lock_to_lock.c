/* A C program built against the installed libdutycycle_rt (its header and library only)
 * drives dutycycle-gen's lock-to-lock cycle, read from stdin as dutycycle-gen wrote it, one
 * dc_rt_step per row, and compares each force and set-point with the row's.
 *
 * Tolerance 1e-5 N: the CSV prints the wheel angle to 1e-6 deg, which moves the rod by up to
 * 7e-11 m (0.095 m per 679.57 deg) and the force by dF/du * 7e-11 m < 4e-6 N (dF/du < 5e4 N/m
 * over this stroke), and prints the force itself to 1e-6 N. Two samples differ by design and
 * are checked for what they are: the first (the library starts at rest, rate 0, while the
 * manoeuvre knows the wheel's rate) and the last (the manoeuvre stops on the lock, while the
 * backward difference still sees the last step's motion).
 * Usage: lock_to_lock < dutycycle-gen-output.csv; exit 0 when every sample agrees.
 *        lock_to_lock ID: prints the error for an unknown soil id (it names where ids are looked up). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <dutycycle_rt.h>

#define MAX_ROWS 100000

static double t[MAX_ROWS], angle[MAX_ROWS], force[MAX_ROWS], delta_p[MAX_ROWS];
static char valve[MAX_ROWS];

int main(int argc, char** argv) {
  char line[4096];
  int n = 0, i, bad = 0, header = 0;
  dc_rt* h = NULL;
  double worst = 0.0, worst_p = 0.0, f, a, b;
  uint32_t status;
  if (argc > 1) {
    printf("%d %s\n", dc_rt_create(argv[1], NULL, NULL, NULL, &h), dc_rt_last_error(NULL));
    return 0;
  }
  while (fgets(line, sizeof line, stdin) && n < MAX_ROWS) {
    char* field[20];
    int k = 0;
    char* p = line;
    if (line[0] == '#') continue;
    if (!header) {
      header = strncmp(line, "t_s,wheel_angle_deg,", 20) == 0;
      if (!header) return fprintf(stderr, "lock_to_lock: not dutycycle-gen's header: %s", line), 2;
      continue;
    }
    /* t_s,wheel_angle_deg,...: force_N is column 10, delta_p_bar 11, valve 12 */
    while (k < 20 && p) { /* split at commas, in place */
      field[k++] = p;
      p = strchr(p, ',');
      if (p) *p++ = '\0';
    }
    if (k < 16) return fprintf(stderr, "lock_to_lock: short row %d\n", n + 1), 2;
    t[n] = atof(field[0]);
    angle[n] = atof(field[1]);
    force[n] = atof(field[10]);
    delta_p[n] = atof(field[11]);
    valve[n] = field[12][0];
    ++n;
  }
  if (dc_rt_create("fertile-loam", "t4-75-4rm", "paper-platform", NULL, &h) != DC_RT_OK)
    return fprintf(stderr, "lock_to_lock: %s\n", dc_rt_last_error(NULL)), 2;
  for (i = 0; i < n; ++i) {
    if (dc_rt_step(h, t[i], angle[i], DC_RT_INPUT_WHEEL_ANGLE_DEG, 0.0, &f, &a, &b, &status) != DC_RT_OK)
      return fprintf(stderr, "lock_to_lock: step %d: %s\n", i, dc_rt_last_error(h)), 2;
    if (i == 0) {
      if (a != 0.0 || b != 0.0 || (status & DC_RT_STATUS_VALVE_B))
        ++bad, printf("first sample not at rest\n");
      continue;
    }
    if (i == n - 1) {
      if (valve[i] != '-' || a <= 0.0)
        ++bad, printf("last sample: expected dutycycle-gen at rest, the step moving\n");
      continue;
    }
    if (fabs(f - force[i]) > worst) worst = fabs(f - force[i]);
    if (fabs((valve[i] == 'B' ? b : a) - delta_p[i]) > worst_p)
      worst_p = fabs((valve[i] == 'B' ? b : a) - delta_p[i]);
    if (fabs(f - force[i]) > 1e-5 || (valve[i] == 'A') != (a > 0.0) || (valve[i] == 'B') != (b > 0.0)) {
      if (bad++ < 5)
        printf("sample %d: force %.9f against %.6f, p_A %.6f p_B %.6f valve %c\n", i, f, force[i], a, b,
               valve[i]);
    }
  }
  dc_rt_destroy(h);
  printf("lock_to_lock: %d samples, largest force difference %.3g N, set-point %.3g bar, %d disagreeing\n", n,
         worst, worst_p, bad);
  return bad == 0 && n > 1000 && worst_p < 1e-6 ? 0 : 1;
}
