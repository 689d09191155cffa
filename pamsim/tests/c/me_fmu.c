/* Small FMI 2.0 Model Exchange FMUs for pamsim's tests (test doubles of the Reference FMUs' models,
 * written for this project). One source, one model per build: compile with -DMODEL_<NAME>, e.g.
 *   cc -shared -fPIC -DMODEL_BOUNCINGBALL -Ifmi-import/c pamsim/tests/c/me_fmu.c -o bouncingball.so
 * Models (value references in each tests/c/<model>.xml):
 *   BOUNCINGBALL  h' = v, v' = g; state event at h = 0 (indicator h): v := -e v, h := 0+ (a state
 *                 reset); below v_min the ball rests (v := 0, g := 0). h (1), der(h) (2), v (3),
 *                 der(v) (4), g (5), e (6), v_min (7).
 *   VANDERPOL     x0' = x1, x1' = mu (1 - x0²) x1 - x0: x0 (1), der(x0) (2), x1 (3), der(x1) (4),
 *                 mu (5); stiff for mu large.
 *   TIMER         a time event every `period` (vr 1) counts `ticks` (vr 2, Integer), and a state
 *                 x' = 1 (vr 3, der 4) reset to 0 at each tick; terminateSimulation once ticks
 *                 reaches `limit` (vr 5, Integer).
 * Every FMI 2.0 common and Model Exchange function is exported (FMPy binds them all); those the
 * models do not support return fmi2Error with a logged message.
 */
#include <float.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2_abi.h"

#define N 16

/* The standard's field order of fmi2EventInfo. */
typedef struct {
    fmi2Boolean newDiscreteStatesNeeded;
    fmi2Boolean terminateSimulation;
    fmi2Boolean nominalsOfContinuousStatesChanged;
    fmi2Boolean valuesOfContinuousStatesChanged;
    fmi2Boolean nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

typedef struct {
    fmi2CallbackFunctions callbacks;
    char *name;
    double time;
    double r[N];
    int i[N];
} Instance;

#define LOG(inst, status, category, ...) \
    do { if ((inst)->callbacks.logger) (inst)->callbacks.logger((inst)->callbacks.componentEnvironment, (inst)->name, status, category, __VA_ARGS__); } while (0)

/* ---- model-specific parts: states (vr of x, vr of der x), indicators, event update ---- */
#if defined(MODEL_BOUNCINGBALL)
#define GUID "{pamsim-test-bouncingball}"
#define NX 2
#define NZ 1
static const int STATE_VR[NX] = {1, 3};
static void model_start(Instance *m) { m->r[1] = 1.0; m->r[3] = 0.0; m->r[5] = -9.81; m->r[6] = 0.7; m->r[7] = 0.1; }
static void model_derivatives(Instance *m) { m->r[2] = m->r[3]; m->r[4] = m->r[5]; }
static void model_indicators(Instance *m, double *z) {
    /* A resting ball has no event (the Reference FMU's choice too). */
    z[0] = (m->r[1] == 0.0 && m->r[3] == 0.0) ? 1.0 : m->r[1];
}
static void model_event(Instance *m, fmi2EventInfo *info) {
    if (m->r[1] <= 0.0 && m->r[3] < 0.0) {
        m->r[1] = DBL_MIN;
        m->r[3] = -m->r[6] * m->r[3];
        if (m->r[3] < m->r[7]) {
            m->r[1] = 0.0;
            m->r[3] = 0.0;
            m->r[5] = 0.0;
        }
        info->valuesOfContinuousStatesChanged = fmi2True;
    }
}
#elif defined(MODEL_VANDERPOL)
#define GUID "{pamsim-test-vanderpol}"
#define NX 2
#define NZ 0
static const int STATE_VR[NX] = {1, 3};
static void model_start(Instance *m) { m->r[1] = 2.0; m->r[3] = 0.0; m->r[5] = 1.0; }
static void model_derivatives(Instance *m) {
    m->r[2] = m->r[3];
    m->r[4] = m->r[5] * (1.0 - m->r[1] * m->r[1]) * m->r[3] - m->r[1];
}
static void model_indicators(Instance *m, double *z) { (void)m; (void)z; }
static void model_event(Instance *m, fmi2EventInfo *info) { (void)m; (void)info; }
#elif defined(MODEL_TIMER)
#define GUID "{pamsim-test-timer}"
#define NX 1
#define NZ 0
static const int STATE_VR[NX] = {3};
static void model_start(Instance *m) { m->r[1] = 0.25; m->i[2] = 0; m->r[3] = 0.0; m->i[5] = 1000; }
static void model_derivatives(Instance *m) { m->r[4] = 1.0; }
static void model_indicators(Instance *m, double *z) { (void)m; (void)z; }
static void model_event(Instance *m, fmi2EventInfo *info) {
    double next = (m->i[2] + 1) * m->r[1];
    if (m->time >= next - 1e-12) {
        m->i[2] += 1;
        m->r[3] = 0.0;
        info->valuesOfContinuousStatesChanged = fmi2True;
        next = (m->i[2] + 1) * m->r[1];
    }
    info->nextEventTimeDefined = fmi2True;
    info->nextEventTime = next;
    if (m->i[2] >= m->i[5]) info->terminateSimulation = fmi2True;
}
#else
#error "define MODEL_BOUNCINGBALL, MODEL_VANDERPOL or MODEL_TIMER"
#endif

static fmi2Status bad_vr(Instance *m, fmi2ValueReference vr) {
    LOG(m, fmi2Error, "logStatusError", "unknown value reference %u", vr);
    return fmi2Error;
}

static fmi2Status unsupported(fmi2Component c, const char *what) {
    Instance *m = c;
    if (m) LOG(m, fmi2Error, "logStatusError", "%s is not supported", what);
    return fmi2Error;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *callbacks, fmi2Boolean visible, fmi2Boolean logging) {
    Instance *m;
    (void)resources; (void)visible; (void)logging;
    if (type != fmi2ModelExchange || !guid || strcmp(guid, GUID) != 0) return NULL;
    m = calloc(1, sizeof *m);
    if (!m) return NULL;
    m->callbacks = *callbacks;
    m->name = malloc(strlen(name) + 1);
    strcpy(m->name, name);
    model_start(m);
    return m;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *m = c;
    if (!m) return;
    free(m->name);
    free(m);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String *categories) {
    (void)c; (void)on; (void)n; (void)categories;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance,
                               fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop) {
    Instance *m = c;
    (void)tolerance_defined; (void)tolerance; (void)stop_defined; (void)stop;
    m->time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { model_derivatives(c); return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { Instance *m = c; model_start(m); m->time = 0; return fmi2OK; }

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    Instance *m = c;
    size_t k;
    model_derivatives(m);
    for (k = 0; k < n; k++) {
        if (vr[k] >= N) return bad_vr(m, vr[k]);
        value[k] = vr[k] == 0 ? m->time : m->r[vr[k]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
    Instance *m = c;
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] == 0 || vr[k] >= N) return bad_vr(m, vr[k]);
        m->r[vr[k]] = value[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
    Instance *m = c;
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] >= N) return bad_vr(m, vr[k]);
        value[k] = m->i[vr[k]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]) {
    Instance *m = c;
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] >= N) return bad_vr(m, vr[k]);
        m->i[vr[k]] = value[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
    (void)vr; (void)value;
    return n == 0 ? fmi2OK : unsupported(c, "fmi2GetBoolean");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) {
    (void)vr; (void)value;
    return n == 0 ? fmi2OK : unsupported(c, "fmi2SetBoolean");
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
    (void)vr; (void)value;
    return n == 0 ? fmi2OK : unsupported(c, "fmi2GetString");
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
    (void)vr; (void)value;
    return n == 0 ? fmi2OK : unsupported(c, "fmi2SetString");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return unsupported(c, "fmi2GetFMUstate"); }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)s; return unsupported(c, "fmi2SetFMUstate"); }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return unsupported(c, "fmi2FreeFMUstate"); }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)s; (void)n; return unsupported(c, "fmi2SerializedFMUstateSize"); }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)s; (void)b; (void)n; return unsupported(c, "fmi2SerializeFMUstate"); }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)s; (void)b; (void)n; return unsupported(c, "fmi2DeSerializeFMUstate"); }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real du[], fmi2Real dz[]) {
    (void)u; (void)nu; (void)z; (void)nz; (void)du; (void)dz;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}

