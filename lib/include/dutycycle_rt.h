/*
 * dutycycle_rt.h: the co-simulation step of dutycycle as a C library (libdutycycle_rt.so), for
 * the bench's DAQ (LabVIEW's Call Library Function Node on an x86_64 CompactRIO under NI Linux
 * Real-Time) or any C host. C99; only scalars and pointers to scalars cross it.
 *
 * Each scan, the DAQ passes the measured steering state and applies the returned set-points on
 * the next scan (the paper's third scenario, model.md §12). A handle holds one chain (catalogs,
 * contact, linkage, load generator) and the previous sample; the rod's rate is the backward
 * difference to it, exactly as `dutycycle-gen --stream` computes it, so the same inputs give
 * the same numbers.
 *
 * Real time: dc_rt_create reads files and allocates; call it before the timed loop.
 * dc_rt_step allocates nothing, takes no lock, performs no I/O and lets no exception out; its
 * time does not depend on the values (no iteration in the step for the paper and extended
 * presets; the transient preset solves each free wheel's rolling speed and sub-steps where the
 * soil would cross more than one cell, so its time grows with the speed: about 20 us per wheel
 * per sample on the default grid). The same sequence of calls gives the same bits.
 *
 * Threads: handles are independent. Calls on different handles may run concurrently from any
 * threads (LabVIEW: "run in any thread"); calls on one handle must not overlap. The last-error
 * message of a NULL handle (a failed dc_rt_create) is kept per thread.
 *
 * Errors: every int function returns 0 (DC_RT_OK) on success, a negative code otherwise (the
 * negated exit code a dutycycle tool would give for the same problem); dc_rt_last_error says
 * what, naming the file, the option or the value.
 *
 * Units: SI except where the name says otherwise (deg, bar).
 */
#ifndef DUTYCYCLE_RT_H
#define DUTYCYCLE_RT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The API's symbols are the library's only exported ones (the rest is hidden). */
#if defined(__GNUC__)
#define DC_RT_API __attribute__((visibility("default")))
#else
#define DC_RT_API
#endif

/* Return codes. */
#define DC_RT_OK 0
#define DC_RT_E_ARGUMENT (-1)  /* a NULL pointer, or an input_kind other than 0 or 1 */
#define DC_RT_E_USAGE (-64)    /* options_json: not an object, an unknown key, a bad value */
#define DC_RT_E_DATA (-65)     /* a catalog or contact document that is invalid or impossible */
#define DC_RT_E_NO_INPUT (-66) /* a catalog file that cannot be read, or an unknown catalog id */
#define DC_RT_E_INTERNAL (-70) /* a bug (please report it with dc_rt_last_error's text) */

/* input_kind of dc_rt_step. */
#define DC_RT_INPUT_WHEEL_ANGLE_DEG 0 /* the steering-wheel angle, deg, > 0 clockwise (toward +u) */
#define DC_RT_INPUT_ROD_POSITION_M 1  /* the steering cylinder's rod position u, m, 0 = centred */

/* Status bits of dc_rt_step (the same in the server's reply datagram):
 * NOT_INTEGRATED   stale: t_s not above the last integrated sample's (or an input error); the
 *                  outputs are the last integrated ones
 * WATCHDOG         server only: the fail-safe after no input for its watchdog period
 * END_STOP         the wheel asks for more than the lock: the rod rests on the stop
 * PASSIVE_LIMITED  the model asks the passive load generator to assist: 0 bar
 * BENCH_LIMITED    the set-point is clamped to the bench's pressure limit
 * VALVE_B          valve B is active (the rod moves toward -u); clear: A, or none
 * INPUT_ERROR      NaN, infinity or out of range: every output is 0 (fail-safe)
 * LATE             server only: the request waited in its queue longer than --max-queue-ms;
 *                  every output is 0 (fail-safe), not integrated */
#define DC_RT_STATUS_NOT_INTEGRATED 0x1u
#define DC_RT_STATUS_WATCHDOG 0x2u
#define DC_RT_STATUS_END_STOP 0x4u
#define DC_RT_STATUS_PASSIVE_LIMITED 0x8u
#define DC_RT_STATUS_BENCH_LIMITED 0x10u
#define DC_RT_STATUS_VALVE_B 0x20u
#define DC_RT_STATUS_INPUT_ERROR 0x40u
#define DC_RT_STATUS_LATE 0x80u

typedef struct dc_rt dc_rt; /* opaque */

