/*
 * A C Model Exchange master on SUNDIALS CVODE (issue 26 item 4): integrates an unpacked FMI 2.0
 * FMU's Model Exchange interface with CVODE's BDF method (--method adams: Adams-Moulton; --max-order q:
 * CVodeSetMaxOrd) and Newton iteration on a dense linear solver (SUNDenseMatrix +
 * SUNLinSol_Dense), with these Jacobians (--jac, default fd,fmu):
 *
 *   fd   CVODE's own difference quotients (no Jacobian function; one right-hand side per state);
 *   fmu  a Jacobian function (CVodeSetJacFn) filling the dense matrix column by column from
 *        fmi2GetDirectionalDerivative: unknowns the derivatives' value references, the known
 *        the column's state, seed 1;
 *   zero the control: a Jacobian function giving J = 0, so that Newton's iteration becomes a
 *        fixed-point one; where it does as well, the Jacobian does not matter;
 *
 * and the same FMU's Co-Simulation (its own adaptive solver) as the reference and the cost
 * baseline. Everything it needs it reads from <dir>/modelDescription.xml (the GUID, the
 * modelIdentifier, the number of event indicators, each variable's value reference and type,
 * the states in the order of <ModelStructure><Derivatives>), and it loads
 * <dir>/binaries/linux64/<modelIdentifier>.so.
 *
 *   cvode_master <unpacked FMU dir> [--stop 0.05] [--interval 1e-5] [--rtol 1e-6,1e-8]
 *                [--ref-rtol 1e-10] [--repeat 1] [--jac fd,fmu,zero] [--jac-every n] [--profile]
 *                [--method bdf|adams] [--max-order q]
 *                [name=value]...
 *
 * name=value sets a parameter (Real, Integer or Boolean, by name) in every run. The runs:
 *   cs-ref   Co-Simulation at solver.rel_tol = ref-rtol, solver.abs_tol = ref-rtol x 1e-4 m
 *            (the angles and rates are held to the absolute tolerance only): the reference;
 *   cs       Co-Simulation at the FMU's default tolerances: the baseline of every CPU time;
 *   me       for each rtol and each Jacobian (fd, fmu, zero): CVODE with rtol and the absolute
 *            tolerance rtol x the state's nominal (fmi2GetNominalsOfContinuousStates, as fmpy
 *            does), state events by CVodeRootInit on fmi2GetEventIndicators (then
 *            fmi2EnterEventMode, fmi2NewDiscreteStates until converged,
 *            fmi2EnterContinuousTimeMode, CVodeReInit), no limit on the step size.
 * Every run outputs at t_k = k x interval (CVODE in CV_NORMAL mode, interpolating; the FMU is
 * given the interpolated state) and is timed with the process's CPU clock from
 * fmi2Instantiate to fmi2FreeInstance (the best of --repeat runs). Prints one line per run,
 * "run=... key=value ...": method (me: bdf or adams), cpu (s), ratio (cpu / that of cs), err (the largest |mesh.dte -
 * reference| at the output times over the range of the reference's mesh.dte), and for me:
 * steps, rhs (CVodeGetNumRhsEvals), lin_rhs (CVodeGetNumLinRhsEvals, the difference
 * quotients'), jac_evals (CVodeGetNumJacEvals), dirder (fmi2GetDirectionalDerivative calls), setups
 * (CVodeGetNumLinSolvSetups), newton (nonlinear iterations), conv_fails, err_fails
 * (CVodeGetNumErrTestFails), events, and vs_fd (an fmu or zero run's largest |mesh.dte| difference
 * from the fd run at the same rtol, over the reference's range). The counters are summed over
 * the restarts at events (CVodeReInit zeroes them). --jac-every n sets CVODE's linear-solver
 * set-up and Jacobian frequencies (CVodeSetLSetupFrequency, CVodeSetJacEvalFrequency) to n
 * steps: 1 gives a fresh Jacobian at every step, the cost of an importer that reuses none
 * (default: CVODE's own). --profile adds, for the last repeat of each me run, its wall time and the wall time spent in the FMU's calls of the right-hand side
 * (in_rhs, the difference quotients' included), the Jacobian function (in_jac) and the root
 * function (in_roots); the rest is CVODE's and the master's. Exits non-zero on any failure.
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "fmi2FunctionTypes.h"

#define MAX_VARS 1024
#define MAX_STATES 64
#define MAX_INDICATORS 64
#define MAX_SETS 32
#define MAX_RTOLS 8

/* --- the model description ------------------------------------------------------------ */

