/*
 * Our own importer of the FMI co-simulation units (share/doc/cosim.md, "FMI units"), written
 * from the standards' text, independent of the unit's code: it unzips the unit (libzip) into a
 * temporary folder, reads modelDescription.xml (expat) and checks it against the standard's
 * rules, dlopens the binary with RTLD_LOCAL, resolves every function the standard requires of
 * a co-simulation unit, and runs it as an importer would:
 *   - a lock-to-lock cycle at 1 kHz per preset (paper, extended, transient driving at 2 m/s):
 *     every force, set-point and rod position equals dutycycle-gen --stream's for the same
 *     samples to its printed precision (its fixed decimals; the samples are handed to it as
 *     %.17g text, the same doubles the unit was given);
 *   - two instances stepped side by side give each the bits it gives alone;
 *   - a state got mid-cycle and set again (and one serialised and deserialised) replays the
 *     rest bit for bit;
 *   - bad parameters fail ExitInitializationMode with the reason through the logger;
 *   - a wrong GUID / instantiationToken is refused.
 * Usage: fmu_importer_test UNIT.fmu 2|3 DUTYCYCLE_GEN
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <expat.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zip.h>

static int failures = 0, checks = 0;

/* DoStep allocates nothing: every malloc of the process (the unit's operator new included,
 * whether its C++ runtime is shared or linked into it) goes through these while `counting`.
 * Not in the sanitizer builds, whose runtime owns malloc. */
#ifdef DUTYCYCLE_COUNT_MALLOC
extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
extern void __libc_free(void*);
static volatile int counting = 0;
static volatile unsigned long allocations = 0;
void* malloc(size_t n) {
  if (counting) ++allocations;
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  if (counting) ++allocations;
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
#define COUNT_ALLOCATIONS(on) (counting = (on), allocations = (on) ? 0 : allocations)
#define ALLOCATIONS() allocations
#else
#define COUNT_ALLOCATIONS(on) ((void)0)
#define ALLOCATIONS() 0ul
#endif

static void check(bool ok, const char* what, ...) {
  va_list ap;
  ++checks;
  if (ok) return;
  ++failures;
  fprintf(stderr, "FAIL: ");
  va_start(ap, what);
  vfprintf(stderr, what, ap);
  va_end(ap);
  fputc('\n', stderr);
}

__attribute__((noreturn)) static void die(const char* what) {
  fprintf(stderr, "fmu_importer_test: %s\n", what);
  exit(2);
}

/* ---- unzip ---------------------------------------------------------------------------- */

static void make_parents(const char* path) {
  char buffer[4096];
  snprintf(buffer, sizeof buffer, "%s", path);
  for (char* p = buffer + 1; *p; ++p)
    if (*p == '/') {
      *p = 0;
      mkdir(buffer, 0755);
      *p = '/';
    }
}

static void unzip_unit(const char* fmu, const char* into) {
  int error = 0;
  zip_t* z = zip_open(fmu, ZIP_RDONLY, &error);
  if (!z) die("cannot open the unit as a zip archive");
  zip_int64_t n = zip_get_num_entries(z, 0);
  check(n > 0, "the archive has entries");
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    zip_stat_index(z, (zip_uint64_t)i, 0, &st);
    check(strstr(st.name, "..") == NULL && st.name[0] != '/', "%s: a member outside the unit", st.name);
    /* The FMI standards allow deflate or stored; the build promises deflate for every file. */
    if (st.name[strlen(st.name) - 1] != '/')
      check(st.comp_method == ZIP_CM_DEFLATE, "%s: compression method %d, expected deflate (8)", st.name,
            (int)st.comp_method);
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", into, st.name);
    make_parents(path);
    if (st.name[strlen(st.name) - 1] == '/') continue;
    zip_file_t* f = zip_fopen_index(z, (zip_uint64_t)i, 0);
    FILE* out = fopen(path, "wb");
    if (!f || !out) die("cannot extract a member");
    char chunk[65536];
    zip_int64_t got;
    while ((got = zip_fread(f, chunk, sizeof chunk)) > 0) fwrite(chunk, 1, (size_t)got, out);
    fclose(out);
    zip_fclose(f);
  }
  zip_close(z);
}

/* ---- modelDescription.xml ------------------------------------------------------------------ */

#define MAX_VARS 256
typedef struct {
  char name[128], type[16], causality[32], variability[32], initial[16], unit[32], start[256];
  bool has_start, has_initial;
  unsigned vr;
  int index; /* 1-based position */
} Var;

typedef struct {
  int fmi;
  char version[16], token[128], model_identifier[128];
  char variable_step[8], get_set_state[8], serialize_state[8];
  Var vars[MAX_VARS];
  int n;
  char units[64][32];
  int n_units;
  int outputs[MAX_VARS], n_outputs; /* FMI 2.0: indices; FMI 3.0: value references */
  int initial_unknowns[MAX_VARS], n_initial;
  int depth;
  bool in_variable, in_outputs, in_initial;
} Description;

static const char* attr(const XML_Char** a, const char* name) {
  for (; *a; a += 2)
    if (strcmp(a[0], name) == 0) return a[1];
  return NULL;
}

static void copy_attr(char* into, size_t size, const XML_Char** a, const char* name) {
  const char* v = attr(a, name);
  snprintf(into, size, "%s", v ? v : "");
}

static bool is_fmi3_type(const char* e) {
  static const char* types[] = {"Float32", "Float64", "Int8",   "UInt8",   "Int16",  "UInt16", "Int32",
                                "UInt32",  "Int64",   "UInt64", "Boolean", "String", "Binary", "Clock"};
  for (size_t i = 0; i < sizeof types / sizeof *types; ++i)
    if (strcmp(e, types[i]) == 0) return true;
  return false;
}

static void fill_variable(Var* v, const XML_Char** a) {
  copy_attr(v->name, sizeof v->name, a, "name");
  copy_attr(v->causality, sizeof v->causality, a, "causality");
  copy_attr(v->variability, sizeof v->variability, a, "variability");
  v->has_initial = attr(a, "initial") != NULL;
  copy_attr(v->initial, sizeof v->initial, a, "initial");
  const char* vr = attr(a, "valueReference");
  v->vr = vr ? (unsigned)strtoul(vr, NULL, 10) : 0xFFFFFFFFu;
  /* the standard's defaults */
  if (!*v->causality) strcpy(v->causality, "local");
  if (!*v->variability) strcpy(v->variability, "continuous");
}

