/* An FMI 3.0 Co-Simulation test FMU for pamsim (issue 16, FMI 3.0 value types), written for these
 * tests: one input and one output of every numeric type, Boolean, String, Binary and Enumeration
 * variables, a Float64 input, parameter and output array of size `n` (a structural parameter),
 * a fixed 2x2 output matrix, and FMU state get/set/serialize. types3.xml is its description.
 *
 * Every get/set checks that the function's type is the variable's and that nValues is the sum of
 * the variables' sizes (fmi3Error otherwise, logged), so a master calling the wrong function or
 * miscounting array elements fails loudly. Each step (h = step size):
 *   y[i] += gains[i] * u[i] * h; f32_out = 2 f32_in; i8_out = -i8_in; u8_out = u8_in + 1;
 *   i16_out = 2 i16_in; u16_out = u16_in + 1; i32_out = 3 i32_in; u32_out = u32_in + 1;
 *   i64_out = 1000 i64_in; u64_out = u64_in + 1; bool_out = !bool_in; mode_out = mode;
 *   steps += 1; m[i,j] = 10 i + j + steps (1-based); echo = label ":" steps; blob_out = blob reversed.
 * Numbers are held as double (every value the tests use is exact in double). */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void (*fmi3LogMessageCallback)(void *env, fmi3Status status, const char *category, const char *message);
#define TOKEN "{pamsim-test-types3}"
#define CAPACITY 8
#define NUMBERS 64

enum Type { F64, F32, I8, U8, I16, U16, I32, U32, I64, U64, BOOL, STR, BIN };

typedef struct {
    unsigned vr;
    enum Type type;
    int offset;   /* into num[] (numbers only) */
    int array;    /* 0: scalar, 1: size n, 4: the fixed 2x2 matrix */
} Var;

enum { VR_N = 1, VR_U = 2, VR_GAINS = 3, VR_Y = 4, VR_STEPS = 31, VR_M = 32 };

static const Var VARS[] = {
    {0, F64, 0, 0},   {VR_N, U64, 1, 0}, {VR_U, F64, 2, 1}, {VR_GAINS, F64, 10, 1}, {VR_Y, F64, 18, 1},
    {5, F32, 26, 0},  {6, F32, 27, 0},   {7, I8, 28, 0},    {8, I8, 29, 0},         {9, U8, 30, 0},
    {10, U8, 31, 0},  {11, I16, 32, 0},  {12, I16, 33, 0},  {13, U16, 34, 0},       {14, U16, 35, 0},
    {15, I32, 36, 0}, {16, I32, 37, 0},  {17, U32, 38, 0},  {18, U32, 39, 0},       {19, I64, 40, 0},
    {20, I64, 41, 0}, {21, U64, 42, 0},  {22, U64, 43, 0},  {23, BOOL, 44, 0},      {24, BOOL, 45, 0},
    {25, STR, -1, 0}, {26, STR, -1, 0},  {27, BIN, -1, 0},  {28, BIN, -1, 0},       {29, I64, 46, 0},
    {30, I64, 47, 0}, {VR_STEPS, I32, 48, 0}, {VR_M, F64, 49, 4},
};

typedef struct {
    double num[NUMBERS];
    char label[64], echo[96];
    unsigned char blob[16], blob_out[16];
    size_t blob_size;
} Values;

typedef struct {
    void *env;
    fmi3LogMessageCallback log;
    Values v;
} Instance;

static const Var *var(unsigned vr) {
    for (size_t k = 0; k < sizeof VARS / sizeof VARS[0]; k++)
        if (VARS[k].vr == vr) return &VARS[k];
    return NULL;
}

static size_t size_of(const Instance *m, const Var *d) {
    if (d->array == 1) return (size_t)m->v.num[1];
    return d->array == 4 ? 4 : 1;
}

static fmi3Status bad(Instance *m, const char *function, unsigned vr, const char *why) {
    char text[160];
    snprintf(text, sizeof text, "%s: value reference %u: %s", function, vr, why);
    if (m->log) m->log(m->env, fmi3Error, "logStatusError", text);
    return fmi3Error;
}

static void start_values(Values *v) {
    memset(v, 0, sizeof *v);
    v->num[1] = 3; /* n */
    for (int i = 0; i < 3; i++) { v->num[2 + i] = i + 1; v->num[10 + i] = 2; }
    v->num[26] = 0.5f;
    v->num[46] = 1; v->num[47] = 1; /* mode, mode_out */
    strcpy(v->label, "abc");
    strcpy(v->echo, "abc:0");
    v->blob[0] = 1; v->blob[1] = 2; v->blob[2] = 3; v->blob_size = 3;
    v->blob_out[0] = 3; v->blob_out[1] = 2; v->blob_out[2] = 1;
}