/* ---- Model Exchange ---- */
fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    Instance *m = c;
    memset(info, 0, sizeof *info);
    model_event(m, info);
    model_derivatives(m);
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean no_set_prior, fmi2Boolean *enter_event,
                                       fmi2Boolean *terminate) {
    (void)c; (void)no_set_prior;
    *enter_event = fmi2False;
    *terminate = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) { ((Instance *)c)->time = time; return fmi2OK; }

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Instance *m = c;
    size_t k;
    if (nx != NX) return unsupported(c, "a state vector of this length");
    for (k = 0; k < nx; k++) m->r[STATE_VR[k]] = x[k];
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t nx) {
    Instance *m = c;
    size_t k;
    if (nx != NX) return unsupported(c, "a derivative vector of this length");
    model_derivatives(m);
    for (k = 0; k < nx; k++) dx[k] = m->r[STATE_VR[k] + 1];
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t nz) {
    double all[NZ + 1];
    size_t k;
    if (nz != NZ) return unsupported(c, "an event indicator vector of this length");
    model_indicators(c, all);
    for (k = 0; k < nz; k++) z[k] = all[k];
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Instance *m = c;
    size_t k;
    if (nx != NX) return unsupported(c, "a state vector of this length");
    for (k = 0; k < nx; k++) x[k] = m->r[STATE_VR[k]];
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    size_t k;
    if (nx != NX) return unsupported(c, "a nominal vector of this length");
    for (k = 0; k < nx; k++) x[k] = 1.0;
    return fmi2OK;
}

/* Co-Simulation functions are absent: these are Model Exchange only FMUs. */