static void on_start(void* data, const XML_Char* e, const XML_Char** a) {
  Description* d = data;
  ++d->depth;
  if (strcmp(e, "fmiModelDescription") == 0) {
    copy_attr(d->version, sizeof d->version, a, "fmiVersion");
    copy_attr(d->token, sizeof d->token, a, d->fmi == 3 ? "instantiationToken" : "guid");
  } else if (strcmp(e, "CoSimulation") == 0) {
    copy_attr(d->model_identifier, sizeof d->model_identifier, a, "modelIdentifier");
    copy_attr(d->variable_step, sizeof d->variable_step, a, "canHandleVariableCommunicationStepSize");
    copy_attr(d->get_set_state, sizeof d->get_set_state, a,
              d->fmi == 3 ? "canGetAndSetFMUState" : "canGetAndSetFMUstate");
    copy_attr(d->serialize_state, sizeof d->serialize_state, a,
              d->fmi == 3 ? "canSerializeFMUState" : "canSerializeFMUstate");
  } else if (strcmp(e, "Unit") == 0 && d->n_units < 64) {
    copy_attr(d->units[d->n_units++], 32, a, "name");
  } else if (d->fmi == 2 && strcmp(e, "ScalarVariable") == 0 && d->n < MAX_VARS) {
    Var* v = &d->vars[d->n];
    memset(v, 0, sizeof *v);
    fill_variable(v, a);
    v->index = ++d->n;
    d->in_variable = true;
  } else if (d->fmi == 2 && d->in_variable &&
             (strcmp(e, "Real") == 0 || strcmp(e, "Integer") == 0 || strcmp(e, "Boolean") == 0 ||
              strcmp(e, "String") == 0 || strcmp(e, "Enumeration") == 0)) {
    Var* v = &d->vars[d->n - 1];
    snprintf(v->type, sizeof v->type, "%s", e);
    v->has_start = attr(a, "start") != NULL;
    copy_attr(v->start, sizeof v->start, a, "start");
    copy_attr(v->unit, sizeof v->unit, a, "unit");
  } else if (d->fmi == 3 && d->depth == 3 && is_fmi3_type(e) && d->n < MAX_VARS) {
    Var* v = &d->vars[d->n];
    memset(v, 0, sizeof *v);
    fill_variable(v, a);
    snprintf(v->type, sizeof v->type, "%s", e);
    v->has_start = attr(a, "start") != NULL;
    copy_attr(v->start, sizeof v->start, a, "start");
    copy_attr(v->unit, sizeof v->unit, a, "unit");
    v->index = ++d->n;
    d->in_variable = true;
  } else if (d->fmi == 3 && d->in_variable && strcmp(e, "Start") == 0) {
    Var* v = &d->vars[d->n - 1];
    v->has_start = true;
    copy_attr(v->start, sizeof v->start, a, "value");
  } else if (d->fmi == 2 && strcmp(e, "Outputs") == 0) {
    d->in_outputs = true;
  } else if (d->fmi == 2 && strcmp(e, "InitialUnknowns") == 0) {
    d->in_initial = true;
  } else if (d->fmi == 2 && strcmp(e, "Unknown") == 0) {
    const char* index = attr(a, "index");
    int k = index ? atoi(index) : -1;
    if (d->in_outputs) d->outputs[d->n_outputs++] = k;
    if (d->in_initial) d->initial_unknowns[d->n_initial++] = k;
  } else if (d->fmi == 3 && strcmp(e, "Output") == 0) {
    const char* vr = attr(a, "valueReference");
    d->outputs[d->n_outputs++] = vr ? atoi(vr) : -1;
  } else if (d->fmi == 3 && strcmp(e, "InitialUnknown") == 0) {
    const char* vr = attr(a, "valueReference");
    d->initial_unknowns[d->n_initial++] = vr ? atoi(vr) : -1;
  }
}

static void on_end(void* data, const XML_Char* e) {
  Description* d = data;
  --d->depth;
  if (strcmp(e, "ScalarVariable") == 0 || (d->fmi == 3 && d->depth == 2 && is_fmi3_type(e)))
    d->in_variable = false;
  if (strcmp(e, "Outputs") == 0) d->in_outputs = false;
  if (strcmp(e, "InitialUnknowns") == 0) d->in_initial = false;
}

static void read_description(const char* path, Description* d) {
  FILE* f = fopen(path, "rb");
  if (!f) die("no modelDescription.xml in the unit");
  static char text[1 << 20];
  size_t n = fread(text, 1, sizeof text, f);
  fclose(f);
  XML_Parser p = XML_ParserCreate("UTF-8");
  XML_SetUserData(p, d);
  XML_SetElementHandler(p, on_start, on_end);
  check(XML_Parse(p, text, (int)n, 1) == XML_STATUS_OK,
        "modelDescription.xml is well-formed XML (%s, line %lu)", XML_ErrorString(XML_GetErrorCode(p)),
        (unsigned long)XML_GetCurrentLineNumber(p));
  XML_ParserFree(p);
}

static bool in(const char* s, const char* const* list) {
  for (; *list; ++list)
    if (strcmp(s, *list) == 0) return true;
  return false;
}

/* FMI 2.0 §2.2.7 (and FMI 3.0 §2.4.7.4, the same table): which variability each causality may
 * have, which initial each combination may have, and where a start value is required. */
static void check_combination(const Description* d, const Var* v) {
  const char* c = v->causality;
  const char* va = v->variability;
  const char* const causalities[] = {"parameter",
                                     "calculatedParameter",
                                     "input",
                                     "output",
                                     "local",
                                     "independent",
                                     d->fmi == 3 ? "structuralParameter" : "-",
                                     NULL};
  check(in(c, causalities), "%s: causality %s is not the standard's", v->name, c);
  bool allowed = false;
  const char* defaults = "";
  const char* initials[4] = {NULL, NULL, NULL, NULL};
  if (strcmp(va, "constant") == 0 && (strcmp(c, "output") == 0 || strcmp(c, "local") == 0)) {
    allowed = true, defaults = "exact", initials[0] = "exact";
  } else if ((strcmp(va, "fixed") == 0 || strcmp(va, "tunable") == 0) &&
             (strcmp(c, "parameter") == 0 || strcmp(c, "structuralParameter") == 0)) {
    allowed = true, defaults = "exact", initials[0] = "exact";
  } else if ((strcmp(va, "fixed") == 0 || strcmp(va, "tunable") == 0) &&
             (strcmp(c, "calculatedParameter") == 0 || strcmp(c, "local") == 0)) {
    allowed = true, defaults = "calculated", initials[0] = "calculated", initials[1] = "approx";
  } else if ((strcmp(va, "discrete") == 0 || strcmp(va, "continuous") == 0) && strcmp(c, "input") == 0) {
    allowed = true, defaults = ""; /* no initial */
  } else if ((strcmp(va, "discrete") == 0 || strcmp(va, "continuous") == 0) &&
             (strcmp(c, "output") == 0 || strcmp(c, "local") == 0)) {
    allowed = true, defaults = "calculated", initials[0] = "calculated", initials[1] = "exact",
    initials[2] = "approx";
  } else if (strcmp(va, "continuous") == 0 && strcmp(c, "independent") == 0) {
    allowed = true, defaults = "";
  }
  check(allowed, "%s: causality %s with variability %s is not allowed", v->name, c, va);
  if (!allowed) return;
  const char* initial = v->has_initial ? v->initial : defaults;
  if (!*defaults)
    check(!v->has_initial, "%s: an %s may not have an initial attribute", v->name, c);
  else
    check(in(initial, initials), "%s: initial %s is not allowed for %s/%s", v->name, initial, c, va);
  /* Only a real variable may be continuous. */
  if (strcmp(va, "continuous") == 0)
    check(strcmp(v->type, "Real") == 0 || strcmp(v->type, "Float64") == 0 || strcmp(v->type, "Float32") == 0,
          "%s: a %s cannot be continuous", v->name, v->type);
  /* A start value: required for exact/approx and for inputs, forbidden for calculated and the
   * independent variable. */
  bool needs = strcmp(initial, "exact") == 0 || strcmp(initial, "approx") == 0 || strcmp(c, "input") == 0;
  bool forbids = strcmp(initial, "calculated") == 0 || strcmp(c, "independent") == 0;
  if (needs) check(v->has_start, "%s: a start value is required", v->name);
  if (forbids) check(!v->has_start, "%s: a start value is not allowed", v->name);
}

