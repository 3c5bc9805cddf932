/* bench/orbit_hand.c - inputs/orbit.mg written by hand: the same ODE, the same CVODE settings
 * and the same output files as `./orbit -q --no-plot`, to time mgc's program against.
 *
 *   orbit_hand [--flush] [TFINAL_HOURS]      (default 48 hours, as in orbit.mg)
 *
 * Writes orbit.1 (x, y in km) and orbit.2 (t, theta, r, x, y, HConstant, KePe) in the
 * current directory, in the format of language.md 10.4 (" %- 14.6E" rows), byte for byte
 * what ./orbit writes (bench/run.sh compares them). The integrator is the one libmgrt sets
 * up (runtime/mgrt_cvode.c): CV_ADAMS with the fixed-point nonlinear solver (m = 0),
 * relError 1e-8, absError 1e-7, maximum step tStep = 0.2 hours, stop time tFinal, at most
 * 1e6 internal steps per print interval; print times t_i = i*tStep while
 * t_i < tFinal - 1e-7*tStep, then tFinal.
 *
 * A hand-written program lets stdio buffer its files. libmgrt flushes every row (so that
 * a failed run keeps its rows); --flush does the same, to measure what that costs.
 *
 *   cc -O2 bench/orbit_hand.c -lsundials_cvode -lsundials_nvecserial -lm */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_types.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

static const double G = 6.67e-11, mE = 5.9700000000000003e+24, m = 200.0;

static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void *data)
{
    const double *y = N_VGetArrayPointer(yv);
    double *dy = N_VGetArrayPointer(ydot);
    const double r = y[0], r_d = y[2], theta_d = y[3];
    (void)t;
    (void)data;
    dy[0] = r_d;
    dy[1] = theta_d;
    dy[2] = r*theta_d*theta_d - G*mE/(r*r);
    dy[3] = -2*theta_d*r_d/r;
    return 0;
}

static int flush_rows;

static void row(FILE *f1, FILE *f2, double t, const double *y)
{
    const double r = y[0], theta = y[1], r_d = y[2], theta_d = y[3];
    const double x = r*cos(theta), yy = r*sin(theta);
    const double H = m*r*r*theta_d;
    const double KePe = -G*mE*m/r + 0.5*m*(r_d*r_d + r*r*theta_d*theta_d);
    fprintf(f1, " %- 14.6E %- 14.6E\n", x / 1000.0, yy / 1000.0);
    fprintf(f2, " %- 14.6E %- 14.6E %- 14.6E %- 14.6E %- 14.6E %- 14.6E %- 14.6E\n", t / 3600.0,
            theta / 0.017453292519943295, r / 1000.0, x / 1000.0, yy / 1000.0, H / 1.0, KePe / 1.0);
    if (flush_rows) {
        fflush(f1);
        fflush(f2);
    }
}

#define CHECK(call) do { if ((call) < 0) { fprintf(stderr, "orbit_hand: %s failed\n", #call); return 1; } } while (0)

int main(int argc, char **argv)
{
    double hours = 48;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--flush") == 0)
            flush_rows = 1;
        else
            hours = atof(argv[i]);
    }
    const double t0 = 0, tf = hours * 3600.0, dt = 720.0;
    const double relError = 1e-08, absError = 9.9999999999999995e-08;

    FILE *f1 = fopen("orbit.1", "w"), *f2 = fopen("orbit.2", "w");
    if (!f1 || !f2) {
        perror("orbit_hand");
        return 2;
    }
    fputs("% FILE: orbit.1\n%\n%       x              y\n%     (km)           (km)\n\n", f1);
    fputs("% FILE: orbit.2\n%\n"
          "%       t            theta            r              x              y          HConstant        KePe\n"
          "%    (hours)       (degrees)        (km)           (km)           (km)       (kg*m^2/sec)     (Joules)\n\n",
          f2);

    SUNContext ctx;
#if SUNDIALS_VERSION_MAJOR >= 7
    CHECK(SUNContext_Create(SUN_COMM_NULL, &ctx));
#else
    CHECK(SUNContext_Create(NULL, &ctx));
#endif
    N_Vector yv = N_VNew_Serial(4, ctx);
    double *y = N_VGetArrayPointer(yv);
    y[0] = 42108000.0;
    y[1] = 0.0;
    y[2] = 0.0;
    y[3] = 8.3333333333333331e-05;
    void *mem = CVodeCreate(CV_ADAMS, ctx);
    CHECK(CVodeInit(mem, rhs, t0, yv));
    CHECK(CVodeSStolerances(mem, relError, absError));
    CHECK(CVodeSetMaxNumSteps(mem, 1000000L));
    CHECK(CVodeSetMaxStep(mem, dt));
    CHECK(CVodeSetStopTime(mem, tf));
    SUNNonlinearSolver NLS = SUNNonlinSol_FixedPoint(yv, 0, ctx);
    CHECK(CVodeSetNonlinearSolver(mem, NLS));

    row(f1, f2, t0, y);
    for (long i = 1;; i++) {
        double tout = t0 + (double)i * dt;
        int last = 0;
        if (!(tout < tf - 1E-7 * dt)) {
            tout = tf;
            last = 1;
        }
        sunrealtype tret;
        int flag = CVode(mem, tout, yv, &tret, CV_NORMAL);
        if (flag < 0) {
            fprintf(stderr, "orbit_hand: CVode failed at t = %E (flag %d)\n", (double)tret, flag);
            return 1;
        }
        row(f1, f2, tout, y);
        if (last)
            break;
    }
    N_VDestroy(yv);
    CVodeFree(&mem);
    SUNNonlinSolFree(NLS);
    SUNContext_Free(&ctx);
    if (fclose(f1) != 0 || fclose(f2) != 0) {
        perror("orbit_hand");
        return 2;
    }
    return 0;
}
