/*
 * A plain Dormand-Prince 5(4) integrator of the Kahraman-Singh single-DOF gear equation, the
 * reference for benches/reduced_models.rs (the speed a lean C code reaches on the same motion):
 *
 *   x'' + 2 zeta x' + (1 - k1 cos(Omega tau)) g(x) = F_m + F_a Omega^2 cos(Omega tau),
 *   g(x) = x - 1 (x > 1), 0 (|x| <= 1), x + 1 (x < -1)
 *
 * with x the dynamic transmission error over the half backlash. PI step-size control and the
 * usual safety factors; the mixed error norm max|e_i| / (atol + rtol max(|y_i|, |y_new,i|)).
 *
 *   dp5_ks zeta k1 Omega F_m F_a x0 periods rtol atol [per_period file]
 *
 * prints: periods  cpu_seconds  rhs_evaluations  accepted_steps  rejected_steps  x(end)  x'(end)
 *
 * With per_period > 0 it also evaluates x at the per_period communication points of every
 * period, tau_k = k (2 pi / Omega) / per_period, by Hairer's dense output of DOPRI5 (the
 * coefficients only on the steps that hold a communication point), and writes them to `file`
 * as native doubles after the clock stops. The outputs do not change the steps taken.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double zeta, k1, w, fm, fa;
static long evaluations;

static void rhs(double t, const double y[2], double dy[2]) {
    double x = y[0], g = x > 1.0 ? x - 1.0 : (x < -1.0 ? x + 1.0 : 0.0);
    double c = cos(w * t);
    evaluations++;
    dy[0] = y[1];
    dy[1] = fm + fa * w * w * c - 2.0 * zeta * y[1] - (1.0 - k1 * c) * g;
}

int main(int argc, char **argv) {
    if (argc != 10 && argc != 12) {
        fprintf(stderr, "usage: dp5_ks zeta k1 Omega F_m F_a x0 periods rtol atol "
                        "[per_period file]\n");
        return 1;
    }
    zeta = atof(argv[1]); k1 = atof(argv[2]); w = atof(argv[3]);
    fm = atof(argv[4]); fa = atof(argv[5]);
    double y[2] = {atof(argv[6]), 0.0};
    long periods = atol(argv[7]);
    double rtol = atof(argv[8]), atol_ = atof(argv[9]);
    long per_period = argc == 12 ? atol(argv[10]) : 0, n_out = per_period * periods, next = 1;
    double *out = n_out > 0 ? malloc(n_out * sizeof(double)) : NULL;
    if (n_out > 0 && !out) return 1;
    const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    const double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15,
                 a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187,
                 a53 = 64448.0 / 6561, a54 = -212.0 / 729, a61 = 9017.0 / 3168,
                 a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656, b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192,
                 b5 = -2187.0 / 6784, b6 = 11.0 / 84, e1 = 71.0 / 57600, e3 = -71.0 / 16695,
                 e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40,
                 d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    double period = 2.0 * M_PI / w, t_end = periods * period, t = 0.0, h = 1e-3 * period;
    double k[7][2], yt[2], ynew[2], err_old = 1e-4;
    long accepted = 0, rejected = 0;
    clock_t start = clock();
    rhs(t, y, k[0]);
    while (t < t_end) {
        if (t + h > t_end) h = t_end - t;
        for (int i = 0; i < 2; i++) yt[i] = y[i] + h * a21 * k[0][i];
        rhs(t + c2 * h, yt, k[1]);
        for (int i = 0; i < 2; i++) yt[i] = y[i] + h * (a31 * k[0][i] + a32 * k[1][i]);
        rhs(t + c3 * h, yt, k[2]);
        for (int i = 0; i < 2; i++) yt[i] = y[i] + h * (a41 * k[0][i] + a42 * k[1][i] + a43 * k[2][i]);
        rhs(t + c4 * h, yt, k[3]);
        for (int i = 0; i < 2; i++)
            yt[i] = y[i] + h * (a51 * k[0][i] + a52 * k[1][i] + a53 * k[2][i] + a54 * k[3][i]);
        rhs(t + c5 * h, yt, k[4]);
        for (int i = 0; i < 2; i++)
            yt[i] = y[i] + h * (a61 * k[0][i] + a62 * k[1][i] + a63 * k[2][i] + a64 * k[3][i] +
                                a65 * k[4][i]);
        rhs(t + h, yt, k[5]);
        for (int i = 0; i < 2; i++)
            ynew[i] = y[i] + h * (b1 * k[0][i] + b3 * k[2][i] + b4 * k[3][i] + b5 * k[4][i] +
                                  b6 * k[5][i]);
        rhs(t + h, ynew, k[6]);
        double err = 0.0;
        for (int i = 0; i < 2; i++) {
            double e = h * (e1 * k[0][i] + e3 * k[2][i] + e4 * k[3][i] + e5 * k[4][i] +
                            e6 * k[5][i] + e7 * k[6][i]);
            double sc = atol_ + rtol * fmax(fabs(y[i]), fabs(ynew[i]));
            err = fmax(err, fabs(e) / sc);
        }
        if (err <= 1.0) {
            double t_new = t + h;
            if (next <= n_out && next * period / per_period <= t_new) {
                double r[5][2];
                for (int i = 0; i < 2; i++) {
                    double ydiff = ynew[i] - y[i], bspl = h * k[0][i] - ydiff;
                    r[0][i] = y[i];
                    r[1][i] = ydiff;
                    r[2][i] = bspl;
                    r[3][i] = ydiff - h * k[6][i] - bspl;
                    r[4][i] = h * (d1 * k[0][i] + d3 * k[2][i] + d4 * k[3][i] + d5 * k[4][i] +
                                   d6 * k[5][i] + d7 * k[6][i]);
                }
                for (; next <= n_out && next * period / per_period <= t_new; next++) {
                    double th = (next * period / per_period - t) / h, th1 = 1.0 - th;
                    out[next - 1] =
                        r[0][0] + th * (r[1][0] + th1 * (r[2][0] + th * (r[3][0] + th1 * r[4][0])));
                }
            }
            t = t_new;
            y[0] = ynew[0]; y[1] = ynew[1];
            k[0][0] = k[6][0]; k[0][1] = k[6][1];
            accepted++;
            double fac = 0.9 * pow(err > 1e-10 ? err : 1e-10, -0.7 / 5) * pow(err_old, 0.4 / 5);
            h *= fmin(5.0, fmax(0.2, fac));
            err_old = fmax(err, 1e-4);
        } else {
            h *= fmax(0.2, 0.9 * pow(err, -0.2));
            rejected++;
        }
    }
    double cpu = (double)(clock() - start) / CLOCKS_PER_SEC;
    /* The last step ends at t_end up to rounding: a point it did not reach is the end state. */
    for (; next <= n_out; next++) out[next - 1] = y[0];
    if (n_out > 0) {
        FILE *f = fopen(argv[11], "wb");
        if (!f || fwrite(out, sizeof(double), n_out, f) != (size_t)n_out || fclose(f)) return 1;
        free(out);
    }
    printf("%ld %.6f %ld %ld %ld %.17g %.17g\n", periods, cpu, evaluations, accepted, rejected,
           y[0], y[1]);
    return 0;
}