static void check_description(const Description* d) {
  check(strcmp(d->version, d->fmi == 3 ? "3.0" : "2.0") == 0, "fmiVersion %s", d->version);
  check(*d->token != 0, "a GUID / instantiationToken");
  check(*d->model_identifier != 0, "a CoSimulation element with a modelIdentifier");
  check(strcmp(d->variable_step, "true") == 0, "canHandleVariableCommunicationStepSize=\"true\"");
  check(strcmp(d->get_set_state, "true") == 0 && strcmp(d->serialize_state, "true") == 0,
        "the state can be got, set and serialised");
  check(d->n > 0, "variables");
  for (int i = 0; i < d->n; ++i) {
    const Var* v = &d->vars[i];
    check(*v->name && *v->type, "variable %d has a name and a type", i + 1);
    check(v->vr != 0xFFFFFFFFu, "%s: a value reference", v->name);
    for (int j = 0; j < i; ++j) {
      check(strcmp(v->name, d->vars[j].name) != 0, "%s: the name is used twice", v->name);
      /* FMI 2.0: unique per base type; FMI 3.0: unique over all variables. */
      if (d->fmi == 3 || strcmp(v->type, d->vars[j].type) == 0)
        check(v->vr != d->vars[j].vr, "%s and %s share value reference %u", v->name, d->vars[j].name, v->vr);
    }
    check_combination(d, v);
    if (*v->unit) {
      bool defined = false;
      for (int u = 0; u < d->n_units; ++u) defined |= strcmp(d->units[u], v->unit) == 0;
      check(defined, "%s: unit %s is not in UnitDefinitions", v->name, v->unit);
    }
    /* every output in ModelStructure's outputs, and in InitialUnknowns when calculated or approx */
    if (strcmp(v->causality, "output") == 0) {
      const int key = d->fmi == 3 ? (int)v->vr : v->index;
      bool listed = false, initial = false;
      for (int k = 0; k < d->n_outputs; ++k) listed |= d->outputs[k] == key;
      for (int k = 0; k < d->n_initial; ++k) initial |= d->initial_unknowns[k] == key;
      check(listed, "%s: an output missing from ModelStructure's outputs", v->name);
      const bool calculated = !v->has_initial || strcmp(v->initial, "exact") != 0;
      if (calculated) check(initial, "%s: a calculated output missing from the initial unknowns", v->name);
    }
  }
  /* FMI 3.0 §2.4.7.4: exactly one independent variable; FMI 2.0 §2.2.7: at most one. */
  int independents = 0;
  for (int i = 0; i < d->n; ++i) independents += strcmp(d->vars[i].causality, "independent") == 0;
  check(d->fmi == 3 ? independents == 1 : independents <= 1, "%d independent variables", independents);
  /* The initial unknowns are the calculated outputs and nothing else (there are no states). */
  for (int k = 0; k < d->n_initial; ++k) {
    bool calculated_output = false;
    for (int i = 0; i < d->n; ++i)
      calculated_output |= (d->fmi == 3 ? (int)d->vars[i].vr : d->vars[i].index) == d->initial_unknowns[k] &&
                           strcmp(d->vars[i].causality, "output") == 0 &&
                           (!d->vars[i].has_initial || strcmp(d->vars[i].initial, "exact") != 0);
    check(calculated_output, "InitialUnknowns lists %d, not a calculated output", d->initial_unknowns[k]);
  }
  for (int k = 0; k < d->n_outputs; ++k) {
    bool is_output = false;
    for (int i = 0; i < d->n; ++i)
      is_output |= (d->fmi == 3 ? (int)d->vars[i].vr : d->vars[i].index) == d->outputs[k] &&
                   strcmp(d->vars[i].causality, "output") == 0;
    check(is_output, "ModelStructure lists %d as an output, which is not an output variable", d->outputs[k]);
  }
}

static const Var* variable(const Description* d, const char* name) {
  for (int i = 0; i < d->n; ++i)
    if (strcmp(d->vars[i].name, name) == 0) return &d->vars[i];
  fprintf(stderr, "fmu_importer_test: no variable %s\n", name);
  exit(2);
}

/* ---- the binary's C interface, declared from the standards' text ------------------------- */

typedef unsigned int VR;
static char last_log[4096];

static void logger2(void* env, const char* name, int status, const char* category, const char* message, ...) {
  va_list ap;
  (void)env, (void)name, (void)category;
  va_start(ap, message);
  vsnprintf(last_log, sizeof last_log, message, ap);
  va_end(ap);
  if (status >= 3 && getenv("FMU_TEST_VERBOSE")) fprintf(stderr, "unit log: %s\n", last_log);
}

static void logger3(void* env, int status, const char* category, const char* message) {
  (void)env, (void)category;
  snprintf(last_log, sizeof last_log, "%s", message);
  if (status >= 3 && getenv("FMU_TEST_VERBOSE")) fprintf(stderr, "unit log: %s\n", last_log);
}

typedef struct {
  void (*logger)(void*, const char*, int, const char*, const char*, ...);
  void* (*allocateMemory)(size_t, size_t);
  void (*freeMemory)(void*);
  void (*stepFinished)(void*, int);
  void* componentEnvironment;
} Callbacks2;

