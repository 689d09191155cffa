/* Small FMI 2.0 Co-Simulation FMUs for pamsim's tests, written independently of the project's own
 * FMU glue. One source, one model per build: compile with -DMODEL_<NAME>, e.g.
 *   cc -shared -fPIC -DMODEL_FEEDTHROUGH -Itests/c tests/c/test_fmu.c -o feedthrough.so
 * Models (value references in each tests/c/<model>.xml):
 *   FEEDTHROUGH  Real/Integer/Boolean/String inputs copied to outputs (vr 1->2, 3->4, 5->6, 7->8)
 *   RESOURCE     reads resources/data.txt at instantiation: output `value` (vr 1) = the number in it
 *   DISCARD      doStep returns fmi2Discard when the step would pass parameter `x` (vr 1); `t` (vr 2)
 *   ERROR        doStep logs "deliberate failure at t=..." and returns fmi2Error once t >= `at` (vr 1);
 *                with `at` < 0 already fmi2ExitInitializationMode fails
 *   NOSTATE      feedthrough of one Real (vr 1->2) with canGetAndSetFMUstate="false"
 *   INTEGRATOR   y' = u by explicit Euler: parameter x0 (vr 1), input u (vr 2), output y (vr 3)
 *   GAIN         y = k * u with direct feedthrough: parameter k (vr 1), input u (vr 2), output y (vr 3)
 *   STAIR        a test double of the Reference FMU Stair: Integer output `counter` (vr 1) starts at 1
 *                and counts up at t = 1, 2, ...; the step that makes it 10 (t = 9) is done, then
 *                doStep returns fmi2Discard and fmi2GetBooleanStatus(fmi2Terminated) is true
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "fmi2_abi.h"

#define N 16

typedef struct {
    fmi2CallbackFunctions callbacks;
    char *name;
    double time;
    double r[N];
    int i[N];
    int b[N];
    char *s[N];
    char resource_dir[4096];
    int mode; /* 0 instantiated, 1 initialization mode, 2 step mode: fmi2Terminate only in 2 */
} Instance;

#define LOG(inst, status, category, ...) \
    do { if ((inst)->callbacks.logger) (inst)->callbacks.logger((inst)->callbacks.componentEnvironment, (inst)->name, status, category, __VA_ARGS__); } while (0)

static char *copy_string(const char *text) {
    size_t n = strlen(text ? text : "");
    char *out = malloc(n + 1);
    memcpy(out, text ? text : "", n + 1);
    return out;
}

static void set_string(Instance *inst, int vr, const char *text) {
    free(inst->s[vr]);
    inst->s[vr] = copy_string(text);
}

