/*
 * A portable C co-simulation master for the platform tests: the same source is compiled for
 * Linux (dlopen) and, with mingw-w64, for Windows (LoadLibrary, run under wine), and runs one
 * instance of any of the project's FMUs from its unpacked shared library, using only the types
 * of fmi_headers/fmi2FunctionTypes.h.
 *
 *   platform_master <library> <guid> <stop time> <steps> <every> [r|i|b:<vr>=<value>]... -- <vr>...
 *
 * Sets the parameters (r: Real, i: Integer, b: Boolean), initializes with the stop time,
 * takes <steps> equal communication steps up to it, and prints "t v1 v2 ..." (%.17g, the
 * Real outputs given after "--") at t = 0 and after every <every>-th step. Exits non-zero on
 * any status other than fmi2OK.
 */
#include <stdarg.h>
#include "fmi2FunctionTypes.h"
#define MASTER_VR fmi2ValueReference
#include "master_run.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library_t lib, const char *name) {
    return (void *)(intptr_t)GetProcAddress(lib, name);
}
static void close_library(library_t lib) { FreeLibrary(lib); }
static const char *load_error(void) { return "LoadLibrary failed"; }
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library_t lib, const char *name) { return dlsym(lib, name); }
static void close_library(library_t lib) { dlclose(lib); }
static const char *load_error(void) { return dlerror(); }
#endif

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", name, (int)status, category);
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

#define LOAD(var, type, name)                                                  \
    type *var = (type *)symbol(lib, name);                                     \
    if (!var) { fprintf(stderr, "missing %s\n", name); return 2; }

#define EXPECT(call)                                                           \
    if ((call) != fmi2OK) { fprintf(stderr, "%s: status is not fmi2OK\n", #call); return 3; }

int main(int argc, char **argv) {
    struct run run;
    if (parse_run(argc, argv, "platform_master lib guid stop steps every [r|i|b:vr=value]... -- vr...", &run)) return 1;
    library_t lib = open_library(run.library);
    if (!lib) { fprintf(stderr, "cannot load %s: %s\n", run.library, load_error()); return 2; }
    LOAD(instantiate, fmi2InstantiateTYPE, "fmi2Instantiate");
    LOAD(setup, fmi2SetupExperimentTYPE, "fmi2SetupExperiment");
    LOAD(enter, fmi2EnterInitializationModeTYPE, "fmi2EnterInitializationMode");
    LOAD(exit_init, fmi2ExitInitializationModeTYPE, "fmi2ExitInitializationMode");
    LOAD(set_real, fmi2SetRealTYPE, "fmi2SetReal");
    LOAD(set_integer, fmi2SetIntegerTYPE, "fmi2SetInteger");
    LOAD(set_boolean, fmi2SetBooleanTYPE, "fmi2SetBoolean");
    LOAD(get_real, fmi2GetRealTYPE, "fmi2GetReal");
    LOAD(do_step, fmi2DoStepTYPE, "fmi2DoStep");
    LOAD(terminate, fmi2TerminateTYPE, "fmi2Terminate");
    LOAD(free_instance, fmi2FreeInstanceTYPE, "fmi2FreeInstance");

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("platform_master", fmi2CoSimulation, run.token, "", &cb, fmi2False, fmi2False);
    if (!c) { fprintf(stderr, "fmi2Instantiate returned NULL\n"); return 4; }
    EXPECT(setup(c, fmi2False, 0.0, 0.0, fmi2True, run.stop));

    for (size_t j = 0; j < run.n_settings; j++) {
        const struct setting *s = &run.settings[j];
        fmi2Real r = s->value;
        fmi2Integer i = (fmi2Integer)s->value;
        fmi2Boolean b = s->value != 0.0 ? fmi2True : fmi2False;
        if (s->kind == 'r') EXPECT(set_real(c, &s->vr, 1, &r));
        if (s->kind == 'i') EXPECT(set_integer(c, &s->vr, 1, &i));
        if (s->kind == 'b') EXPECT(set_boolean(c, &s->vr, 1, &b));
    }
    fmi2Real out[MAX_VARS];

    EXPECT(enter(c));
    EXPECT(exit_init(c));
    for (long k = 0; k <= run.steps; k++) {
        double t = point(&run, k);
        if (reported(&run, k)) {
            EXPECT(get_real(c, run.outputs, run.n_outputs, out));
            print_row(t, out, run.n_outputs);
        }
        if (k < run.steps) {
            double next = point(&run, k + 1);
            EXPECT(do_step(c, t, next - t, fmi2True));
        }
    }
    EXPECT(terminate(c));
    free_instance(c);
    close_library(lib);
    return 0;
}