/* Every function of the FMI 2.0 common and co-simulation interfaces (FMI 2.0 §2.1, §4.2). */
static const char* const required2[] = {"fmi2GetTypesPlatform",
                                        "fmi2GetVersion",
                                        "fmi2SetDebugLogging",
                                        "fmi2Instantiate",
                                        "fmi2FreeInstance",
                                        "fmi2SetupExperiment",
                                        "fmi2EnterInitializationMode",
                                        "fmi2ExitInitializationMode",
                                        "fmi2Terminate",
                                        "fmi2Reset",
                                        "fmi2GetReal",
                                        "fmi2GetInteger",
                                        "fmi2GetBoolean",
                                        "fmi2GetString",
                                        "fmi2SetReal",
                                        "fmi2SetInteger",
                                        "fmi2SetBoolean",
                                        "fmi2SetString",
                                        "fmi2GetFMUstate",
                                        "fmi2SetFMUstate",
                                        "fmi2FreeFMUstate",
                                        "fmi2SerializedFMUstateSize",
                                        "fmi2SerializeFMUstate",
                                        "fmi2DeSerializeFMUstate",
                                        "fmi2GetDirectionalDerivative",
                                        "fmi2SetRealInputDerivatives",
                                        "fmi2GetRealOutputDerivatives",
                                        "fmi2DoStep",
                                        "fmi2CancelStep",
                                        "fmi2GetStatus",
                                        "fmi2GetRealStatus",
                                        "fmi2GetIntegerStatus",
                                        "fmi2GetBooleanStatus",
                                        "fmi2GetStringStatus",
                                        NULL};

/* Every function of the FMI 3.0 C API (FMI 3.0 §2.2): an FMU exports them all, those of the
 * interface types it does not support included. */
static const char* const required3[] = {"fmi3GetVersion",
                                        "fmi3SetDebugLogging",
                                        "fmi3InstantiateModelExchange",
                                        "fmi3InstantiateCoSimulation",
                                        "fmi3InstantiateScheduledExecution",
                                        "fmi3FreeInstance",
                                        "fmi3EnterInitializationMode",
                                        "fmi3ExitInitializationMode",
                                        "fmi3EnterEventMode",
                                        "fmi3Terminate",
                                        "fmi3Reset",
                                        "fmi3GetFloat32",
                                        "fmi3GetFloat64",
                                        "fmi3GetInt8",
                                        "fmi3GetUInt8",
                                        "fmi3GetInt16",
                                        "fmi3GetUInt16",
                                        "fmi3GetInt32",
                                        "fmi3GetUInt32",
                                        "fmi3GetInt64",
                                        "fmi3GetUInt64",
                                        "fmi3GetBoolean",
                                        "fmi3GetString",
                                        "fmi3GetBinary",
                                        "fmi3GetClock",
                                        "fmi3SetFloat32",
                                        "fmi3SetFloat64",
                                        "fmi3SetInt8",
                                        "fmi3SetUInt8",
                                        "fmi3SetInt16",
                                        "fmi3SetUInt16",
                                        "fmi3SetInt32",
                                        "fmi3SetUInt32",
                                        "fmi3SetInt64",
                                        "fmi3SetUInt64",
                                        "fmi3SetBoolean",
                                        "fmi3SetString",
                                        "fmi3SetBinary",
                                        "fmi3SetClock",
                                        "fmi3GetNumberOfVariableDependencies",
                                        "fmi3GetVariableDependencies",
                                        "fmi3GetFMUState",
                                        "fmi3SetFMUState",
                                        "fmi3FreeFMUState",
                                        "fmi3SerializedFMUStateSize",
                                        "fmi3SerializeFMUState",
                                        "fmi3DeserializeFMUState",
                                        "fmi3GetDirectionalDerivative",
                                        "fmi3GetAdjointDerivative",
                                        "fmi3EnterConfigurationMode",
                                        "fmi3ExitConfigurationMode",
                                        "fmi3GetIntervalDecimal",
                                        "fmi3GetIntervalFraction",
                                        "fmi3GetShiftDecimal",
                                        "fmi3GetShiftFraction",
                                        "fmi3SetIntervalDecimal",
                                        "fmi3SetIntervalFraction",
                                        "fmi3SetShiftDecimal",
                                        "fmi3SetShiftFraction",
                                        "fmi3EvaluateDiscreteStates",
                                        "fmi3UpdateDiscreteStates",
                                        "fmi3EnterContinuousTimeMode",
                                        "fmi3CompletedIntegratorStep",
                                        "fmi3SetTime",
                                        "fmi3SetContinuousStates",
                                        "fmi3GetContinuousStateDerivatives",
                                        "fmi3GetEventIndicators",
                                        "fmi3GetContinuousStates",
                                        "fmi3GetNominalsOfContinuousStates",
                                        "fmi3GetNumberOfEventIndicators",
                                        "fmi3GetNumberOfContinuousStates",
                                        "fmi3EnterStepMode",
                                        "fmi3GetOutputDerivatives",
                                        "fmi3DoStep",
                                        "fmi3ActivateModelPartition",
                                        NULL};

typedef struct {
  int fmi;
  void* library;
  const Description* d;
  char resources[4200];
  Callbacks2 callbacks;
  /* FMI 2.0 */
  void* (*instantiate2)(const char*, int, const char*, const char*, const Callbacks2*, int, int);
  int (*setup2)(void*, int, double, double, int, double);
  int (*enter2)(void*);
  int (*set_real2)(void*, const VR*, size_t, const double*);
  int (*set_int2)(void*, const VR*, size_t, const int*);
  int (*set_string2)(void*, const VR*, size_t, const char* const*);
  int (*get_real2)(void*, const VR*, size_t, double*);
  int (*get_int2)(void*, const VR*, size_t, int*);
  int (*do_step2)(void*, double, double, int);
  int (*deser2)(void*, const char*, size_t, void**);
  int (*ser2)(void*, void*, char*, size_t);
  /* FMI 3.0 */
  void* (*instantiate3)(const char*, const char*, const char*, bool, bool, bool, bool, const VR*, size_t,
                        void*, void (*)(void*, int, const char*, const char*), void*);
  int (*enter3)(void*, bool, double, double, bool, double);
  int (*set_real3)(void*, const VR*, size_t, const double*, size_t);
  int (*set_int3)(void*, const VR*, size_t, const int32_t*, size_t);
  int (*set_string3)(void*, const VR*, size_t, const char* const*, size_t);
  int (*get_real3)(void*, const VR*, size_t, double*, size_t);
  int (*get_int3)(void*, const VR*, size_t, int32_t*, size_t);
  int (*do_step3)(void*, double, double, bool, bool*, bool*, bool*, double*);
  int (*deser3)(void*, const uint8_t*, size_t, void**);
  int (*ser3)(void*, void*, uint8_t*, size_t);
  /* the same signature in both versions */
  int (*exit_init)(void*);
  int (*terminate)(void*);
  void (*free_instance)(void*);
  int (*get_state)(void*, void**);
  int (*set_state)(void*, void*);
  int (*free_state)(void*, void**);
  int (*state_size)(void*, void*, size_t*);
  const char* (*token)(void);
} Api;