typedef struct {
    char name[128];
    unsigned vr;
    char type; /* 'r' Real, 'i' Integer, 'b' Boolean, 's' other */
    int derivative; /* 1-based index of the variable this is the derivative of, or 0 */
} variable_t;

static variable_t vars[MAX_VARS];
static int nvars = 0;
static char guid[128], model_id[128];
static int nx = 0, nz = 0;
static fmi2ValueReference vr_state[MAX_STATES], vr_der[MAX_STATES];

/* The end of the tag starting at p (its '>'), skipping quoted attribute values. */
static const char *tag_end(const char *p) {
    char quote = 0;
    for (; *p; p++) {
        if (quote) { if (*p == quote) quote = 0; }
        else if (*p == '"' || *p == '\'') quote = *p;
        else if (*p == '>') return p;
    }
    return NULL;
}

/* The value of attribute `name` in the tag [p, end), copied into out; 0 if absent. */
static int attribute(const char *p, const char *end, const char *name, char *out, size_t size) {
    size_t n = strlen(name);
    for (const char *q = p + 1; q + n + 2 < end; q++) {
        if ((q[-1] == ' ' || q[-1] == '\t' || q[-1] == '\n' || q[-1] == '\r')
            && strncmp(q, name, n) == 0 && q[n] == '=' && q[n + 1] == '"') {
            const char *v = q + n + 2, *close = strchr(v, '"');
            if (!close || close > end) return 0;
            size_t len = (size_t)(close - v);
            if (len >= size) len = size - 1;
            memcpy(out, v, len);
            out[len] = '\0';
            return 1;
        }
    }
    return 0;
}

static int read_model_description(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) { fprintf(stderr, "cannot open %s\n", path); return 0; }
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *xml = malloc((size_t)size + 1);
    if (!xml || fread(xml, 1, (size_t)size, f) != (size_t)size) { fclose(f); free(xml); return 0; }
    xml[size] = '\0';
    fclose(f);
    char buf[128];
    int ok = 1;
    const char *root = strstr(xml, "<fmiModelDescription"), *me = strstr(xml, "<ModelExchange");
    if (!root || !me) { fprintf(stderr, "%s: no fmiModelDescription/ModelExchange\n", path); ok = 0; goto done; }
    const char *end = tag_end(root);
    if (!attribute(root, end, "guid", guid, sizeof guid)) { ok = 0; goto done; }
    nz = attribute(root, end, "numberOfEventIndicators", buf, sizeof buf) ? atoi(buf) : 0;
    if (!attribute(me, tag_end(me), "modelIdentifier", model_id, sizeof model_id)) { ok = 0; goto done; }
    for (const char *p = strstr(xml, "<ScalarVariable"); p; p = strstr(p + 1, "<ScalarVariable")) {
        if (nvars == MAX_VARS) { fprintf(stderr, "too many variables\n"); ok = 0; goto done; }
        variable_t *v = &vars[nvars++];
        end = tag_end(p);
        if (!end || !attribute(p, end, "name", v->name, sizeof v->name)
            || !attribute(p, end, "valueReference", buf, sizeof buf)) { ok = 0; goto done; }
        v->vr = (unsigned)strtoul(buf, NULL, 10);
        const char *child = strchr(end, '<');
        v->type = !child ? 's' : strncmp(child, "<Real", 5) == 0 ? 'r'
                : strncmp(child, "<Integer", 8) == 0 ? 'i' : strncmp(child, "<Boolean", 8) == 0 ? 'b' : 's';
        v->derivative = 0;
        if (v->type == 'r' && attribute(child, tag_end(child), "derivative", buf, sizeof buf))
            v->derivative = atoi(buf);
    }
    const char *ders = strstr(xml, "<Derivatives>"), *ders_end = ders ? strstr(ders, "</Derivatives>") : NULL;
    for (const char *p = ders ? strstr(ders, "<Unknown") : NULL; p && p < ders_end; p = strstr(p + 1, "<Unknown")) {
        if (nx == MAX_STATES || !attribute(p, tag_end(p), "index", buf, sizeof buf)) { ok = 0; goto done; }
        int i = atoi(buf);
        if (i < 1 || i > nvars || vars[i - 1].derivative < 1 || vars[i - 1].derivative > nvars) { ok = 0; goto done; }
        vr_der[nx] = vars[i - 1].vr;
        vr_state[nx] = vars[vars[i - 1].derivative - 1].vr;
        nx++;
    }
    if (nz > MAX_INDICATORS) ok = 0;
