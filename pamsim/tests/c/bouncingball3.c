/* An FMI 3.0 Model Exchange test FMU for pamsim (issue 16), written for these tests: the
 * BouncingBall of tests/c/me_fmu.c (a double of the Reference FMU) in FMI 3.0, Model Exchange only.
 * h' = v, v' = g; state event at h = 0 (event indicator h): v := -e v, h := 0+ (a state reset);
 * below v_min the ball rests (v := 0, g := 0). Value references (bouncingball3.xml): time (0),
 * h (1), der(h) (2), v (3), der(v) (4), g (5), e (6), v_min (7). The FMI 3.0 types it needs are
 * declared here (FMI 3.0 section 2.2). */
#include <float.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void (*fmi3LogMessageCallback)(void *env, fmi3Status status, const char *category, const char *message);
#define TOKEN "{pamsim-test-bouncingball3}"
#define NX 2

typedef struct {
    void *env;
    fmi3LogMessageCallback log;
    double time;
    double r[8];
} Instance;

static const int STATE_VR[NX] = {1, 3};

static void start_values(Instance *m) {
    m->r[1] = 1.0; m->r[3] = 0.0; m->r[5] = -9.81; m->r[6] = 0.7; m->r[7] = 0.1;
}
static void derivatives(Instance *m) { m->r[2] = m->r[3]; m->r[4] = m->r[5]; }

static fmi3Status bad(Instance *m, const char *why) {
    if (m && m->log) m->log(m->env, fmi3Error, "logStatusError", why);
    return fmi3Error;
}

const char *fmi3GetVersion(void) { return "3.0"; }

void *fmi3InstantiateModelExchange(const char *name, const char *token, const char *resources, bool visible,
                                   bool logging, void *env, fmi3LogMessageCallback log) {
    Instance *m;
    (void)name; (void)resources; (void)visible; (void)logging;
    if (!token || strcmp(token, TOKEN) != 0) return NULL;
    m = calloc(1, sizeof *m);
    m->env = env; m->log = log;
    start_values(m);
    return m;
}
void fmi3FreeInstance(void *c) { free(c); }
fmi3Status fmi3SetDebugLogging(void *c, bool on, size_t n, const char *const categories[]) {
    (void)c; (void)on; (void)n; (void)categories;
    return fmi3OK;
}
fmi3Status fmi3EnterInitializationMode(void *c, bool tol_defined, double tol, double start, bool stop_defined, double stop) {
    (void)tol_defined; (void)tol; (void)stop_defined; (void)stop;
    ((Instance *)c)->time = start;
    return fmi3OK;
}
fmi3Status fmi3ExitInitializationMode(void *c) { derivatives(c); return fmi3OK; }
fmi3Status fmi3Terminate(void *c) { (void)c; return fmi3OK; }
fmi3Status fmi3Reset(void *c) { Instance *m = c; start_values(m); m->time = 0; return fmi3OK; }

fmi3Status fmi3GetFloat64(void *c, const unsigned *vr, size_t n, double *v, size_t nv) {
    Instance *m = c;
    if (n != nv) return bad(m, "fmi3GetFloat64: nValues is not nValueReferences");
    derivatives(m);
    for (size_t k = 0; k < n; k++) {
        if (vr[k] > 7) return bad(m, "fmi3GetFloat64: unknown value reference");
        v[k] = vr[k] == 0 ? m->time : m->r[vr[k]];
    }
    return fmi3OK;
}
fmi3Status fmi3SetFloat64(void *c, const unsigned *vr, size_t n, const double *v, size_t nv) {
    Instance *m = c;
    if (n != nv) return bad(m, "fmi3SetFloat64: nValues is not nValueReferences");
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == 0 || vr[k] > 7) return bad(m, "fmi3SetFloat64: unknown value reference");
        m->r[vr[k]] = v[k];
    }
    return fmi3OK;
}