static void* symbol(Api* a, const char* name) { return dlsym(a->library, name); }

static void load(Api* a, const char* folder) {
  char path[4400];
  const char* platform = a->fmi == 3 ? "x86_64-linux" : "linux64";
  snprintf(path, sizeof path, "%s/binaries/%s/%s.so", folder, platform, a->d->model_identifier);
  a->library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!a->library) {
    fprintf(stderr, "dlopen: %s\n", dlerror());
    die("cannot load the unit's binary");
  }
  for (const char* const* name = a->fmi == 3 ? required3 : required2; *name; ++name)
    check(symbol(a, *name) != NULL, "the binary does not export %s", *name);
    /* The pointers as the standards declare the functions (object-to-function casts through memcpy). */
#define RESOLVE(field, name)                       \
  do {                                             \
    void* s = symbol(a, name);                     \
    if (!s) die("a required function is missing"); \
    memcpy(&a->field, &s, sizeof s);               \
  } while (0)
  if (a->fmi == 2) {
    RESOLVE(instantiate2, "fmi2Instantiate");
    RESOLVE(setup2, "fmi2SetupExperiment");
    RESOLVE(enter2, "fmi2EnterInitializationMode");
    RESOLVE(exit_init, "fmi2ExitInitializationMode");
    RESOLVE(set_real2, "fmi2SetReal");
    RESOLVE(set_int2, "fmi2SetInteger");
    RESOLVE(set_string2, "fmi2SetString");
    RESOLVE(get_real2, "fmi2GetReal");
    RESOLVE(get_int2, "fmi2GetInteger");
    RESOLVE(do_step2, "fmi2DoStep");
    RESOLVE(terminate, "fmi2Terminate");
    RESOLVE(free_instance, "fmi2FreeInstance");
    RESOLVE(get_state, "fmi2GetFMUstate");
    RESOLVE(set_state, "fmi2SetFMUstate");
    RESOLVE(free_state, "fmi2FreeFMUstate");
    RESOLVE(state_size, "fmi2SerializedFMUstateSize");
    RESOLVE(ser2, "fmi2SerializeFMUstate");
    RESOLVE(deser2, "fmi2DeSerializeFMUstate");
  } else {
    RESOLVE(instantiate3, "fmi3InstantiateCoSimulation");
    RESOLVE(enter3, "fmi3EnterInitializationMode");
    RESOLVE(exit_init, "fmi3ExitInitializationMode");
    RESOLVE(set_real3, "fmi3SetFloat64");
    RESOLVE(set_int3, "fmi3SetInt32");
    RESOLVE(set_string3, "fmi3SetString");
    RESOLVE(get_real3, "fmi3GetFloat64");
    RESOLVE(get_int3, "fmi3GetInt32");
    RESOLVE(do_step3, "fmi3DoStep");
    RESOLVE(terminate, "fmi3Terminate");
    RESOLVE(free_instance, "fmi3FreeInstance");
    RESOLVE(get_state, "fmi3GetFMUState");
    RESOLVE(set_state, "fmi3SetFMUState");
    RESOLVE(free_state, "fmi3FreeFMUState");
    RESOLVE(state_size, "fmi3SerializedFMUStateSize");
    RESOLVE(ser3, "fmi3SerializeFMUState");
    RESOLVE(deser3, "fmi3DeserializeFMUState");
  }
  RESOLVE(token, "dutycycle_fmu_instantiation_token");
#undef RESOLVE
  a->callbacks.logger = logger2;
  a->callbacks.allocateMemory = calloc;
  a->callbacks.freeMemory = free;
}

static void* instantiate(Api* a, const char* name, const char* token) {
  if (a->fmi == 2)
    return a->instantiate2(name, 1 /* fmi2CoSimulation */, token, a->resources, &a->callbacks, 0, 0);
  return a->instantiate3(name, token, a->resources, false, false, false, false, NULL, 0, NULL, logger3, NULL);
}

static int set_real(Api* a, void* c, const char* name, double x) {
  VR vr = variable(a->d, name)->vr;
  return a->fmi == 2 ? a->set_real2(c, &vr, 1, &x) : a->set_real3(c, &vr, 1, &x, 1);
}
static int set_string(Api* a, void* c, const char* name, const char* s) {
  VR vr = variable(a->d, name)->vr;
  return a->fmi == 2 ? a->set_string2(c, &vr, 1, &s) : a->set_string3(c, &vr, 1, &s, 1);
}
static int set_int(Api* a, void* c, const char* name, int32_t x) {
  VR vr = variable(a->d, name)->vr;
  int y = x;
  return a->fmi == 2 ? a->set_int2(c, &vr, 1, &y) : a->set_int3(c, &vr, 1, &x, 1);
}
static double get_real(Api* a, void* c, const char* name) {
  VR vr = variable(a->d, name)->vr;
  double x = NAN;
  int s = a->fmi == 2 ? a->get_real2(c, &vr, 1, &x) : a->get_real3(c, &vr, 1, &x, 1);
  check(s == 0, "get %s", name);
  return x;
}
static int32_t get_int(Api* a, void* c, const char* name) {
  VR vr = variable(a->d, name)->vr;
  int32_t x = -1;
  int y = -1;
  int s = a->fmi == 2 ? a->get_int2(c, &vr, 1, &y) : a->get_int3(c, &vr, 1, &x, 1);
  check(s == 0, "get %s", name);
  return a->fmi == 2 ? (int32_t)y : x;
}
static int enter_init(Api* a, void* c, double t0) {
  if (a->fmi == 3) return a->enter3(c, false, 0.0, t0, false, 0.0);
  int s = a->setup2(c, 0, 0.0, t0, 0, 0.0);
  return s != 0 ? s : a->enter2(c);
}
static int do_step(Api* a, void* c, double t, double h) {
  if (a->fmi == 2) return a->do_step2(c, t, h, 0);
  bool event = true, terminate = true, early = true;
  double last = NAN;
  int s = a->do_step3(c, t, h, false, &event, &terminate, &early, &last);
  if (s == 0)
    check(!event && !terminate && !early && last == t + h, "fmi3DoStep's flags and last successful time");
  return s;
}
static int serialize(Api* a, void* c, void* state, unsigned char* bytes, size_t size) {
  return a->fmi == 2 ? a->ser2(c, state, (char*)bytes, size) : a->ser3(c, state, bytes, size);
}
static int deserialize(Api* a, void* c, const unsigned char* bytes, size_t size, void** state) {
  return a->fmi == 2 ? a->deser2(c, (const char*)bytes, size, state) : a->deser3(c, bytes, size, state);
}

