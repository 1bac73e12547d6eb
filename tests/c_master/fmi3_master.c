/*
 * A portable C co-simulation master for FMI 3.0 (the platform test of the aarch64-linux binary):
 * compiled for the build machine and for aarch64 Linux (run under qemu-user), it runs one
 * Co-Simulation instance of any of the project's FMUs from its unpacked shared library through
 * the fmi3* functions only, with the types of fmi_headers/fmi3FunctionTypes.h. The same
 * interface as platform_master.c (FMI 2.0), read by the same master_run.h:
 *
 *   fmi3_master <library> <instantiation token> <stop time> <steps> <every>
 *               [r|i|b:<vr>=<value>]... -- <vr>...
 *
 * Sets the parameters (r: Float64, i: Int32, b: Boolean), enters Initialization Mode with the
 * stop time, takes <steps> equal communication steps up to it, and prints "t v1 v2 ..."
 * (%.17g, the Float64 outputs given after "--") at t = 0 and after every <every>-th step.
 * Exits non-zero on any status other than fmi3OK.
 *
 * FMI3_MASTER_FPENV (upward, downward, towardzero, ftz or a combination such as upward-ftz)
 * makes every FMI call under that floating-point environment, as a hostile host would leave it
 * (aarch64: FPCR's rounding mode and FZ; x86_64: MXCSR's rounding, FTZ and DAZ), while the
 * master's own arithmetic and printing stay in round-to-nearest; after each call the master
 * checks that the FMU gave the environment back unchanged (exit 5 otherwise).
 */
#include <dlfcn.h>
#include <fenv.h>
#include "fmi3FunctionTypes.h"
#define MASTER_VR fmi3ValueReference
#include "master_run.h"

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category, message);
}

#define LOAD(var, type, name)                                                  \
    type *var = (type *)dlsym(lib, name);                                      \
    if (!var) { fprintf(stderr, "missing %s\n", name); return 2; }

/* The FP control register: FPCR on aarch64, MXCSR's control bits on x86_64. */
static unsigned long long fp_control(void) {
#if defined(__aarch64__)
    unsigned long long v;
    __asm__ volatile("mrs %0, fpcr" : "=r"(v));
    return v;
#elif defined(__x86_64__)
    unsigned int v;
    __asm__ volatile("stmxcsr %0" : "=m"(v));
    return v & 0xFFC0u;
#else
    return 0;
#endif
}

static void set_fp_control(unsigned long long v) {
#if defined(__aarch64__)
    __asm__ volatile("msr fpcr, %0" : : "r"(v));
#elif defined(__x86_64__)
    unsigned int w = (unsigned int)v;
    __asm__ volatile("ldmxcsr %0" : : "m"(w));
#else
    (void)v;
#endif
}

/* The master's environment, the one its FMI calls are made under, and whether they differ. */
static unsigned long long own_env, host_env;
static int hostile;

static int setup_fp_environment(void) {
    const char *e = getenv("FMI3_MASTER_FPENV");
    own_env = host_env = fp_control();
    if (!e || !*e) return 0;
    int mode = strstr(e, "upward") ? FE_UPWARD
             : strstr(e, "downward") ? FE_DOWNWARD
             : strstr(e, "towardzero") ? FE_TOWARDZERO : FE_TONEAREST;
    if (fesetround(mode) != 0) return -1;
    unsigned long long v = fp_control();
    if (strstr(e, "ftz")) {
#if defined(__aarch64__)
        v |= 1ull << 24; /* FZ */
#elif defined(__x86_64__)
        v |= 0x8040u; /* FTZ, DAZ */
#endif
    }
    host_env = v;
    fesetround(FE_TONEAREST);
    set_fp_control(own_env);
    hostile = host_env != own_env;
    return hostile ? 0 : -1;
}

