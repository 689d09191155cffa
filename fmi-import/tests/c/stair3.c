/* An FMI 3.0 Co-Simulation test FMU for fmi-import (issue 16), written for these tests: a double
 * of the Reference FMU Stair. Int32 output `counter` (vr 1) starts at 1 and counts up at
 * t = 1, 2, ...; the step that makes it 10 (t = 9) sets terminateSimulation. Float64 parameter
 * `gain` (vr 2, tunable) and output `scaled` = gain * counter (vr 3); Boolean output `done` (vr 4).
 * The few FMI 3.0 types it needs are declared here (FMI 3.0 section 2.2). */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void (*fmi3LogMessageCallback)(void *env, fmi3Status status, const char *category, const char *message);
#define TOKEN "{fmi-import-test-stair3}"

typedef struct {
    void *env;
    fmi3LogMessageCallback log;
    double time, next, gain;
    int32_t counter;
    bool done;
} Instance;

const char *fmi3GetVersion(void) { return "3.0"; }

void *fmi3InstantiateCoSimulation(const char *name, const char *token, const char *resources, bool visible,
                                  bool logging, bool event_mode, bool early_return, const unsigned *required,
                                  size_t n_required, void *env, fmi3LogMessageCallback log, void *update) {
    Instance *m;
    (void)name; (void)resources; (void)visible; (void)logging; (void)required; (void)n_required; (void)update;
    if (!token || strcmp(token, TOKEN) != 0) {
        if (log) log(env, fmi3Error, "logStatusError", "wrong instantiationToken");
        return NULL;
    }
    if (event_mode || early_return) return NULL;
    m = calloc(1, sizeof *m);
    m->env = env; m->log = log; m->next = 1.0; m->gain = 1.0; m->counter = 1;
    return m;
}
void fmi3FreeInstance(void *c) { free(c); }
fmi3Status fmi3EnterInitializationMode(void *c, bool tol_defined, double tol, double start, bool stop_defined, double stop) {
    (void)tol_defined; (void)tol; (void)stop_defined; (void)stop; ((Instance *)c)->time = start; return fmi3OK;
}
fmi3Status fmi3ExitInitializationMode(void *c) { (void)c; return fmi3OK; }
fmi3Status fmi3Terminate(void *c) { (void)c; return fmi3OK; }
fmi3Status fmi3DoStep(void *c, double t, double h, bool no_prior, bool *event, bool *terminate, bool *early, double *last) {
    Instance *m = c;
    double end = t + h;
    (void)no_prior;
    while (m->counter < 10 && m->next <= end + 1e-9 * (1.0 + end)) { m->counter++; m->next += 1.0; }
    m->time = end;
    m->done = m->counter >= 10;
    *event = false; *early = false; *terminate = m->done; *last = end;
    return fmi3OK;
}
fmi3Status fmi3GetFloat64(void *c, const unsigned *vr, size_t n, double *v, size_t nv) {
    Instance *m = c;
    (void)nv;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == 2) v[k] = m->gain;
        else if (vr[k] == 3) v[k] = m->gain * m->counter;
        else return fmi3Error;
    }
    return fmi3OK;
}
fmi3Status fmi3SetFloat64(void *c, const unsigned *vr, size_t n, const double *v, size_t nv) {
    Instance *m = c;
    (void)nv;
    for (size_t k = 0; k < n; k++) { if (vr[k] != 2) return fmi3Error; m->gain = v[k]; }
    return fmi3OK;
}
fmi3Status fmi3GetInt32(void *c, const unsigned *vr, size_t n, int32_t *v, size_t nv) {
    (void)nv;
    for (size_t k = 0; k < n; k++) { if (vr[k] != 1) return fmi3Error; v[k] = ((Instance *)c)->counter; }
    return fmi3OK;
}
fmi3Status fmi3GetBoolean(void *c, const unsigned *vr, size_t n, bool *v, size_t nv) {
    (void)nv;
    for (size_t k = 0; k < n; k++) { if (vr[k] != 4) return fmi3Error; v[k] = ((Instance *)c)->done; }
    return fmi3OK;
}
