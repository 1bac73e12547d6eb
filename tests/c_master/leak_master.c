/*
 * A C master for the leak check (scripts/leak-check.sh runs it under valgrind): runs many
 * instances of an unpacked FMU's shared library one after the other and frees them all.
 *
 *   leak_master <library.so> <guid> <instances> <steps> <vr stiffness_model> <vr roughness>
 *               <vr friction> <vr Real output> [forget]
 *
 * Each instance: harmonic stiffness, roughness and friction off (cheap); a few steps; an FMU
 * state saved, serialized, deserialized, restored and freed; refused calls (their messages are
 * allocated and freed too); every third instance frees its states itself, the others leave
 * them to fmi2FreeInstance, and every fifth is freed without fmi2Terminate. A wrong GUID and a
 * corrupted serialized state are refused, and so are a forged handle (a heap block with an old
 * instance header), the same block after free() and every freed instance's handle. With "forget" the last instance is not freed: the leak
 * check's self-test, which valgrind must report as lost. Exits non-zero on any unexpected status.
 */
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2FunctionTypes.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    /* Quiet: the messages are only counted, formatting is the C master test's job. */
    (void)name; (void)status; (void)category; (void)message;
    (*(long *)env)++;
}

#define LOAD(var, type, name)                                                  \
    type *var = (type *)dlsym(lib, name);                                      \
    if (!var) { fprintf(stderr, "missing %s\n", name); return 2; }