#define EXPECT(call)                                                               \
    do {                                                                           \
        if (hostile) set_fp_control(host_env);                                     \
        fmi3Status status_ = (call);                                               \
        if (hostile) {                                                             \
            unsigned long long now_ = fp_control();                                \
            set_fp_control(own_env);                                               \
            if (now_ != host_env) {                                                \
                fprintf(stderr, "%s changed the caller's FP environment\n", #call);\
                return 5;                                                          \
            }                                                                      \
        }                                                                          \
        if (status_ != fmi3OK) {                                                   \
            fprintf(stderr, "%s: status is not fmi3OK\n", #call);                  \
            return 3;                                                              \
        }                                                                          \
    } while (0)

int main(int argc, char **argv) {
    struct run run;
    if (parse_run(argc, argv, "fmi3_master lib token stop steps every [r|i|b:vr=value]... -- vr...", &run)) return 1;
    void *lib = dlopen(run.library, RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "cannot load %s: %s\n", run.library, dlerror()); return 2; }
    LOAD(instantiate, fmi3InstantiateCoSimulationTYPE, "fmi3InstantiateCoSimulation");
    LOAD(enter, fmi3EnterInitializationModeTYPE, "fmi3EnterInitializationMode");
    LOAD(exit_init, fmi3ExitInitializationModeTYPE, "fmi3ExitInitializationMode");
    LOAD(set_float64, fmi3SetFloat64TYPE, "fmi3SetFloat64");
    LOAD(set_int32, fmi3SetInt32TYPE, "fmi3SetInt32");
    LOAD(set_boolean, fmi3SetBooleanTYPE, "fmi3SetBoolean");
    LOAD(get_float64, fmi3GetFloat64TYPE, "fmi3GetFloat64");
    LOAD(do_step, fmi3DoStepTYPE, "fmi3DoStep");
    LOAD(terminate, fmi3TerminateTYPE, "fmi3Terminate");
    LOAD(free_instance, fmi3FreeInstanceTYPE, "fmi3FreeInstance");

    if (setup_fp_environment() != 0) { fprintf(stderr, "bad FMI3_MASTER_FPENV\n"); return 1; }
    fmi3Instance c = instantiate("fmi3_master", run.token, "", fmi3False, fmi3False, fmi3False,
                                 fmi3False, NULL, 0, NULL, logger, NULL);
    if (!c) { fprintf(stderr, "fmi3InstantiateCoSimulation returned NULL\n"); return 4; }

    for (size_t j = 0; j < run.n_settings; j++) {
        const struct setting *s = &run.settings[j];
        fmi3Float64 r = s->value;
        fmi3Int32 i = (fmi3Int32)s->value;
        fmi3Boolean b = s->value != 0.0 ? fmi3True : fmi3False;
        if (s->kind == 'r') EXPECT(set_float64(c, &s->vr, 1, &r, 1));
        if (s->kind == 'i') EXPECT(set_int32(c, &s->vr, 1, &i, 1));
        if (s->kind == 'b') EXPECT(set_boolean(c, &s->vr, 1, &b, 1));
    }
    fmi3Float64 out[MAX_VARS];
    size_t n = run.n_outputs;

    EXPECT(enter(c, fmi3False, 0.0, 0.0, fmi3True, run.stop));
    EXPECT(exit_init(c));
    for (long k = 0; k <= run.steps; k++) {
        double t = point(&run, k);
        if (reported(&run, k)) {
            EXPECT(get_float64(c, run.outputs, n, out, n));
            print_row(t, out, n);
        }
        if (k < run.steps) {
            double next = point(&run, k + 1);
            /* Computed here, in the master's own environment, not in the one of the call: a
               volatile store is ordered before the FP-control write of EXPECT, where the
               compiler could move plain arithmetic past it. */
            volatile double at = t, step = next - t;
            fmi3Boolean event, terminate_now, early;
            fmi3Float64 last;
            EXPECT(do_step(c, at, step, fmi3True, &event, &terminate_now, &early, &last));
        }
    }
    EXPECT(terminate(c));
    free_instance(c);
    dlclose(lib);
    return 0;
}