const char *fmi3GetVersion(void) { return "3.0"; }

void *fmi3InstantiateCoSimulation(const char *name, const char *token, const char *resources, bool visible,
                                  bool logging, bool event_mode, bool early_return, const unsigned *required,
                                  size_t n_required, void *env, fmi3LogMessageCallback log, void *update) {
    Instance *m;
    (void)name; (void)resources; (void)visible; (void)logging; (void)required; (void)n_required; (void)update;
    if (!token || strcmp(token, TOKEN) != 0 || event_mode || early_return) return NULL;
    m = calloc(1, sizeof *m);
    m->env = env; m->log = log;
    start_values(&m->v);
    return m;
}
void fmi3FreeInstance(void *c) { free(c); }
fmi3Status fmi3EnterInitializationMode(void *c, bool tol_defined, double tol, double start, bool stop_defined, double stop) {
    (void)tol_defined; (void)tol; (void)stop_defined; (void)stop;
    ((Instance *)c)->v.num[0] = start;
    return fmi3OK;
}
fmi3Status fmi3ExitInitializationMode(void *c) { (void)c; return fmi3OK; }
fmi3Status fmi3Terminate(void *c) { (void)c; return fmi3OK; }
fmi3Status fmi3Reset(void *c) { start_values(&((Instance *)c)->v); return fmi3OK; }

fmi3Status fmi3DoStep(void *c, double t, double h, bool no_prior, bool *event, bool *terminate, bool *early, double *last) {
    Instance *m = c;
    double *x = m->v.num;
    size_t n = (size_t)x[1];
    (void)no_prior;
    for (size_t i = 0; i < n; i++) x[18 + i] += x[10 + i] * x[2 + i] * h;
    x[27] = (float)(2.0f * (float)x[26]);
    x[29] = -x[28]; x[31] = x[30] + 1; x[33] = 2 * x[32]; x[35] = x[34] + 1;
    x[37] = 3 * x[36]; x[39] = x[38] + 1; x[41] = 1000 * x[40]; x[43] = x[42] + 1;
    x[45] = x[44] != 0 ? 0 : 1;
    x[47] = x[46];
    x[48] += 1;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) x[49 + 2 * i + j] = 10 * (i + 1) + (j + 1) + x[48];
    snprintf(m->v.echo, sizeof m->v.echo, "%s:%d", m->v.label, (int)x[48]);
    for (size_t k = 0; k < m->v.blob_size; k++) m->v.blob_out[k] = m->v.blob[m->v.blob_size - 1 - k];
    x[0] = t + h;
    *event = false; *terminate = false; *early = false; *last = t + h;
    return fmi3OK;
}