#define EXPECT(call, status)                                                   \
    if ((call) != (status)) {                                                  \
        fprintf(stderr, "instance %d: %s: unexpected status\n", k, #call);     \
        return 3;                                                              \
    }

int main(int argc, char **argv) {
    if (argc != 9 && argc != 10) {
        fprintf(stderr, "usage: leak_master lib.so guid instances steps vr_model vr_rough "
                        "vr_friction vr_out\n");
        return 1;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "dlopen: %s\n", dlerror()); return 2; }
    LOAD(instantiate, fmi2InstantiateTYPE, "fmi2Instantiate");
    LOAD(free_instance, fmi2FreeInstanceTYPE, "fmi2FreeInstance");
    LOAD(setup, fmi2SetupExperimentTYPE, "fmi2SetupExperiment");
    LOAD(enter, fmi2EnterInitializationModeTYPE, "fmi2EnterInitializationMode");
    LOAD(exit_init, fmi2ExitInitializationModeTYPE, "fmi2ExitInitializationMode");
    LOAD(set_integer, fmi2SetIntegerTYPE, "fmi2SetInteger");
    LOAD(set_boolean, fmi2SetBooleanTYPE, "fmi2SetBoolean");
    LOAD(set_real, fmi2SetRealTYPE, "fmi2SetReal");
    LOAD(get_real, fmi2GetRealTYPE, "fmi2GetReal");
    LOAD(do_step, fmi2DoStepTYPE, "fmi2DoStep");
    LOAD(terminate, fmi2TerminateTYPE, "fmi2Terminate");
    LOAD(get_state, fmi2GetFMUstateTYPE, "fmi2GetFMUstate");
    LOAD(set_state, fmi2SetFMUstateTYPE, "fmi2SetFMUstate");
    LOAD(free_state, fmi2FreeFMUstateTYPE, "fmi2FreeFMUstate");
    LOAD(state_size, fmi2SerializedFMUstateSizeTYPE, "fmi2SerializedFMUstateSize");
    LOAD(serialize, fmi2SerializeFMUstateTYPE, "fmi2SerializeFMUstate");
    LOAD(deserialize, fmi2DeSerializeFMUstateTYPE, "fmi2DeSerializeFMUstate");

    long messages = 0;
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, &messages};
    int n = atoi(argv[3]), steps = atoi(argv[4]);
    fmi2ValueReference vr_model = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
    fmi2ValueReference vr_rough = (fmi2ValueReference)strtoul(argv[6], NULL, 10);
    fmi2ValueReference vr_friction = (fmi2ValueReference)strtoul(argv[7], NULL, 10);
    fmi2ValueReference vr_out = (fmi2ValueReference)strtoul(argv[8], NULL, 10);
    fmi2Integer harmonic = 2;
    fmi2Boolean off = fmi2False;
    fmi2Real h = 1e-5, out = 0.0, nan = strtod("nan", NULL);
    int k = -1;
    if (instantiate("bad", fmi2CoSimulation, "{wrong}", "", &cb, fmi2False, fmi2False)) {
        fprintf(stderr, "a wrong GUID was accepted\n");
        return 4;
    }
    /* Handles that were never instances: a heap block carrying what used to be an instance's
     * header (the FMI 2.0 magic and the model tag, FNV-1a-64 of the GUID), then the same block
     * freed: refused without a read of either (valgrind would report an invalid read). */
    unsigned long long *forged = calloc(8, sizeof *forged), tag = 0xcbf29ce484222325ULL;
    for (const char *p = argv[2]; *p; p++) tag = (tag ^ (unsigned char)*p) * 0x100000001b3ULL;
    forged[0] = 0x464d4932494e5354ULL; /* "FMI2INST" */
    forged[1] = tag;
    EXPECT(do_step((fmi2Component)forged, 0.0, h, fmi2True), fmi2Error);
    EXPECT(setup((fmi2Component)forged, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Error);
    free_instance((fmi2Component)forged);
    uintptr_t dangling = (uintptr_t)forged;
    free(forged);
    EXPECT(do_step((fmi2Component)dangling, 0.0, h, fmi2True), fmi2Error);
    free_instance((fmi2Component)dangling);
    for (k = 0; k < n; k++) {
        fmi2Component c = instantiate("leak", fmi2CoSimulation, argv[2], "", &cb, fmi2False,
                                      k % 7 == 0 ? fmi2True : fmi2False);
        if (!c) { fprintf(stderr, "instance %d: fmi2Instantiate returned NULL\n", k); return 4; }
        EXPECT(setup(c, fmi2False, 0.0, 0.0, fmi2True, 1.0), fmi2OK);
        EXPECT(set_integer(c, &vr_model, 1, &harmonic), fmi2OK);
        EXPECT(set_boolean(c, &vr_rough, 1, &off), fmi2OK);
        EXPECT(set_boolean(c, &vr_friction, 1, &off), fmi2OK);
        EXPECT(set_real(c, &vr_out, 1, &out), fmi2Error); /* an output */
        EXPECT(enter(c), fmi2OK);
        EXPECT(exit_init(c), fmi2OK);
        fmi2Real t = 0.0;
        for (int i = 0; i < steps; i++, t += h) EXPECT(do_step(c, t, h, fmi2True), fmi2OK);
        EXPECT(do_step(c, t, nan, fmi2True), fmi2Error);

        fmi2FMUstate saved = NULL, copy = NULL;
        EXPECT(get_state(c, &saved), fmi2OK);
        size_t size = 0;
        EXPECT(state_size(c, saved, &size), fmi2OK);
        fmi2Byte *bytes = malloc(size);
        EXPECT(serialize(c, saved, bytes, size), fmi2OK);
        EXPECT(deserialize(c, bytes, size, &copy), fmi2OK);
        bytes[size / 2] ^= 0x5a;
        fmi2FMUstate corrupted = NULL;
        EXPECT(deserialize(c, bytes, size, &corrupted), fmi2Error);
        free(bytes);
        EXPECT(do_step(c, t, h, fmi2True), fmi2OK);
        EXPECT(set_state(c, copy), fmi2OK);
        EXPECT(do_step(c, t, h, fmi2True), fmi2OK);
        EXPECT(get_real(c, &vr_out, 1, &out), fmi2OK);
        if (k % 3 == 0) {
            EXPECT(free_state(c, &saved), fmi2OK);
            EXPECT(free_state(c, &copy), fmi2OK);
        }
        if (k % 5 != 0) EXPECT(terminate(c), fmi2OK);
        if (argc == 10 && k == n - 1) continue; /* self-test: forget the last instance */
        free_instance(c);
        /* The freed handle: refused without a read of the freed memory (valgrind would report
         * one), and freeing it again does nothing. */
        EXPECT(do_step(c, t, h, fmi2True), fmi2Error);
        EXPECT(terminate(c), fmi2Error);
        free_instance(c);
    }
    dlclose(lib);
    printf("%d instances, %ld log messages, last output %.17g\n", n, messages, out);
    return 0;
}
