/* The gain and integrator models of tests/c/test_fmu.c as FMI 3.0 Co-Simulation FMUs, for the
 * master's cost per FMU per step in FMI 3.0 against FMI 2.0 (cosim/benches/master_step.rs):
 * the same values, value references and arithmetic per call. Build with -DMODEL_GAIN3 or
 * -DMODEL_INTEGRATOR3; gain3.xml / integrator3.xml describe them.
 *   GAIN3        k (1, parameter), u (2, input), y = k u (3, output)
 *   INTEGRATOR3  x0 (1, parameter), u (2, input), y (3, output): y(0) = x0, y' = u (explicit Euler) */
#include <stdbool.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void (*fmi3LogMessageCallback)(void *env, fmi3Status status, const char *category, const char *message);

typedef struct { double time; double r[4]; } Instance;

#if defined(MODEL_GAIN3)
#define TOKEN "{pamsim-test-gain3}"
static void start(Instance *m) { m->r[1] = 1.0; m->r[2] = 0.0; }
static void calculate(Instance *m) { m->r[3] = m->r[1] * m->r[2]; }
static void step(Instance *m, double h) { (void)h; calculate(m); }
static void exit_init(Instance *m) { calculate(m); }
#elif defined(MODEL_INTEGRATOR3)
#define TOKEN "{pamsim-test-integrator3}"
static void start(Instance *m) { m->r[1] = 1.0; m->r[2] = 0.0; }
static void calculate(Instance *m) { (void)m; }
static void step(Instance *m, double h) { m->r[3] += h * m->r[2]; }
static void exit_init(Instance *m) { m->r[3] = m->r[1]; }
#else
#error "define MODEL_GAIN3 or MODEL_INTEGRATOR3"
#endif

const char *fmi3GetVersion(void) { return "3.0"; }
void *fmi3InstantiateCoSimulation(const char *name, const char *token, const char *resources, bool visible,
                                  bool logging, bool event_mode, bool early_return, const unsigned *required,
                                  size_t n_required, void *env, fmi3LogMessageCallback log, void *update) {
    Instance *m;
    (void)name; (void)resources; (void)visible; (void)logging; (void)required; (void)n_required;
    (void)env; (void)log; (void)update;
    if (!token || strcmp(token, TOKEN) != 0 || event_mode || early_return) return NULL;
    m = calloc(1, sizeof *m);
    start(m);
    return m;
}
void fmi3FreeInstance(void *c) { free(c); }
fmi3Status fmi3EnterInitializationMode(void *c, bool td, double tol, double t0, bool sd, double stop) {
    (void)td; (void)tol; (void)sd; (void)stop; ((Instance *)c)->time = t0; return fmi3OK;
}
fmi3Status fmi3ExitInitializationMode(void *c) { exit_init(c); return fmi3OK; }
fmi3Status fmi3Terminate(void *c) { (void)c; return fmi3OK; }
fmi3Status fmi3Reset(void *c) { start(c); return fmi3OK; }
fmi3Status fmi3DoStep(void *c, double t, double h, bool no_prior, bool *event, bool *terminate, bool *early, double *last) {
    Instance *m = c;
    (void)no_prior;
    step(m, h);
    m->time = t + h;
    calculate(m);
    *event = false; *terminate = false; *early = false; *last = t + h;
    return fmi3OK;
}
fmi3Status fmi3GetFloat64(void *c, const unsigned *vr, size_t n, double *v, size_t nv) {
    Instance *m = c;
    (void)nv;
    for (size_t k = 0; k < n; k++) { if (vr[k] > 3) return fmi3Error; v[k] = vr[k] == 0 ? m->time : m->r[vr[k]]; }
    return fmi3OK;
}
fmi3Status fmi3SetFloat64(void *c, const unsigned *vr, size_t n, const double *v, size_t nv) {
    Instance *m = c;
    (void)nv;
    for (size_t k = 0; k < n; k++) { if (vr[k] == 0 || vr[k] > 3) return fmi3Error; m->r[vr[k]] = v[k]; }
    calculate(m);
    return fmi3OK;
}