#define ACCESS(Name, T, code)                                                                        \
    fmi3Status fmi3Get##Name(void *c, const unsigned *vr, size_t n, T *v, size_t nv) {              \
        Instance *m = c;                                                                             \
        size_t at = 0;                                                                               \
        for (size_t k = 0; k < n; k++) {                                                             \
            const Var *d = var(vr[k]);                                                               \
            if (!d || d->type != code) return bad(m, "fmi3Get" #Name, vr[k], "not of this type");   \
            for (size_t e = 0; e < size_of(m, d); e++) {                                             \
                if (at >= nv) return bad(m, "fmi3Get" #Name, vr[k], "nValues too small");           \
                v[at++] = (T)m->v.num[d->offset + e];                                                \
            }                                                                                        \
        }                                                                                            \
        return at == nv ? fmi3OK : bad(m, "fmi3Get" #Name, vr[0], "nValues too large");            \
    }                                                                                                \
    fmi3Status fmi3Set##Name(void *c, const unsigned *vr, size_t n, const T *v, size_t nv) {        \
        Instance *m = c;                                                                             \
        size_t at = 0;                                                                               \
        for (size_t k = 0; k < n; k++) {                                                             \
            const Var *d = var(vr[k]);                                                               \
            if (!d || d->type != code) return bad(m, "fmi3Set" #Name, vr[k], "not of this type");   \
            if (vr[k] == VR_N) return bad(m, "fmi3Set" #Name, vr[k], "structural parameter");       \
            for (size_t e = 0; e < size_of(m, d); e++) {                                             \
                if (at >= nv) return bad(m, "fmi3Set" #Name, vr[k], "nValues too small");           \
                m->v.num[d->offset + e] = (double)v[at++];                                           \
            }                                                                                        \
        }                                                                                            \
        return at == nv ? fmi3OK : bad(m, "fmi3Set" #Name, vr[0], "nValues too large");            \
    }

ACCESS(Float64, double, F64)
ACCESS(Float32, float, F32)
ACCESS(Int8, int8_t, I8)
ACCESS(UInt8, uint8_t, U8)
ACCESS(Int16, int16_t, I16)
ACCESS(UInt16, uint16_t, U16)
ACCESS(Int32, int32_t, I32)
ACCESS(UInt32, uint32_t, U32)
ACCESS(Int64, int64_t, I64)
ACCESS(UInt64, uint64_t, U64)
ACCESS(Boolean, bool, BOOL)

fmi3Status fmi3GetString(void *c, const unsigned *vr, size_t n, const char **v, size_t nv) {
    Instance *m = c;
    if (n != nv) return bad(m, "fmi3GetString", vr[0], "nValues is not nValueReferences");
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == 25) v[k] = m->v.label;
        else if (vr[k] == 26) v[k] = m->v.echo;
        else return bad(m, "fmi3GetString", vr[k], "not a String");
    }
    return fmi3OK;
}
fmi3Status fmi3SetString(void *c, const unsigned *vr, size_t n, const char *const *v, size_t nv) {
    Instance *m = c;
    if (n != nv) return bad(m, "fmi3SetString", vr[0], "nValues is not nValueReferences");
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != 25 || strlen(v[k]) >= sizeof m->v.label) return bad(m, "fmi3SetString", vr[k], "not settable");
        strcpy(m->v.label, v[k]);
    }
    return fmi3OK;
}
fmi3Status fmi3GetBinary(void *c, const unsigned *vr, size_t n, size_t *sizes, const unsigned char **v, size_t nv) {
    Instance *m = c;
    if (n != nv) return bad(m, "fmi3GetBinary", vr[0], "nValues is not nValueReferences");
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == 27) v[k] = m->v.blob;
        else if (vr[k] == 28) v[k] = m->v.blob_out;
        else return bad(m, "fmi3GetBinary", vr[k], "not a Binary");
        sizes[k] = m->v.blob_size;
    }
    return fmi3OK;
}
fmi3Status fmi3SetBinary(void *c, const unsigned *vr, size_t n, const size_t *sizes, const unsigned char *const *v, size_t nv) {
    Instance *m = c;
    if (n != nv) return bad(m, "fmi3SetBinary", vr[0], "nValues is not nValueReferences");
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != 27 || sizes[k] > sizeof m->v.blob) return bad(m, "fmi3SetBinary", vr[k], "not settable");
        memcpy(m->v.blob, v[k], sizes[k]);
        m->v.blob_size = sizes[k];
    }
    return fmi3OK;
}

/* FMU state: a copy of the values. */
fmi3Status fmi3GetFMUState(void *c, void **state) {
    if (!*state) *state = malloc(sizeof(Values));
    memcpy(*state, &((Instance *)c)->v, sizeof(Values));
    return fmi3OK;
}
fmi3Status fmi3SetFMUState(void *c, void *state) {
    memcpy(&((Instance *)c)->v, state, sizeof(Values));
    return fmi3OK;
}
fmi3Status fmi3FreeFMUState(void *c, void **state) {
    (void)c;
    free(*state);
    *state = NULL;
    return fmi3OK;
}
fmi3Status fmi3SerializedFMUStateSize(void *c, void *state, size_t *size) {
    (void)c; (void)state;
    *size = sizeof(Values);
    return fmi3OK;
}
fmi3Status fmi3SerializeFMUState(void *c, void *state, unsigned char *bytes, size_t size) {
    if (size != sizeof(Values)) return bad(c, "fmi3SerializeFMUState", 0, "wrong size");
    memcpy(bytes, state, size);
    return fmi3OK;
}
fmi3Status fmi3DeserializeFMUState(void *c, const unsigned char *bytes, size_t size, void **state) {
    if (size != sizeof(Values)) return bad(c, "fmi3DeserializeFMUState", 0, "wrong size");
    *state = malloc(size);
    memcpy(*state, bytes, size);
    return fmi3OK;
}