done:
    free(xml);
    if (!ok) fprintf(stderr, "%s: cannot read the model description\n", path);
    return ok;
}

static const variable_t *find(const char *name) {
    for (int i = 0; i < nvars; i++)
        if (strcmp(vars[i].name, name) == 0) return &vars[i];
    fprintf(stderr, "no variable %s\n", name);
    return NULL;
}

/* --- the FMU's functions -------------------------------------------------------------- */

static struct {
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2SetupExperimentTYPE *setup;
    fmi2EnterInitializationModeTYPE *enter_init;
    fmi2ExitInitializationModeTYPE *exit_init;
    fmi2TerminateTYPE *terminate;
    fmi2SetRealTYPE *set_real;
    fmi2SetIntegerTYPE *set_integer;
    fmi2SetBooleanTYPE *set_boolean;
    fmi2GetRealTYPE *get_real;
    fmi2DoStepTYPE *do_step;
    fmi2SetTimeTYPE *set_time;
    fmi2SetContinuousStatesTYPE *set_states;
    fmi2GetContinuousStatesTYPE *get_states;
    fmi2GetNominalsOfContinuousStatesTYPE *get_nominals;
    fmi2GetDerivativesTYPE *get_derivatives;
    fmi2GetEventIndicatorsTYPE *get_indicators;
    fmi2EnterEventModeTYPE *enter_event;
    fmi2NewDiscreteStatesTYPE *new_discrete_states;
    fmi2EnterContinuousTimeModeTYPE *enter_continuous;
    fmi2GetDirectionalDerivativeTYPE *directional_derivative;
} fmu;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    if (status == fmi2OK) return; /* only warnings and errors */
    fprintf(stderr, "[%s %d %s] ", name, (int)status, category);
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static int load(const char *dir) {
    char path[4096];
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, model_id);
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "dlopen: %s\n", dlerror()); return 0; }
#define LOAD(field, name)                                                                  \
    *(void **)&fmu.field = dlsym(lib, name);                                               \
    if (!fmu.field) { fprintf(stderr, "missing %s\n", name); return 0; }
    LOAD(instantiate, "fmi2Instantiate");
    LOAD(free_instance, "fmi2FreeInstance");
    LOAD(setup, "fmi2SetupExperiment");
    LOAD(enter_init, "fmi2EnterInitializationMode");
    LOAD(exit_init, "fmi2ExitInitializationMode");
    LOAD(terminate, "fmi2Terminate");
    LOAD(set_real, "fmi2SetReal");
    LOAD(set_integer, "fmi2SetInteger");
    LOAD(set_boolean, "fmi2SetBoolean");
    LOAD(get_real, "fmi2GetReal");
    LOAD(do_step, "fmi2DoStep");
    LOAD(set_time, "fmi2SetTime");
    LOAD(set_states, "fmi2SetContinuousStates");
    LOAD(get_states, "fmi2GetContinuousStates");
    LOAD(get_nominals, "fmi2GetNominalsOfContinuousStates");
    LOAD(get_derivatives, "fmi2GetDerivatives");
    LOAD(get_indicators, "fmi2GetEventIndicators");
    LOAD(enter_event, "fmi2EnterEventMode");
    LOAD(new_discrete_states, "fmi2NewDiscreteStates");
    LOAD(enter_continuous, "fmi2EnterContinuousTimeMode");
    LOAD(directional_derivative, "fmi2GetDirectionalDerivative");
