/*
 * A portable C co-simulation master for FMI 3.0 (the platform test of the aarch64-linux binary):
 * compiled for the build machine and for aarch64 Linux (run under qemu-user), it runs one
 * Co-Simulation instance of any of the project's FMUs from its unpacked shared library through
 * the fmi3* functions only, with the types of fmi_headers/fmi3FunctionTypes.h. The same
 * interface as platform_master.c (FMI 2.0):
 *
 *   fmi3_master <library> <instantiation token> <stop time> <steps> <every>
 *               [r|i|b:<vr>=<value>]... -- <vr>...
 *
 * Sets the parameters (r: Float64, i: Int32, b: Boolean), enters Initialization Mode with the
 * stop time, takes <steps> equal communication steps up to it, and prints "t v1 v2 ..."
 * (%.17g, the Float64 outputs given after "--") at t = 0 and after every <every>-th step.
 * Exits non-zero on any status other than fmi3OK.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3FunctionTypes.h"

#define MAX_VARS 64

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category, message);
}

#define LOAD(var, type, name)                                                  \
    type *var = (type *)dlsym(lib, name);                                      \
    if (!var) { fprintf(stderr, "missing %s\n", name); return 2; }

#define EXPECT(call)                                                           \
    if ((call) != fmi3OK) { fprintf(stderr, "%s: status is not fmi3OK\n", #call); return 3; }

int main(int argc, char **argv) {
    if (argc < 7) {
        fprintf(stderr, "usage: fmi3_master lib token stop steps every [r|i|b:vr=value]... -- vr...\n");
        return 1;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "cannot load %s: %s\n", argv[1], dlerror()); return 2; }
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

    const char *token = argv[2];
    double stop = strtod(argv[3], NULL);
    long steps = strtol(argv[4], NULL, 10);
    long every = strtol(argv[5], NULL, 10);
    if (!(stop > 0.0) || steps <= 0 || every <= 0) { fprintf(stderr, "bad stop/steps/every\n"); return 1; }

    fmi3Instance c = instantiate("fmi3_master", token, "", fmi3False, fmi3False, fmi3False,
                                 fmi3False, NULL, 0, NULL, logger, NULL);
    if (!c) { fprintf(stderr, "fmi3InstantiateCoSimulation returned NULL\n"); return 4; }

    int i = 6;
    for (; i < argc && strcmp(argv[i], "--") != 0; i++) {
        char kind = argv[i][0];
        const char *rest = argv[i] + 2;
        const char *eq = strchr(rest, '=');
        if (argv[i][1] != ':' || !eq) { fprintf(stderr, "bad parameter %s\n", argv[i]); return 1; }
        fmi3ValueReference vr = (fmi3ValueReference)strtoul(rest, NULL, 10);
        double value = strtod(eq + 1, NULL);
        if (kind == 'r') {
            fmi3Float64 v = value;
            EXPECT(set_float64(c, &vr, 1, &v, 1));
        } else if (kind == 'i') {
            fmi3Int32 v = (fmi3Int32)value;
            EXPECT(set_int32(c, &vr, 1, &v, 1));
        } else if (kind == 'b') {
            fmi3Boolean v = value != 0.0 ? fmi3True : fmi3False;
            EXPECT(set_boolean(c, &vr, 1, &v, 1));
        } else {
            fprintf(stderr, "bad parameter kind in %s\n", argv[i]);
            return 1;
        }
    }
    fmi3ValueReference vr_out[MAX_VARS];
    fmi3Float64 out[MAX_VARS];
    size_t n = 0;
    for (i = i + 1; i < argc && n < MAX_VARS; i++) vr_out[n++] = (fmi3ValueReference)strtoul(argv[i], NULL, 10);

    EXPECT(enter(c, fmi3False, 0.0, 0.0, fmi3True, stop));
    EXPECT(exit_init(c));
    double h = stop / (double)steps;
    for (long k = 0; k <= steps; k++) {
        /* t_k = k h, so that every platform takes exactly the same communication points. */
        double t = (double)k * h;
        if (k % every == 0 || k == steps) {
            EXPECT(get_float64(c, vr_out, n, out, n));
            printf("%.17g", t);
            for (size_t j = 0; j < n; j++) printf(" %.17g", out[j]);
            printf("\n");
        }
        if (k < steps) {
            double next = (double)(k + 1) * h;
            fmi3Boolean event, terminate_now, early;
            fmi3Float64 last;
            EXPECT(do_step(c, t, next - t, fmi3True, &event, &terminate_now, &early, &last));
        }
    }
    EXPECT(terminate(c));
    free_instance(c);
    dlclose(lib);
    return 0;
}
