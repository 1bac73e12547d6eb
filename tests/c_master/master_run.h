/*
 * The command line of the platform masters, platform_master.c (FMI 2.0) and fmi3_master.c
 * (FMI 3.0), which differ only in their FMI calls:
 *
 *   <master> <library> <guid or token> <stop time> <steps> <every> [r|i|b:<vr>=<value>]... -- <vr>...
 *
 * The includer defines MASTER_VR, its standard's value-reference type. At most MAX_VARS
 * parameters and MAX_VARS outputs.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_VARS 64

/* One parameter to set: its kind (r: Real, i: Integer, b: Boolean), value reference, value. */
struct setting {
    char kind;
    MASTER_VR vr;
    double value;
};

/* The run the command line asks for. */
struct run {
    const char *library, *token;
    double stop;
    long steps, every;
    struct setting settings[MAX_VARS];
    size_t n_settings;
    MASTER_VR outputs[MAX_VARS];
    size_t n_outputs;
};

/* Reads the command line into `r`; on a bad one, prints why (with `usage`) and returns 1. */
static int parse_run(int argc, char **argv, const char *usage, struct run *r) {
    if (argc < 7) {
        fprintf(stderr, "usage: %s\n", usage);
        return 1;
    }
    r->library = argv[1];
    r->token = argv[2];
    r->stop = strtod(argv[3], NULL);
    r->steps = strtol(argv[4], NULL, 10);
    r->every = strtol(argv[5], NULL, 10);
    if (!(r->stop > 0.0) || r->steps <= 0 || r->every <= 0) { fprintf(stderr, "bad stop/steps/every\n"); return 1; }
    int i = 6;
    for (r->n_settings = 0; i < argc && strcmp(argv[i], "--") != 0; i++) {
        const char *rest = argv[i] + 2;
        const char *eq = strchr(rest, '=');
        if (argv[i][1] != ':' || !eq) { fprintf(stderr, "bad parameter %s\n", argv[i]); return 1; }
        if (!strchr("rib", argv[i][0])) { fprintf(stderr, "bad parameter kind in %s\n", argv[i]); return 1; }
        if (r->n_settings == MAX_VARS) { fprintf(stderr, "more than %d parameters\n", MAX_VARS); return 1; }
        struct setting s = {argv[i][0], (MASTER_VR)strtoul(rest, NULL, 10), strtod(eq + 1, NULL)};
        r->settings[r->n_settings++] = s;
    }
    for (r->n_outputs = 0, i = i + 1; i < argc && r->n_outputs < MAX_VARS; i++)
        r->outputs[r->n_outputs++] = (MASTER_VR)strtoul(argv[i], NULL, 10);
    return 0;
}

/* Communication point k: t_k = k h, so that every platform takes exactly the same points. */
static double point(const struct run *r, long k) {
    double h = r->stop / (double)r->steps;
    return (double)k * h;
}

/* Whether the outputs are printed at point k: every `every`-th one and the last. */
static int reported(const struct run *r, long k) {
    return k % r->every == 0 || k == r->steps;
}

/* Prints one line "t v1 v2 ..." (%.17g). */
static void print_row(double t, const double *values, size_t n) {
    printf("%.17g", t);
    for (size_t j = 0; j < n; j++) printf(" %.17g", values[j]);
    printf("\n");
}