/* ---- runs ---------------------------------------------------------------------------------- */

#define SAMPLES 4001 /* 4 s at 1 kHz and the first sample */
#define H 0.001
typedef struct {
  double force, p_A, p_B, u, gamma_R, gamma_L;
  int32_t status;
} Out;

typedef struct {
  const char* model;
  double speed; /* the transient preset drives; the static ones ignore it */
} Preset;

/* Lock to lock and back: beyond the left lock, to beyond the right, back (the rod on the stops
 * at both ends). */
static double angle_at(double t) { return -800.0 * cos(2.0 * 3.14159265358979323846 * t / 4.0); }

static double times[SAMPLES];

static Out outputs(Api* a, void* c) {
  Out o = {get_real(a, c, "force_N"), get_real(a, c, "p_A_bar"),     get_real(a, c, "p_B_bar"),
           get_real(a, c, "u_m"),     get_real(a, c, "gamma_R_deg"), get_real(a, c, "gamma_L_deg"),
           get_int(a, c, "status")};
  return o;
}

/* instantiate → parameters → initialisation (the first sample, at t = 0) */
static void* start(Api* a, const char* name, const Preset* p, double input0) {
  void* c = instantiate(a, name, a->d->token);
  check(c != NULL, "%s: instantiate (%s)", name, last_log);
  if (!c) return NULL;
  check(set_string(a, c, "model", p->model) == 0, "%s: set model", name);
  check(set_real(a, c, "v_m_per_s", p->speed) == 0, "%s: set v_m_per_s", name);
  check(set_real(a, c, "input", input0) == 0, "%s: set input", name);
  check(enter_init(a, c, 0.0) == 0, "%s: enter initialisation", name);
  int s = a->exit_init(c);
  check(s == 0, "%s: exit initialisation (%s)", name, last_log);
  return s == 0 ? c : NULL;
}

static void step_to(Api* a, void* c, int k, double input, Out* o) {
  check(set_real(a, c, "input", input) == 0, "set input");
  check(do_step(a, c, times[k - 1], times[k] - times[k - 1]) == 0, "DoStep %d (%s)", k, last_log);
  *o = outputs(a, c);
}

static void cycle(Api* a, const Preset* p, Out* out) {
  void* c = start(a, p->model, p, angle_at(times[0]));
  if (!c) return;
  out[0] = outputs(a, c);
  COUNT_ALLOCATIONS(1);
  for (int k = 1; k < SAMPLES; ++k) step_to(a, c, k, angle_at(times[k]), &out[k]);
  COUNT_ALLOCATIONS(0);
  check(ALLOCATIONS() == 0, "%s: %lu allocations in %d steps (set input, DoStep, get outputs)", p->model,
        ALLOCATIONS(), SAMPLES - 1);
  check(a->terminate(c) == 0, "terminate");
  a->free_instance(c);
}

static bool same_bits(const Out* x, const Out* y, int n) {
  for (int k = 0; k < n; ++k)
    if (memcmp(&x[k].force, &y[k].force, sizeof(double)) || memcmp(&x[k].p_A, &y[k].p_A, sizeof(double)) ||
        memcmp(&x[k].p_B, &y[k].p_B, sizeof(double)) || memcmp(&x[k].u, &y[k].u, sizeof(double)) ||
        memcmp(&x[k].gamma_R, &y[k].gamma_R, sizeof(double)) ||
        memcmp(&x[k].gamma_L, &y[k].gamma_L, sizeof(double)) || x[k].status != y[k].status)
      return false;
  return true;
}

/* The tools' number format (core/number_format.cpp): fixed decimals, no negative zero. */
static void fixed(char* into, size_t size, double x, int decimals) {
  snprintf(into, size, "%.*f", decimals, x);
  if (into[0] == '-' && strspn(into + 1, "0.") == strlen(into + 1)) memmove(into, into + 1, strlen(into));
}

/* dutycycle-gen --stream over the same samples (as %.17g text: the same doubles). */
static void against_stream(const char* folder, const char* gen, const Preset* p, const Out* out) {
  char log[4400], result[4400], command[16384];
  snprintf(log, sizeof log, "%s/%s.csv", folder, p->model);
  snprintf(result, sizeof result, "%s/%s.out", folder, p->model);
  FILE* f = fopen(log, "w");
  fprintf(f, "t_s,wheel_angle_deg%s\n", p->speed != 0.0 ? ",v_m_per_s" : "");
  for (int k = 0; k < SAMPLES; ++k) {
    if (p->speed != 0.0)
      fprintf(f, "%.17g,%.17g,%.17g\n", times[k], angle_at(times[k]), p->speed);
    else
      fprintf(f, "%.17g,%.17g\n", times[k], angle_at(times[k]));
  }
  fclose(f);
  snprintf(
      command, sizeof command,
      "'%s' --stream --soil fertile-loam --tractor t4-75-4rm --bench paper-platform --model %s < '%s' > '%s'",
      gen, p->model, log, result);
  check(system(command) == 0, "%s: dutycycle-gen --stream ran", p->model);
  f = fopen(result, "r");
  if (!f) die("no output from dutycycle-gen");
  static char line[8192];
  int col_force = -1, col_p = -1, col_valve = -1, col_u = -1, col_gR = -1, col_gL = -1, row = 0, equal = 0,
      first = -1;
  char first_text[512] = "";
  while (fgets(line, sizeof line, f)) {
    if (line[0] == '#') continue;
    line[strcspn(line, "\r\n")] = 0;
    char* fields[64];
    int n = 0;
    for (char* s = strtok(line, ","); s && n < 64; s = strtok(NULL, ",")) fields[n++] = s;
    if (col_force < 0) {
      for (int i = 0; i < n; ++i) {
        if (strcmp(fields[i], "force_N") == 0) col_force = i;
        if (strcmp(fields[i], "delta_p_bar") == 0) col_p = i;
        if (strcmp(fields[i], "valve") == 0) col_valve = i;
        if (strcmp(fields[i], "u_m") == 0) col_u = i;
        if (strcmp(fields[i], "gamma_R_deg") == 0) col_gR = i;
        if (strcmp(fields[i], "gamma_L_deg") == 0) col_gL = i;
      }
      if (col_force < 0 || col_p < 0 || col_valve < 0 || col_u < 0 || col_gR < 0 || col_gL < 0)
        die("dutycycle-gen's header lacks a column");
      continue;
    }
    if (row >= SAMPLES) break;
    const Out* o = &out[row];
    char force[64], p_text[64], u[64], gR[64], gL[64];
    fixed(force, sizeof force, o->force, 6); /* the tool prints 1e-6 N, 1e-6 bar, 1e-9 m */
    const bool valve_B = fields[col_valve][0] == 'B';
    fixed(p_text, sizeof p_text, valve_B ? o->p_B : o->p_A, 6);
    fixed(u, sizeof u, o->u, 9);
    fixed(gR, sizeof gR, o->gamma_R, 6); /* and 1e-6 deg */
    fixed(gL, sizeof gL, o->gamma_L, 6);
    const bool ok = strcmp(force, fields[col_force]) == 0 && strcmp(p_text, fields[col_p]) == 0 &&
                    strcmp(u, fields[col_u]) == 0 && strcmp(gR, fields[col_gR]) == 0 &&
                    strcmp(gL, fields[col_gL]) == 0 && ((o->status & 0x20) != 0) == valve_B &&
                    (valve_B ? o->p_A == 0.0 : o->p_B == 0.0);
    equal += ok;
    if (!ok && first < 0) {
      first = row;
      snprintf(first_text, sizeof first_text,
               "unit %s N %s bar %s m %s/%s deg, tool %s N %s bar %s m %s/%s deg", force, p_text, u, gR, gL,
               fields[col_force], fields[col_p], fields[col_u], fields[col_gR], fields[col_gL]);
    }
    ++row;
  }
  fclose(f);
  check(row == SAMPLES, "%s: dutycycle-gen answered %d of %d samples", p->model, row, SAMPLES);
  check(equal == SAMPLES,
        "%s: %d of %d samples equal dutycycle-gen --stream's printed values; first at %d: %s", p->model,
        equal, SAMPLES, first, first_text);
}