fmi3Status fmi3EnterEventMode(void *c) { (void)c; return fmi3OK; }
fmi3Status fmi3UpdateDiscreteStates(void *c, bool *need_update, bool *terminate, bool *nominals_changed,
                                    bool *values_changed, bool *next_defined, double *next) {
    Instance *m = c;
    *need_update = false; *terminate = false; *nominals_changed = false; *values_changed = false;
    *next_defined = false; *next = 0.0;
    if (m->r[1] <= 0.0 && m->r[3] < 0.0) {
        m->r[1] = DBL_MIN;
        m->r[3] = -m->r[6] * m->r[3];
        if (m->r[3] < m->r[7]) { m->r[1] = 0.0; m->r[3] = 0.0; m->r[5] = 0.0; }
        *values_changed = true;
    }
    derivatives(m);
    return fmi3OK;
}
fmi3Status fmi3EnterContinuousTimeMode(void *c) { (void)c; return fmi3OK; }
fmi3Status fmi3CompletedIntegratorStep(void *c, bool no_prior, bool *enter_event, bool *terminate) {
    (void)c; (void)no_prior;
    *enter_event = false; *terminate = false;
    return fmi3OK;
}
fmi3Status fmi3SetTime(void *c, double time) { ((Instance *)c)->time = time; return fmi3OK; }
fmi3Status fmi3SetContinuousStates(void *c, const double x[], size_t nx) {
    Instance *m = c;
    if (nx != NX) return bad(m, "fmi3SetContinuousStates: wrong length");
    for (size_t k = 0; k < nx; k++) m->r[STATE_VR[k]] = x[k];
    return fmi3OK;
}
fmi3Status fmi3GetContinuousStateDerivatives(void *c, double dx[], size_t nx) {
    Instance *m = c;
    if (nx != NX) return bad(m, "fmi3GetContinuousStateDerivatives: wrong length");
    derivatives(m);
    for (size_t k = 0; k < nx; k++) dx[k] = m->r[STATE_VR[k] + 1];
    return fmi3OK;
}
fmi3Status fmi3GetEventIndicators(void *c, double z[], size_t nz) {
    Instance *m = c;
    if (nz != 1) return bad(m, "fmi3GetEventIndicators: wrong length");
    /* A resting ball has no event (the Reference FMU's choice too). */
    z[0] = (m->r[1] == 0.0 && m->r[3] == 0.0) ? 1.0 : m->r[1];
    return fmi3OK;
}
fmi3Status fmi3GetContinuousStates(void *c, double x[], size_t nx) {
    Instance *m = c;
    if (nx != NX) return bad(m, "fmi3GetContinuousStates: wrong length");
    for (size_t k = 0; k < nx; k++) x[k] = m->r[STATE_VR[k]];
    return fmi3OK;
}
fmi3Status fmi3GetNominalsOfContinuousStates(void *c, double x[], size_t nx) {
    if (nx != NX) return bad(c, "fmi3GetNominalsOfContinuousStates: wrong length");
    for (size_t k = 0; k < nx; k++) x[k] = 1.0;
    return fmi3OK;
}
fmi3Status fmi3GetNumberOfEventIndicators(void *c, size_t *n) { (void)c; *n = 1; return fmi3OK; }
fmi3Status fmi3GetNumberOfContinuousStates(void *c, size_t *n) { (void)c; *n = NX; return fmi3OK; }

/* Every other FMI 3.0 function (FMPy binds them all when it loads the library): not supported,
 * fmi3Error logged (instantiation of another interface: NULL). The arguments after the instance
 * are not read. */
void *fmi3InstantiateCoSimulation(void) { return NULL; }
void *fmi3InstantiateScheduledExecution(void) { return NULL; }
#define UNSUPPORTED(name) \
    fmi3Status name(void *c) { return bad(c, #name " is not supported"); }
UNSUPPORTED(fmi3ActivateModelPartition)
UNSUPPORTED(fmi3DeserializeFMUState)
UNSUPPORTED(fmi3DoStep)
UNSUPPORTED(fmi3EnterConfigurationMode)
UNSUPPORTED(fmi3EnterStepMode)
UNSUPPORTED(fmi3EvaluateDiscreteStates)
UNSUPPORTED(fmi3ExitConfigurationMode)
UNSUPPORTED(fmi3FreeFMUState)
UNSUPPORTED(fmi3GetAdjointDerivative)
UNSUPPORTED(fmi3GetBinary)
UNSUPPORTED(fmi3GetBoolean)
UNSUPPORTED(fmi3GetClock)
UNSUPPORTED(fmi3GetDirectionalDerivative)
UNSUPPORTED(fmi3GetFMUState)
UNSUPPORTED(fmi3GetFloat32)
UNSUPPORTED(fmi3GetInt16)
UNSUPPORTED(fmi3GetInt32)
UNSUPPORTED(fmi3GetInt64)
UNSUPPORTED(fmi3GetInt8)
UNSUPPORTED(fmi3GetIntervalDecimal)
UNSUPPORTED(fmi3GetIntervalFraction)
UNSUPPORTED(fmi3GetNumberOfVariableDependencies)
UNSUPPORTED(fmi3GetOutputDerivatives)
UNSUPPORTED(fmi3GetShiftDecimal)
UNSUPPORTED(fmi3GetShiftFraction)
UNSUPPORTED(fmi3GetString)
UNSUPPORTED(fmi3GetUInt16)
UNSUPPORTED(fmi3GetUInt32)
UNSUPPORTED(fmi3GetUInt64)
UNSUPPORTED(fmi3GetUInt8)
UNSUPPORTED(fmi3GetVariableDependencies)
UNSUPPORTED(fmi3SerializeFMUState)
UNSUPPORTED(fmi3SerializedFMUStateSize)
UNSUPPORTED(fmi3SetBinary)
UNSUPPORTED(fmi3SetBoolean)
UNSUPPORTED(fmi3SetClock)
UNSUPPORTED(fmi3SetFMUState)
UNSUPPORTED(fmi3SetFloat32)
UNSUPPORTED(fmi3SetInt16)
UNSUPPORTED(fmi3SetInt32)
UNSUPPORTED(fmi3SetInt64)
UNSUPPORTED(fmi3SetInt8)
UNSUPPORTED(fmi3SetIntervalDecimal)
UNSUPPORTED(fmi3SetIntervalFraction)
UNSUPPORTED(fmi3SetShiftDecimal)
UNSUPPORTED(fmi3SetShiftFraction)
UNSUPPORTED(fmi3SetString)
UNSUPPORTED(fmi3SetUInt16)
UNSUPPORTED(fmi3SetUInt32)
UNSUPPORTED(fmi3SetUInt64)
UNSUPPORTED(fmi3SetUInt8)