/* ---- model-specific parts ---- */
#if defined(MODEL_FEEDTHROUGH)
#define GUID "{pamsim-test-feedthrough}"
static void model_start(Instance *m) { m->r[1] = 0.5; m->i[3] = 0; m->b[5] = 0; set_string(m, 7, "start"); }
static void model_calculate(Instance *m) { m->r[2] = m->r[1]; m->i[4] = m->i[3]; m->b[6] = m->b[5]; set_string(m, 8, m->s[7]); }
static fmi2Status model_step(Instance *m, double t, double h) { (void)t; (void)h; model_calculate(m); return fmi2OK; }
#elif defined(MODEL_RESOURCE)
#define GUID "{pamsim-test-resource}"
static void model_start(Instance *m) {
    char path[4200];
    FILE *file;
    snprintf(path, sizeof path, "%s/data.txt", m->resource_dir);
    file = fopen(path, "r");
    m->r[1] = -1.0;
    if (file) {
        if (fscanf(file, "%lf", &m->r[1]) != 1) m->r[1] = -2.0;
        fclose(file);
    } else {
        LOG(m, fmi2Warning, "logStatusWarning", "cannot open %s", path);
    }
}
static void model_calculate(Instance *m) { (void)m; }
static fmi2Status model_step(Instance *m, double t, double h) { (void)m; (void)t; (void)h; return fmi2OK; }
#elif defined(MODEL_DISCARD)
#define GUID "{pamsim-test-discard}"
static void model_start(Instance *m) { m->r[1] = 0.5; m->r[2] = 0.0; }
static void model_calculate(Instance *m) { m->r[2] = m->time; }
static fmi2Status model_step(Instance *m, double t, double h) {
    if (t + h > m->r[1] + 1e-12) {
        LOG(m, fmi2Discard, "logStatusDiscard", "cannot step past x=%g (asked t=%g, h=%g)", m->r[1], t, h);
        return fmi2Discard;
    }
    return fmi2OK;
}
#elif defined(MODEL_ERROR)
#define GUID "{pamsim-test-error}"
static void model_start(Instance *m) { m->r[1] = 0.3; m->r[2] = 0.0; }
static void model_calculate(Instance *m) { m->r[2] = m->time; }
static fmi2Status model_step(Instance *m, double t, double h) {
    (void)h;
    if (t >= m->r[1] - 1e-12) {
        LOG(m, fmi2Error, "logStatusError", "deliberate failure at t=%g", t);
        return fmi2Error;
    }
    return fmi2OK;
}
#define MODEL_EXIT_FAILS(m) ((m)->r[1] < 0.0)
#elif defined(MODEL_NOSTATE)
#define GUID "{pamsim-test-nostate}"
static void model_start(Instance *m) { m->r[1] = 0.0; }
static void model_calculate(Instance *m) { m->r[2] = m->r[1]; }
static fmi2Status model_step(Instance *m, double t, double h) { (void)t; (void)h; model_calculate(m); return fmi2OK; }
#elif defined(MODEL_INTEGRATOR)
#define GUID "{pamsim-test-integrator}"
static void model_start(Instance *m) { m->r[1] = 1.0; m->r[2] = 0.0; }
static void model_calculate(Instance *m) { (void)m; }
static fmi2Status model_step(Instance *m, double t, double h) { (void)t; m->r[3] += h * m->r[2]; return fmi2OK; }
#define MODEL_INIT_EXIT(m) ((m)->r[3] = (m)->r[1])
#elif defined(MODEL_GAIN)
#define GUID "{pamsim-test-gain}"
static void model_start(Instance *m) { m->r[1] = 1.0; m->r[2] = 0.0; }
static void model_calculate(Instance *m) { m->r[3] = m->r[1] * m->r[2]; }
static fmi2Status model_step(Instance *m, double t, double h) { (void)t; (void)h; model_calculate(m); return fmi2OK; }
#elif defined(MODEL_STAIR)
#define GUID "{pamsim-test-stair}"
/* r[15]: the next time the counter counts; b[15]: the simulation is terminated. */
static void model_start(Instance *m) { m->i[1] = 1; m->r[15] = 1.0; m->b[15] = 0; }
static void model_calculate(Instance *m) { (void)m; }
static fmi2Status model_step(Instance *m, double t, double h) {
    double end = t + h;
    while (m->i[1] < 10 && m->r[15] <= end + 1e-9 * (1.0 + end)) { m->i[1]++; m->r[15] += 1.0; }
    if (m->i[1] >= 10) {
        m->b[15] = 1;
        m->time = end;
        LOG(m, fmi2Discard, "logStatusDiscard", "counter reached 10 at t=%g: the simulation ends", end);
        return fmi2Discard;
    }
    return fmi2OK;
}
#define MODEL_TERMINATED(m) ((m)->b[15])
#elif defined(MODEL_SLEEP)
#define GUID "{pamsim-test-sleep}"
/* A hung FMU: doStep never returns once t reaches hang_at (vr 1). */
static void model_start(Instance *m) { m->r[1] = 0.2; m->r[2] = 0.0; }
static void model_calculate(Instance *m) { m->r[2] = m->time; }
static fmi2Status model_step(Instance *m, double t, double h) {
    (void)h;
    if (t >= m->r[1] - 1e-12) for (;;) sleep(3600);
    return fmi2OK;
}
#elif defined(MODEL_WARN)
#define GUID "{pamsim-test-warn}"
/* Every step returns fmi2Warning; every other step also logs why. */
static void model_start(Instance *m) { m->r[1] = 0.0; m->r[2] = 0.0; }
static void model_calculate(Instance *m) { m->r[2] = m->time; }
static fmi2Status model_step(Instance *m, double t, double h) {
    (void)h;
    if (((int)(t * 10.0 + 0.5)) % 2 == 0) LOG(m, fmi2Warning, "logStatusWarning", "the sensor is noisy at t=%g", t);
    return fmi2Warning;
}
#else
#error "define one MODEL_*"
#endif