#undef LOAD
    return 1;
}

#define CHECK(call)                                                                        \
    do {                                                                                   \
        if ((call) != fmi2OK) { fprintf(stderr, "%s: status is not fmi2OK\n", #call); return 0; } \
    } while (0)

/* In run_me: a failure releases what was allocated. */
#define TRY(call)                                                                          \
    do {                                                                                   \
        if ((call) != fmi2OK) { fprintf(stderr, "%s: status is not fmi2OK\n", #call); goto out; } \
    } while (0)

/* --- an experiment ------------------------------------------------------------------- */

typedef struct { const variable_t *var; double value; } setting_t;

static setting_t sets[MAX_SETS];
static int nsets = 0;
static double stop = 0.05, interval = 1e-5;
static long jac_every = 0; /* --jac-every: CVodeSetLSetupFrequency and CVodeSetJacEvalFrequency */
static int lmm = CV_BDF; /* --method bdf|adams: CVODE's linear multistep method */
static int max_order = 0; /* --max-order q: CVodeSetMaxOrd (0: the method's own, 5 or 12) */
static long nout = 0; /* output times t_k = k interval, k = 0 .. nout */
static fmi2ValueReference vr_dte;

static double cpu_now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int apply_settings(fmi2Component c) {
    for (int i = 0; i < nsets; i++) {
        fmi2ValueReference vr = sets[i].var->vr;
        if (sets[i].var->type == 'r') {
            fmi2Real v = sets[i].value;
            CHECK(fmu.set_real(c, &vr, 1, &v));
        } else if (sets[i].var->type == 'i') {
            fmi2Integer v = (fmi2Integer)sets[i].value;
            CHECK(fmu.set_integer(c, &vr, 1, &v));
        } else {
            fmi2Boolean v = sets[i].value != 0.0 ? fmi2True : fmi2False;
            CHECK(fmu.set_boolean(c, &vr, 1, &v));
        }
    }
    return 1;
}

static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* Co-Simulation from 0 to stop, mesh.dte into dte[0..nout]; rel_tol <= 0: the defaults. */
static int run_cs(double rel_tol, double *dte) {
    fmi2Component c = fmu.instantiate("cvode_master", fmi2CoSimulation, guid, "", &callbacks,
                                      fmi2False, fmi2False);
    if (!c) { fprintf(stderr, "fmi2Instantiate returned NULL\n"); return 0; }
    CHECK(fmu.setup(c, fmi2False, 0.0, 0.0, fmi2True, stop));
    if (!apply_settings(c)) return 0;
    if (rel_tol > 0.0) {
        const variable_t *r = find("solver.rel_tol"), *a = find("solver.abs_tol");
        if (!r || !a) return 0;
        fmi2ValueReference vr[2] = {r->vr, a->vr};
        fmi2Real v[2] = {rel_tol, rel_tol * 1e-4};
        CHECK(fmu.set_real(c, vr, 2, v));
    }
    CHECK(fmu.enter_init(c));
    CHECK(fmu.exit_init(c));
    CHECK(fmu.get_real(c, &vr_dte, 1, &dte[0]));
    for (long k = 0; k < nout; k++) {
        double t = (double)k * interval, next = (double)(k + 1) * interval;
        CHECK(fmu.do_step(c, t, next - t, fmi2True));
        CHECK(fmu.get_real(c, &vr_dte, 1, &dte[k + 1]));
    }
    CHECK(fmu.terminate(c));
    fmu.free_instance(c);
    return 1;
}

typedef struct {
    long steps, rhs, lin_rhs, jac, setups, newton, conv_fails, err_fails, roots;
} counters_t;

typedef struct {
    fmi2Component c;
    long dirder; /* fmi2GetDirectionalDerivative calls */
    int failed;
} me_t;

/* --profile: the wall time spent in the FMU's calls of each callback (CLOCK_MONOTONIC, read
 * before and after each callback's FMU calls). */
static int profile = 0;
static double in_rhs = 0.0, in_jac = 0.0, in_roots = 0.0;

static double wall_now(void) {
    if (!profile) return 0.0;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *data) {
    me_t *m = data;
    double t0 = wall_now();
    if (fmu.set_time(m->c, t) != fmi2OK || fmu.set_states(m->c, NV_DATA_S(y), (size_t)nx) != fmi2OK)
        return -1;
    fmi2Status s = fmu.get_derivatives(m->c, NV_DATA_S(ydot), (size_t)nx);
    in_rhs += wall_now() - t0;
    return s == fmi2OK ? 0 : s == fmi2Discard ? 1 : -1; /* fmi2Discard: CVODE retries smaller */
}

static int roots(sunrealtype t, N_Vector y, sunrealtype *g, void *data) {
    me_t *m = data;
    double t0 = wall_now();
    if (fmu.set_time(m->c, t) != fmi2OK || fmu.set_states(m->c, NV_DATA_S(y), (size_t)nx) != fmi2OK
        || fmu.get_indicators(m->c, g, (size_t)nz) != fmi2OK)
        return -1;
    in_roots += wall_now() - t0;
    return 0;
}

/* The exact Jacobian: column j = d(der)/d(state j), one directional derivative each. */
static int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *data,
                    N_Vector tmp1, N_Vector tmp2, N_Vector tmp3) {
    me_t *m = data;
    const fmi2Real one = 1.0;
    double t0 = wall_now();
    (void)fy; (void)tmp1; (void)tmp2; (void)tmp3;
    if (fmu.set_time(m->c, t) != fmi2OK || fmu.set_states(m->c, NV_DATA_S(y), (size_t)nx) != fmi2OK)
        return -1;
    for (int j = 0; j < nx; j++) {
        m->dirder++;
        if (fmu.directional_derivative(m->c, vr_der, (size_t)nx, &vr_state[j], 1, &one,
                                       SM_COLUMN_D(J, j)) != fmi2OK)
            return -1;
    }
    in_jac += wall_now() - t0;
    return 0;
}

/* The control: J = 0, which reduces Newton's iteration to a fixed-point one (the iteration
 * matrix I - gamma J becomes I). Where it does as well as the true Jacobian, the Jacobian does
 * not matter. */
static int zero_jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *data,
                         N_Vector tmp1, N_Vector tmp2, N_Vector tmp3) {
    (void)t; (void)y; (void)fy; (void)data; (void)tmp1; (void)tmp2; (void)tmp3;
    SUNMatZero(J);
    return 0;
}

static void add_counters(void *mem, counters_t *n) {
    long v;
    CVodeGetNumSteps(mem, &v); n->steps += v;
    CVodeGetNumRhsEvals(mem, &v); n->rhs += v;
    CVodeGetNumLinRhsEvals(mem, &v); n->lin_rhs += v;
    CVodeGetNumJacEvals(mem, &v); n->jac += v;
    CVodeGetNumLinSolvSetups(mem, &v); n->setups += v;
    CVodeGetNumNonlinSolvIters(mem, &v); n->newton += v;
    CVodeGetNumNonlinSolvConvFails(mem, &v); n->conv_fails += v;
    CVodeGetNumErrTestFails(mem, &v); n->err_fails += v;
}

/* Event mode until the discrete states converge, then continuous-time mode; 0 on failure. */
static int event_iteration(fmi2Component c, int *terminate) {
    fmi2EventInfo info;
    info.newDiscreteStatesNeeded = fmi2True;
    info.terminateSimulation = fmi2False;
    for (int i = 0; info.newDiscreteStatesNeeded && !info.terminateSimulation; i++) {
        if (i == 100) { fprintf(stderr, "fmi2NewDiscreteStates does not converge\n"); return 0; }
        CHECK(fmu.new_discrete_states(c, &info));
    }
    *terminate = info.terminateSimulation == fmi2True;
    CHECK(fmu.enter_continuous(c));
    return 1;
}

/* Model Exchange under CVODE from 0 to stop; mesh.dte into dte[0..nout]. */
enum { JAC_FD, JAC_FMU, JAC_ZERO };
static const char *const JAC_NAMES[] = {"fd", "fmu", "zero"};

static int run_me(double rtol, int kind, double *dte, counters_t *n, long *dirder) {
    SUNContext ctx = NULL;
    if (SUNContext_Create(NULL, &ctx) != 0) return 0;
    me_t m = {NULL, 0, 0};
    int ok = 0, terminate = 0;
    void *mem = NULL;
    N_Vector y = N_VNew_Serial(nx, ctx), atol = N_VNew_Serial(nx, ctx);
    SUNMatrix A = SUNDenseMatrix(nx, nx, ctx);
    SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
    memset(n, 0, sizeof *n);
    m.c = fmu.instantiate("cvode_master", fmi2ModelExchange, guid, "", &callbacks, fmi2False, fmi2False);
    if (!m.c) { fprintf(stderr, "fmi2Instantiate returned NULL\n"); goto out; }
    TRY(fmu.setup(m.c, fmi2False, 0.0, 0.0, fmi2True, stop));
    if (!apply_settings(m.c)) goto out;
    TRY(fmu.enter_init(m.c));
    TRY(fmu.exit_init(m.c));
    if (!event_iteration(m.c, &terminate)) goto out;
    TRY(fmu.get_states(m.c, NV_DATA_S(y), (size_t)nx));
    TRY(fmu.get_nominals(m.c, NV_DATA_S(atol), (size_t)nx));
    for (int i = 0; i < nx; i++) NV_Ith_S(atol, i) *= rtol;
    TRY(fmu.get_real(m.c, &vr_dte, 1, &dte[0]));

    mem = CVodeCreate(lmm, ctx);
    if (!mem || CVodeInit(mem, rhs, 0.0, y) != CV_SUCCESS
        || CVodeSVtolerances(mem, rtol, atol) != CV_SUCCESS
        || CVodeSetUserData(mem, &m) != CV_SUCCESS
        || (nz > 0 && CVodeRootInit(mem, nz, roots) != CV_SUCCESS)
        || CVodeSetLinearSolver(mem, LS, A) != CV_SUCCESS
        || (kind == JAC_FMU && CVodeSetJacFn(mem, jacobian) != CV_SUCCESS)
        || (kind == JAC_ZERO && CVodeSetJacFn(mem, zero_jacobian) != CV_SUCCESS)
        || CVodeSetMaxNumSteps(mem, 1000000) != CV_SUCCESS
        || (max_order > 0 && CVodeSetMaxOrd(mem, max_order) != CV_SUCCESS)
        || (jac_every > 0 && (CVodeSetLSetupFrequency(mem, jac_every) != CV_SUCCESS
                              || CVodeSetJacEvalFrequency(mem, jac_every) != CV_SUCCESS))
        || CVodeSetNoInactiveRootWarn(mem) != CV_SUCCESS) {
        fprintf(stderr, "CVODE set-up failed\n");
        goto out;
    }
    for (long k = 1; k <= nout && !terminate; k++) {
        double tout = (double)k * interval;
        sunrealtype t = 0.0;
        for (;;) {
            int flag = CVode(mem, tout, y, &t, CV_NORMAL);
            if (flag < 0) { fprintf(stderr, "CVode failed (%d) at t = %g\n", flag, (double)t); goto out; }
            TRY(fmu.set_time(m.c, t));
            TRY(fmu.set_states(m.c, NV_DATA_S(y), (size_t)nx));
            if (flag != CV_ROOT_RETURN) break;
            /* A state event: the FMU's event mode, then CVODE restarted from the event. */
            n->roots++;
            TRY(fmu.enter_event(m.c));
            if (!event_iteration(m.c, &terminate)) goto out;
            TRY(fmu.get_states(m.c, NV_DATA_S(y), (size_t)nx));
            add_counters(mem, n);
            if (CVodeReInit(mem, t, y) != CV_SUCCESS) { fprintf(stderr, "CVodeReInit failed\n"); goto out; }
            if (terminate || t >= tout) break;
        }
        TRY(fmu.get_real(m.c, &vr_dte, 1, &dte[k]));
    }
    if (terminate) { fprintf(stderr, "the FMU terminated the simulation\n"); goto out; }
    add_counters(mem, n);
    TRY(fmu.terminate(m.c));
    ok = 1;
out:
    if (m.c) fmu.free_instance(m.c);
    *dirder = m.dirder;
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(y);
    N_VDestroy(atol);
    SUNContext_Free(&ctx);
    return ok;
}

/* The largest |a - b| over [0, nout], relative to span. */
static double largest_difference(const double *a, const double *b, double span) {
    double worst = 0.0;
    for (long k = 0; k <= nout; k++) {
        double d = fabs(a[k] - b[k]);
        if (!(d <= worst)) worst = d; /* NaN wins */
    }
    return worst / span;
}

static int parse_list(const char *s, double *out, int max) {
    int n = 0;
    char *end;
    while (*s && n < max) {
        out[n++] = strtod(s, &end);
        if (end == s) return 0;
        s = *end == ',' ? end + 1 : end;
    }
    return n;
}

int main(int argc, char **argv) {
    double rtols[MAX_RTOLS] = {1e-6, 1e-8}, ref_rtol = 1e-10;
    int nrtols = 2, repeat = 1, want[3] = {1, 1, 0};
    if (argc < 2) {
        fprintf(stderr, "usage: cvode_master <unpacked FMU dir> [--stop s] [--interval s] [--rtol a,b]"
                        " [--ref-rtol r] [--repeat n] [--jac fd,fmu,zero] [--jac-every n] [--profile]"
                        " [--method bdf|adams] [--max-order q] [name=value]...\n");
        return 1;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", argv[1]);
    if (!read_model_description(path) || !load(argv[1])) return 2;
    if (nx == 0) { fprintf(stderr, "the FMU has no continuous states\n"); return 2; }
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : "";
        if (strcmp(a, "--stop") == 0) { stop = strtod(v, NULL); i++; }
        else if (strcmp(a, "--interval") == 0) { interval = strtod(v, NULL); i++; }
        else if (strcmp(a, "--rtol") == 0) { nrtols = parse_list(v, rtols, MAX_RTOLS); i++; }
        else if (strcmp(a, "--ref-rtol") == 0) { ref_rtol = strtod(v, NULL); i++; }
        else if (strcmp(a, "--repeat") == 0) { repeat = atoi(v); i++; }
        else if (strcmp(a, "--profile") == 0) profile = 1;
        else if (strcmp(a, "--jac-every") == 0) { jac_every = atol(v); i++; }
        else if (strcmp(a, "--max-order") == 0) { max_order = atoi(v); i++; }
        else if (strcmp(a, "--method") == 0) {
            if (strcmp(v, "bdf") == 0) lmm = CV_BDF;
            else if (strcmp(v, "adams") == 0) lmm = CV_ADAMS;
            else { fprintf(stderr, "bad --method %s (bdf or adams)\n", v); return 1; }
            i++;
        }
        else if (strcmp(a, "--jac") == 0) {
            for (int k = JAC_FD; k <= JAC_ZERO; k++) want[k] = strstr(v, JAC_NAMES[k]) != NULL;
            i++;
        } else if (strchr(a, '=') && nsets < MAX_SETS) {
            char name[128];
            size_t len = (size_t)(strchr(a, '=') - a);
            if (len >= sizeof name) return 1;
            memcpy(name, a, len);
            name[len] = '\0';
            if (!(sets[nsets].var = find(name)) || sets[nsets].var->type == 's') return 1;
            const char *value = strchr(a, '=') + 1;
            sets[nsets++].value = strcmp(value, "true") == 0 ? 1.0 : strcmp(value, "false") == 0 ? 0.0 : strtod(value, NULL);
        } else {
            fprintf(stderr, "bad argument %s\n", a);
            return 1;
        }
    }
    nout = lround(stop / interval);
    if (!(stop > 0.0) || !(interval > 0.0) || nout < 1 || nrtols < 1 || repeat < 1
        || fabs((double)nout * interval - stop) > 1e-9 * stop) {
        fprintf(stderr, "bad --stop, --interval, --rtol or --repeat\n");
        return 1;
    }
    const variable_t *dte_var = find("mesh.dte");
    if (!dte_var) return 2;
    vr_dte = dte_var->vr;
    double *ref = calloc((size_t)nout + 1, sizeof *ref), *dte = calloc((size_t)nout + 1, sizeof *dte),
           *fd = calloc((size_t)nout + 1, sizeof *fd);
    if (!ref || !dte || !fd) return 2;

    double t0 = cpu_now();
    if (!run_cs(ref_rtol, ref)) return 3;
    double t_ref = cpu_now() - t0, lo = ref[0], hi = ref[0];
    for (long k = 0; k <= nout; k++) {
        if (ref[k] < lo) lo = ref[k];
        if (ref[k] > hi) hi = ref[k];
    }
    double span = hi - lo;
    if (!(span > 0.0)) { fprintf(stderr, "mesh.dte of the reference has no range\n"); return 3; }
    printf("run=cs-ref rel_tol=%g abs_tol=%g cpu=%.4f states=%d indicators=%d outputs=%ld span=%.6e\n",
           ref_rtol, ref_rtol * 1e-4, t_ref, nx, nz, nout + 1, span);

    double t_cs = INFINITY;
    for (int r = 0; r < repeat; r++) {
        t0 = cpu_now();
        if (!run_cs(0.0, dte)) return 3;
        double t = cpu_now() - t0;
        if (t < t_cs) t_cs = t;
    }
    printf("run=cs cpu=%.4f ratio=1.00 err=%.2e\n", t_cs, largest_difference(dte, ref, span));
    fflush(stdout);

    for (int i = 0; i < nrtols; i++) {
        for (int kind = JAC_FD; kind <= JAC_ZERO; kind++) {
            if (!want[kind]) continue;
            counters_t n;
            long dirder = 0;
            double best = INFINITY, wall = 0.0;
            for (int r = 0; r < repeat; r++) {
                in_rhs = in_jac = in_roots = 0.0;
                double w0 = wall_now();
                t0 = cpu_now();
                if (!run_me(rtols[i], kind, dte, &n, &dirder)) return 4;
                double t = cpu_now() - t0;
                wall = wall_now() - w0;
                if (t < best) best = t;
            }
            printf("run=me jac=%s method=%s rtol=%g cpu=%.4f ratio=%.2f err=%.2e steps=%ld rhs=%ld lin_rhs=%ld"
                   " jac_evals=%ld dirder=%ld setups=%ld newton=%ld conv_fails=%ld err_fails=%ld events=%ld",
                   JAC_NAMES[kind], lmm == CV_ADAMS ? "adams" : "bdf", rtols[i], best, best / t_cs, largest_difference(dte, ref, span),
                   n.steps, n.rhs, n.lin_rhs, n.jac, dirder, n.setups, n.newton, n.conv_fails,
                   n.err_fails, n.roots);
            if (kind != JAC_FD && want[JAC_FD]) printf(" vs_fd=%.2e", largest_difference(dte, fd, span));
            if (profile) /* of the last run */
                printf(" wall=%.4f in_rhs=%.4f in_jac=%.4f in_roots=%.4f", wall, in_rhs, in_jac, in_roots);
            printf("\n");
            fflush(stdout);
            if (kind == JAC_FD) memcpy(fd, dte, ((size_t)nout + 1) * sizeof *fd);
        }
    }
    free(ref);
    free(dte);
    free(fd);
    return 0;
}