/* Two instances stepped in turn: each gives the bits it gives alone. */
static void side_by_side(Api* a, const Preset* p, const Out* alone) {
  static Out held_alone[SAMPLES], first[SAMPLES], second[SAMPLES];
  /* the second holds the wheel at 300 deg */
  void* c = start(a, "held", p, 300.0);
  if (!c) return;
  held_alone[0] = outputs(a, c);
  for (int k = 1; k < SAMPLES; ++k) step_to(a, c, k, 300.0, &held_alone[k]);
  a->free_instance(c);
  void* x = start(a, "first", p, angle_at(times[0]));
  void* y = start(a, "second", p, 300.0);
  if (!x || !y) return;
  first[0] = outputs(a, x);
  second[0] = outputs(a, y);
  for (int k = 1; k < SAMPLES; ++k) {
    step_to(a, x, k, angle_at(times[k]), &first[k]);
    step_to(a, y, k, 300.0, &second[k]);
  }
  check(same_bits(first, alone, SAMPLES), "%s: the first of two instances gives its bits alone", p->model);
  check(same_bits(second, held_alone, SAMPLES), "%s: the second of two instances gives its bits alone",
        p->model);
  check(held_alone[SAMPLES - 1].force != alone[SAMPLES - 1].force,
        "%s: the two runs differ (the check can fail)", p->model);
  a->free_instance(x);
  a->free_instance(y);
}

/* A state got at mid-cycle and set again replays the rest bit for bit; so does one serialised
 * and deserialised. */
static void replay(Api* a, const Preset* p, const Out* alone) {
  static Out again[SAMPLES];
  const int mid = SAMPLES / 2;
  void* c = start(a, "replay", p, angle_at(times[0]));
  if (!c) return;
  again[0] = outputs(a, c);
  for (int k = 1; k <= mid; ++k) step_to(a, c, k, angle_at(times[k]), &again[k]);
  void* state = NULL;
  check(a->get_state(c, &state) == 0 && state, "%s: get the state (%s)", p->model, last_log);
  void* first_state = state;
  COUNT_ALLOCATIONS(1);
  check(a->get_state(c, &state) == 0 && state == first_state, "%s: get the state again, into the same",
        p->model);
  COUNT_ALLOCATIONS(0);
  check(ALLOCATIONS() == 0, "%s: getting into an existing state allocates nothing (%lu)", p->model,
        ALLOCATIONS());
  size_t size = 0;
  check(a->state_size(c, state, &size) == 0 && size > 0, "%s: the serialised state's size", p->model);
  unsigned char* bytes = malloc(size);
  check(serialize(a, c, state, bytes, size) == 0, "%s: serialise the state", p->model);
  for (int pass = 0; pass < 3; ++pass) {
    if (pass == 1) {
      /* the serialised state, deserialised into a new state object */
      void* restored = NULL;
      check(deserialize(a, c, bytes, size, &restored) == 0 && restored, "%s: deserialise (%s)", p->model,
            last_log);
      a->free_state(c, &state);
      state = restored;
    }
    if (pass == 2) {
      /* a corrupted state is refused with a message, the unit unharmed */
      void* broken = NULL;
      last_log[0] = 0;
      check(deserialize(a, c, bytes, size - 1, &broken) != 0 && broken == NULL && last_log[0],
            "%s: a truncated state is refused with a message", p->model);
      /* Into an instance only instantiated (FMI allows DeSerialize/SetFMUstate there: an
       * importer restoring a saved run, as the reference units' fmusim does with
       * --initial-fmu-state-file, skipping initialisation): it becomes the unit the state was
       * got from, its preset and speed too (the new one's are the defaults, paper at rest), and
       * replays the rest bit for bit. */
      void* fresh = instantiate(a, "restored", a->d->token);
      void* into = NULL;
      check(fresh && deserialize(a, fresh, bytes, size, &into) == 0 && into,
            "%s: deserialise into an instance not initialised (%s)", p->model, last_log);
      if (fresh && into) {
        static Out rest[SAMPLES];
        check(a->set_state(fresh, into) == 0, "%s: set the state before initialisation (%s)", p->model,
              last_log);
        for (int k = mid + 1; k < SAMPLES; ++k) step_to(a, fresh, k, angle_at(times[k]), &rest[k]);
        check(same_bits(rest + mid + 1, alone + mid + 1, SAMPLES - mid - 1),
              "%s: restored without initialisation, the rest of the cycle replays bit for bit", p->model);
        a->free_state(fresh, &into);
      }
      if (fresh) a->free_instance(fresh);
      /* Pointers that are not states are refused with a message, not dereferenced as ones: the
       * state itself where FreeFMUstate wants its address (as fmusim up to v0.0.39 passes it),
       * any other memory to SetFMUstate; the state survives both, and freeing NULL is nothing. */
      last_log[0] = 0;
      check(a->free_state(c, (void**)state) != 0 && last_log[0],
            "%s: FreeFMUstate given the state instead of its address is refused with a message (%s)",
            p->model, last_log);
      double not_a_state[8] = {0};
      last_log[0] = 0;
      check(a->set_state(c, not_a_state) != 0 && last_log[0],
            "%s: SetFMUstate of memory that is no state is refused with a message", p->model);
      check(a->set_state(c, state) == 0, "%s: the state is set after both (%s)", p->model, last_log);
      void* none = NULL;
      check(a->free_state(c, &none) == 0 && none == NULL, "%s: freeing a NULL state is nothing", p->model);
      break;
    }
    COUNT_ALLOCATIONS(1);
    check(a->set_state(c, state) == 0, "%s: set the state (%s)", p->model, last_log);
    COUNT_ALLOCATIONS(0);
    check(ALLOCATIONS() == 0, "%s: setting a state allocates nothing (%lu)", p->model, ALLOCATIONS());
    for (int k = mid + 1; k < SAMPLES; ++k) step_to(a, c, k, angle_at(times[k]), &again[k]);
    check(same_bits(again + mid + 1, alone + mid + 1, SAMPLES - mid - 1),
          "%s: pass %d: the rest of the cycle replays bit for bit", p->model, pass);
  }
  a->free_state(c, &state);
  free(bytes);
  a->free_instance(c);
}