#ifndef MODEL_INIT_EXIT
#define MODEL_INIT_EXIT(m) model_calculate(m)
#endif
#ifndef MODEL_EXIT_FAILS
#define MODEL_EXIT_FAILS(m) 0
#endif

/* ---- generic FMI 2.0 glue ---- */
const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) { (void)c; (void)on; (void)n; (void)cats; return fmi2OK; }

static int hex(char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean logging) {
    Instance *m;
    const char *p;
    size_t k = 0;
    (void)visible; (void)logging;
    if (!functions || type != fmi2CoSimulation) return NULL;
    m = calloc(1, sizeof *m);
    m->callbacks = *functions;
    m->name = copy_string(name);
    if (!guid || strcmp(guid, GUID) != 0) {
        LOG(m, fmi2Error, "logStatusError", "wrong GUID %s", guid ? guid : "(null)");
        free(m->name); free(m);
        return NULL;
    }
    p = resources ? resources : "";
    if (strncmp(p, "file://", 7) == 0) p += 7;
    while (*p && k + 1 < sizeof m->resource_dir) {
        if (*p == '%' && hex(p[1]) >= 0 && hex(p[2]) >= 0) { m->resource_dir[k++] = (char)(hex(p[1]) * 16 + hex(p[2])); p += 3; }
        else m->resource_dir[k++] = *p++;
    }
    while (k > 1 && m->resource_dir[k - 1] == '/') k--;
    m->resource_dir[k] = 0;
    model_start(m);
    return m;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *m = c;
    int k;
    if (!m) return;
    for (k = 0; k < N; k++) free(m->s[k]);
    free(m->name);
    free(m);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real start, fmi2Boolean sd, fmi2Real stop) {
    (void)td; (void)tol; (void)sd; (void)stop; ((Instance *)c)->time = start; return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { ((Instance *)c)->mode = 1; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *m = c;
    if (MODEL_EXIT_FAILS(m)) {
        LOG(m, fmi2Error, "logStatusError", "deliberate failure in fmi2ExitInitializationMode");
        return fmi2Error;
    }
    MODEL_INIT_EXIT(m);
    m->mode = 2;
    return fmi2OK;
}
/* FMI 2.0: fmi2Terminate is allowed only after initialisation (step mode). */
fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *m = c;
    if (m->mode != 2) {
        LOG(m, fmi2Error, "logStatusError", "fmi2Terminate called outside step mode (mode %d)", m->mode);
        return fmi2Error;
    }
    return fmi2OK;
}
fmi2Status fmi2Reset(fmi2Component c) { model_start((Instance *)c); ((Instance *)c)->mode = 0; return fmi2OK; }