/*
 * Builds a handle.
 *
 * soil, tractor, bench: a catalog file path or a shipped catalog's id ("fertile-loam",
 * "t4-75-4rm", "paper-platform"); NULL or "" for those defaults (LabVIEW passes an unwired
 * string as ""). Ids are looked up in $DUTYCYCLE_DATA_DIR, else in <prefix>/share/dutycycle
 * next to the installed library.
 *
 * options_json: NULL, "", or one JSON object of the options below, e.g.
 * {"model":"extended","wheel":"rolling","sample_rate_hz":1000}. They are the options of the
 * tools' command line (dutycycle-rt --wheel-load ...), with the same ranges, and the FMU's
 * parameters; share/doc/cosim.md has the table with each option's flag and meaning. Unknown
 * keys, a key given twice, nesting deeper than 64 levels and numbers beyond a double's range
 * are errors (DC_RT_E_USAGE, the message naming the key).
 *
 * options table: begin
 * | key | type | range | default |
 * |---|---|---|---|
 * | model | text | paper, extended, transient | paper |
 * | wheel | text | rolling, locked | rolling |
 * | wheel_load_N | number | > 0 N | fraction x front-axle load |
 * | wheel_load_fraction | number | (0, 1] | 1.0 paper, 0.5 extended |
 * | sinkage_m | number | > 0 m | the load balance |
 * | tyre | text | rigid, flexible | rigid |
 * | inflation_bar | number | (0, 10] bar | the tractor catalog's |
 * | transient_grid | text | NXxNY, NX even in [2, 4096], NY in [1, 4096] | 32x16 |
 * | conventions | text | paper, scm | paper |
 * | omega_eps_deg_per_s | number | > 0 deg/s | 0.5 |
 * | sample_rate_hz | number | (0, 1e6] Hz | 1000 |
 * | contact | text | a file | solved from the soil |
 * options table: end
 *
 * On success *out is the handle; on failure *out is NULL and dc_rt_last_error(NULL) says why.
 * Not real-time: reads files, solves the contact (microseconds to milliseconds), allocates.
 */
DC_RT_API int dc_rt_create(const char* soil, const char* tractor, const char* bench, const char* options_json,
                           dc_rt** out);

/*
 * Advances by one sample.
 *
 * t_s: the sample's time in s; it must increase, |t_s| <= 1e10.
 * input: per input_kind, the steering-wheel angle in deg or the rod position in m. Beyond a
 *   lock the rod rests on the end stop (DC_RT_STATUS_END_STOP); a wheel angle more than one
 *   lock-to-lock travel beyond a lock (a sensor fault or a unit error), or a rod position
 *   beyond the stops, is an input error.
 * v_m_per_s: the vehicle's speed, signed, |v| <= 20 (the manoeuvres' limit). The paper and
 *   extended presets do not use it; the transient preset drives at it (a locked wheel with
 *   v != 0 is an input error; a sample more than 0.1 s after the last integrated one restarts
 *   both wheels at rest).
 * Outputs: force_N, the actuator force toward +u (N); p_A_bar, p_B_bar, the set-points of the
 *   load generator's valves A and B (bar; the inactive one 0); status, DC_RT_STATUS_* bits.
 *
 * Returns DC_RT_OK whenever the outputs are valid, including the fail-safe outputs of an input
 * error (status DC_RT_STATUS_INPUT_ERROR; then dc_rt_last_error(h) names the field, its value
 * and the accepted range). DC_RT_E_ARGUMENT for a NULL handle or output pointer or an unknown
 * input_kind (outputs that can be written are set to the fail-safe 0). The same checks apply
 * to the server's requests and to dutycycle-gen --stream's samples.
 */
DC_RT_API int dc_rt_step(dc_rt* h, double t_s, double input, int32_t input_kind, double v_m_per_s,
                         double* force_N, double* p_A_bar, double* p_B_bar, uint32_t* status);

/* Forgets the previous sample: the next step starts at rest (rate 0, both set-points 0 bar). */
DC_RT_API int dc_rt_reset(dc_rt* h);

/* Releases the handle; NULL is allowed. */
DC_RT_API void dc_rt_destroy(dc_rt* h);

/*
 * The message of the last failed call on h, or of its last step flagged
 * DC_RT_STATUS_INPUT_ERROR (the field, its value and the accepted range), "" if none; for
 * h == NULL, of the last failed call of this thread that had no handle (dc_rt_create, or any
 * call given NULL). The text stays until the next failure on h (or, for NULL, this thread's
 * next failing call).
 */
DC_RT_API const char* dc_rt_last_error(const dc_rt* h);

/* The library's version, the same as the dutycycle tools' (e.g. "0.1.0"). */
DC_RT_API const char* dc_rt_version(void);

#ifdef __cplusplus
}
#endif

#endif /* DUTYCYCLE_RT_H */