/* Bad parameters: ExitInitializationMode fails, the logger says why; no crash. */
static void bad_parameters(Api* a) {
  struct {
    const char* name;
    const char* value;
    double number;
    const char* says;
  } cases[] = {{"soil", "no-such-soil", 0, "no-such-soil"},
               {"model", "bogus", 0, "model"},
               {"soil", "relative/path.json", 0, "absolute path"},
               {"wheel_load_N", NULL, -5.0, "wheel_load_N"}};
  for (size_t i = 0; i < sizeof cases / sizeof *cases; ++i) {
    void* c = instantiate(a, "bad", a->d->token);
    if (!c) continue;
    if (cases[i].value)
      set_string(a, c, cases[i].name, cases[i].value);
    else
      set_real(a, c, cases[i].name, cases[i].number);
    last_log[0] = 0;
    check(enter_init(a, c, 0.0) == 0, "bad %s: enter initialisation", cases[i].name);
    const int s = a->exit_init(c);
    check(s >= 3 && strstr(last_log, cases[i].says) != NULL,
          "bad %s: exit initialisation fails (status %d) naming %s, logged \"%s\"", cases[i].name, s,
          cases[i].says, last_log);
    /* and the unit refuses to step, without a crash */
    check(do_step(a, c, 0.0, H) >= 3, "bad %s: no step without initialisation", cases[i].name);
    a->free_instance(c);
  }
  void* c = instantiate(a, "bad", a->d->token);
  if (c) {
    check(set_int(a, c, "input_kind", 7) == 0, "set input_kind");
    last_log[0] = 0;
    enter_init(a, c, 0.0);
    check(a->exit_init(c) >= 3 && strstr(last_log, "input_kind") != NULL,
          "bad input_kind: refused, logged \"%s\"", last_log);
    a->free_instance(c);
  }
  last_log[0] = 0;
  char wrong[160];
  snprintf(wrong, sizeof wrong, "%s", a->d->token);
  wrong[1] = wrong[1] == '0' ? '1' : '0';
  check(instantiate(a, "wrong-token", wrong) == NULL && last_log[0],
        "a wrong GUID / instantiationToken is refused");
}

int main(int argc, char** argv) {
  if (argc != 4) die("usage: fmu_importer_test UNIT.fmu 2|3 DUTYCYCLE_GEN");
  static Description d;
  Api a;
  memset(&a, 0, sizeof a);
  a.fmi = d.fmi = atoi(argv[2]);
  a.d = &d;
  char folder[] = "/tmp/fmu_importer_XXXXXX";
  if (!mkdtemp(folder)) die("no temporary folder");
  unzip_unit(argv[1], folder);
  char path[4400];
  snprintf(path, sizeof path, "%s/modelDescription.xml", folder);
  read_description(path, &d);
  check_description(&d);
  /* FMI 2.0: a file URI of the resources folder; FMI 3.0: its absolute path with a separator. */
  if (a.fmi == 2)
    snprintf(a.resources, sizeof a.resources, "file://%s/resources", folder);
  else
    snprintf(a.resources, sizeof a.resources, "%s/resources/", folder);
  load(&a, folder);
  check(strcmp(a.token(), d.token) == 0, "the binary's token %s is the description's %s", a.token(), d.token);

  times[0] = 0.0;
  for (int k = 1; k < SAMPLES; ++k) times[k] = times[k - 1] + H; /* as an importer adds its steps */
  const Preset presets[] = {{"paper", 0.0}, {"extended", 0.0}, {"transient", 2.0}};
  static Out out[SAMPLES];
  for (size_t i = 0; i < sizeof presets / sizeof *presets; ++i) {
    memset(out, 0, sizeof out);
    cycle(&a, &presets[i], out);
    against_stream(folder, argv[3], &presets[i], out);
    if (i != 1) side_by_side(&a, &presets[i], out); /* the static presets share their code path */
    replay(&a, &presets[i], out);
  }
  /* Variable communication steps (canHandleVariableCommunicationStepSize): 0.5 ms and 1.5 ms in
   * turn, the transient preset (whose fields advance by the step), against --stream fed the same
   * times. */
  for (int k = 1; k < SAMPLES; ++k) times[k] = times[k - 1] + (k % 2 ? 0.5e-3 : 1.5e-3);
  memset(out, 0, sizeof out);
  cycle(&a, &presets[2], out);
  against_stream(folder, argv[3], &presets[2], out);
  /* A step size that is not positive, or a communication point that is not the unit's time, is
   * refused with a message. */
  {
    void* c = start(&a, "steps", &presets[0], 0.0);
    if (c) {
      last_log[0] = 0;
      check(do_step(&a, c, 0.0, 0.0) >= 3 && last_log[0], "DoStep with h = 0 is refused");
      check(do_step(&a, c, 0.0, -1e-3) >= 3, "DoStep with h < 0 is refused");
      check(do_step(&a, c, 5.0, 1e-3) >= 3, "DoStep from another time than the unit's is refused");
      check(do_step(&a, c, 0.0, 1e-3) == 0, "and a good step still works after them");
      a.free_instance(c);
    }
  }
  bad_parameters(&a);
  dlclose(a.library);
  char command[4200];
  snprintf(command, sizeof command, "rm -rf '%s'", folder);
  if (system(command) != 0) fprintf(stderr, "note: %s left behind\n", folder);
  printf("fmu_importer_test FMI %d: %d checks, %d failures\n", a.fmi, checks, failures);
  return failures ? 1 : 0;
}