#define CHECK_VR(vr) if ((vr) >= N) { LOG(m, fmi2Error, "logStatusError", "unknown value reference %u", (unsigned)(vr)); return fmi2Error; }
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) { Instance *m = c; size_t k; for (k = 0; k < n; k++) { CHECK_VR(vr[k]); v[k] = m->r[vr[k]]; } return fmi2OK; }
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) { Instance *m = c; size_t k; for (k = 0; k < n; k++) { CHECK_VR(vr[k]); v[k] = m->i[vr[k]]; } return fmi2OK; }
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) { Instance *m = c; size_t k; for (k = 0; k < n; k++) { CHECK_VR(vr[k]); v[k] = m->b[vr[k]]; } return fmi2OK; }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) { Instance *m = c; size_t k; for (k = 0; k < n; k++) { CHECK_VR(vr[k]); v[k] = m->s[vr[k]] ? m->s[vr[k]] : ""; } return fmi2OK; }
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) { Instance *m = c; size_t k; for (k = 0; k < n; k++) { CHECK_VR(vr[k]); m->r[vr[k]] = v[k]; } model_calculate(m); return fmi2OK; }
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) { Instance *m = c; size_t k; for (k = 0; k < n; k++) { CHECK_VR(vr[k]); m->i[vr[k]] = v[k]; } model_calculate(m); return fmi2OK; }
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) { Instance *m = c; size_t k; for (k = 0; k < n; k++) { CHECK_VR(vr[k]); m->b[vr[k]] = v[k] != 0; } model_calculate(m); return fmi2OK; }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) { Instance *m = c; size_t k; for (k = 0; k < n; k++) { CHECK_VR(vr[k]); set_string(m, (int)vr[k], v[k]); } model_calculate(m); return fmi2OK; }

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Instance *m = c;
    fmi2Status status;
    (void)no_prior;
    status = model_step(m, t, h);
    if (status == fmi2OK || status == fmi2Warning) { m->time = t + h; model_calculate(m); }
    return status;
}
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }

/* State save: a full copy of the instance, except NOSTATE, which refuses (it says so in its XML). */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state) {
    Instance *m = c, *copy;
    int k;
#if defined(MODEL_NOSTATE)
    (void)copy; (void)k; (void)state;
    LOG(m, fmi2Error, "logStatusError", "fmi2GetFMUstate is not supported");
    return fmi2Error;
#else
    copy = *state ? *state : calloc(1, sizeof *copy);
    for (k = 0; k < N; k++) free(copy->s[k]);
    free(copy->name);
    *copy = *m;
    copy->name = copy_string(m->name);
    for (k = 0; k < N; k++) copy->s[k] = m->s[k] ? copy_string(m->s[k]) : NULL;
    *state = copy;
    return fmi2OK;
#endif
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    Instance *m = c, *saved = state;
    int k;
    if (!saved) return fmi2Error;
    for (k = 0; k < N; k++) set_string(m, k, saved->s[k] ? saved->s[k] : "");
    memcpy(m->r, saved->r, sizeof m->r); memcpy(m->i, saved->i, sizeof m->i); memcpy(m->b, saved->b, sizeof m->b);
    m->time = saved->time;
    return fmi2OK;
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state) {
    Instance *saved;
    int k;
    (void)c;
    if (!state || !*state) return fmi2OK;
    saved = *state;
    for (k = 0; k < N; k++) free(saved->s[k]);
    free(saved->name);
    free(saved);
    *state = NULL;
    return fmi2OK;
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)c; (void)s; (void)n; return fmi2Error; }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)c; (void)b; (void)n; (void)s; return fmi2Error; }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real du[], fmi2Real dz[]) { (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)du; (void)dz; return fmi2Error; }
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], const fmi2Real v[]) { (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error; }
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], fmi2Real v[]) { (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error; }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *v) { (void)c; (void)s; (void)v; return fmi2Discard; }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *v) { Instance *m = c; if (s == fmi2LastSuccessfulTime) { *v = m->time; return fmi2OK; } return fmi2Discard; }
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *v) { (void)c; (void)s; (void)v; return fmi2Discard; }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *v) {
#ifdef MODEL_TERMINATED
    if (s == fmi2Terminated) { *v = MODEL_TERMINATED((Instance *)c); return fmi2OK; }
#endif
    (void)c; (void)s; (void)v; return fmi2Discard;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *v) { (void)c; (void)s; (void)v; return fmi2Discard; }
