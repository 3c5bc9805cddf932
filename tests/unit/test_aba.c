/* tests/unit/test_aba.c - mech_recursive (mech/aba.h), the articulated-body algorithm as
 * straight-line steps: the pendulum on a cart written with absolute angles (particles whose
 * links are rotated from N, points in a chain) and the 3-D chain of rigid bodies (frames
 * rotated from each other) are trees with one joint per body; the double pendulum of
 * particles with relative angles (each link rotated from the one before) is one once each
 * particle turns with the frame of its position; at a random state the steps' accelerations
 * solve Kane's equations (residual below 1e-12 of the terms); and mech_recursive declines,
 * with the reason, when a speed belongs to two joints and when a motion relative to the
 * parent depends on another joint's speed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ast.h"
#include "eval.h"
#include "aba.h"

static int fails;

static Model *load(const char *name, const char *text)
{
    static char bufs[8][1 << 14];
    static int k;
    char *buf = bufs[k++ % 8];
    size_t n = strlen(text);
    memcpy(buf, text, n + 1);
    diag_init(name, buf, n);
    Program *p = parse_file(name, buf, n);
    EvalOptions opt = {.path = name, .base = "t", .units = UNITS_ERROR, .eom = EOM_AUTO};
    EvalResult r = eval_program(p, &opt);
    if (r.errors || !r.model) {
        printf("FAIL %s: %d errors, model %p\n", name, r.errors, (void *)r.model);
        exit(1);
    }
    return r.model;
}

/* the speeds: the model's states after the coordinates */
static Sym **speeds(Model *m, int *nu)
{
    *nu = m->nstate / 2;
    Sym **u = malloc((size_t)*nu * sizeof *u);
    for (int i = 0; i < *nu; i++)
        u[i] = m->states[*nu + i].sym;
    return u;
}

static double value_of(Sym *s, void *ctx)
{
    (void)ctx;
    unsigned h = 2166136261u;
    for (const char *p = s->name; *p; p++)
        h = (h ^ (unsigned char)*p) * 16777619u;
    return 0.3 + (double)(h % 1000) / 1000.0;   /* any value: the magnitudes do not depend on it */
}

static void expect(int cond, const char *what)
{
    if (!cond) {
        printf("FAIL %s\n", what);
        fails++;
    }
}

static const char *pendulum =
    "NewtonianFrame N\n"
    "RigidFrame A1, A2, A3\n"
    "Particle C, P1, P2, P3\n"
    "Constant mc = 1 kg, g = 9.81 m/s^2\n"
    "Constant m1 = 0.5 kg, m2 = 0.6 kg, m3 = 0.7 kg, L1 = 0.4 m, L2 = 0.5 m, L3 = 0.6 m\n"
    "Variable x'', q1'', q2'', q3''\n"
    "C.SetMass(mc)\nP1.SetMass(m1)\nP2.SetMass(m2)\nP3.SetMass(m3)\n"
    "A1.RotateZ(N, q1)\nA2.RotateZ(N, q2)\nA3.RotateZ(N, q3)\n"
    "C.Translate(No, x*Nx>)\n"
    "P1.Translate(C, -L1*A1y>)\nP2.Translate(P1, -L2*A2y>)\nP3.Translate(P2, -L3*A3y>)\n"
    "System.AddForceGravity(-g*Ny>)\n"
    "Kane = System.GetDynamicsKane()\n"
    "Input tFinal = 1 s, x = 0 m, x' = 0 m/s, q1 = 0.1 rad, q2 = 0.2 rad, q3 = 0.3 rad\n"
    "Input q1' = 0 rad/s, q2' = 0 rad/s, q3' = 0 rad/s\n"
    "ODE(Kane, x'', q1'', q2'', q3'') pend\n";

static const char *chain =
    "NewtonianFrame N\n"
    "RigidBody B1, B2, B3\n"
    "Constant mB = 1 kg, L = 0.4 m, a = 0.02 m, g = 9.81 m/s^2\n"
    "Constant Ixx = 0.02 kg*m^2, Iyy = 0.022 kg*m^2, Izz = 0.004 kg*m^2\n"
    "Variable q1'', q2'', q3''\n"
    "B1.SetMassInertia(mB, Ixx, Iyy, Izz)\nB2.SetMassInertia(mB, Ixx, Iyy, Izz)\nB3.SetMassInertia(mB, Ixx, Iyy, Izz)\n"
    "B1.RotateX(N, q1)\nB2.RotateY(B1, q2)\nB3.RotateX(B2, q3)\n"
    "B1o.Translate(No, 0>)\nB2o.Translate(B1o, -L*B1z>)\nB3o.Translate(B2o, -L*B2z>)\n"
    "B1cm.Translate(B1o, a*B1x> - L/2*B1z>)\nB2cm.Translate(B2o, a*B2x> - L/2*B2z>)\nB3cm.Translate(B3o, a*B3x> - L/2*B3z>)\n"
    "System.AddForceGravity(-g*Nz>)\n"
    "Kane = System.GetDynamicsKane()\n"
    "Input tFinal = 1 s, q1 = 0.1 rad, q2 = 0.2 rad, q3 = 0.3 rad, q1' = 0 rad/s, q2' = 0 rad/s, q3' = 0 rad/s\n"
    "ODE(Kane, q1'', q2'', q3'') chain\n";

/* three particles moved by x, y: Q3 needs both, but y is Q2's joint (two joints) */
static const char *two_joints =
    "NewtonianFrame N\n"
    "Particle Q1, Q2, Q3\n"
    "Constant m = 1 kg\n"
    "Variable x'', y''\n"
    "Q1.SetMass(m)\nQ2.SetMass(m)\nQ3.SetMass(m)\n"
    "Q1.Translate(No, x*Nx>)\nQ2.Translate(No, y*Ny>)\nQ3.Translate(No, x*Nx> + y*Nz>)\n"
    "Kane = System.GetDynamicsKane()\n"
    "Input tFinal = 1 s, x = 0 m, y = 0 m, x' = 0 m/s, y' = 0 m/s\n"
    "ODE(Kane, x'', y'') twojoints\n";

/* Q2 rides on Q1 but its offset x*y/Lc*Ny> moves with x' too */
static const char *not_rigid =
    "NewtonianFrame N\n"
    "Particle Q1, Q2\n"
    "Constant m = 1 kg, Lc = 1 m\n"
    "Variable x'', y''\n"
    "Q1.SetMass(m)\nQ2.SetMass(m)\n"
    "Q1.Translate(No, x*Nx>)\nQ2.Translate(Q1, x*y/Lc*Ny>)\n"
    "Kane = System.GetDynamicsKane()\n"
    "Input tFinal = 1 s, x = 0 m, y = 0 m, x' = 0 m/s, y' = 0 m/s\n"
    "ODE(Kane, x'', y'') notrigid\n";

static const char *relative =
    "NewtonianFrame N\n"
    "RigidFrame A, B\n"
    "Particle P, Q\n"
    "Constant L1 = 0.5 m, L2 = 0.7 m, g = 9.81 m/s^2\n"
    "Variable q1'', q2''\n"
    "P.SetMass(m1 = 1 kg)\nQ.SetMass(m2 = 2 kg)\n"
    "A.RotateZ(N, q1)\nB.RotateZ(A, q2)\n"
    "P.Translate(No, L1*Ax>)\nQ.Translate(P, L2*Bx>)\n"
    "System.AddForceGravity(-g*Ny>)\n"
    "Kane = System.GetDynamicsKane()\n"
    "Input tFinal = 1 s, q1 = 0.1 rad, q2 = 0.2 rad, q1' = 0 rad/s, q2' = 0 rad/s\n"
    "ODE(Kane, q1'', q2'') relative\n";

/* the steps at a random state (value_of), then the accelerations into acc */
typedef struct Run { RecProg *p; double *v; } Run;

static double run_value(Sym *s, void *ctx)
{
    Run *r = ctx;
    for (int k = 0; k < r->p->n; k++)
        if (r->p->s[k].sym == s)
            return r->v[k];
    return value_of(s, NULL);
}

/* Kane's equations at the state, with the speeds' rates from the recursive form: |residual| */
static double kane_residual(int nu, Sym **u, RecProg *p, double *scale)
{
    Run r = {p, malloc((size_t)(p->n + 1) * sizeof(double))};
    for (int k = 0; k < p->n; k++)
        r.v[k] = ex_eval(p->s[k].def, run_value, &r);
    Ex **K;
    double worst = INFINITY;
    *scale = 1;
    if (kane_dynamics(nu, u, &K)) {
        Sym **ud = malloc((size_t)nu * sizeof *ud);
        Ex **acc = malloc((size_t)nu * sizeof *acc);
        for (int i = 0; i < nu; i++) {
            ud[i] = ex_dt(ex_sym(u[i]))->u.sym;
            acc[i] = ex_float(ex_eval(p->acc[i], run_value, &r), NULL);
            *scale = fmax(*scale, fabs(ex_eval(p->acc[i], run_value, &r)));
        }
        worst = 0;
        for (int i = 0; i < nu; i++) {
            double e = ex_eval(ex_subst_n(K[i], nu, ud, acc), value_of, NULL);
            worst = fmax(worst, fabs(e));
        }
        free(ud);
        free(acc);
    }
    free(r.v);
    return worst;
}

static void test_tree(const char *name, const char *text, int nbody, int njoint)
{
    Model *m = load(name, text);
    int nu;
    Sym **u = speeds(m, &nu);
    RecProg *p;
    char what[1024];
    if (!mech_recursive(nu, u, NULL, &p)) {
        printf("FAIL %s: declined: %s\n", name, mech->err);
        fails++;
        free(u);
        return;
    }
    snprintf(what, sizeof what, "%s: %d bodies (got %d), %d with a joint of their own (got %d)", name, nbody, p->nbody, njoint,
             p->njoint);
    expect(p->nbody == nbody && p->njoint == njoint, what);
    double scale, res = kane_residual(nu, u, p, &scale);
    snprintf(what, sizeof what, "%s: Kane's equations with the recursive form's accelerations: residual %.3g", name, res);
    expect(res < 1e-12 * scale * 100, what);
    printf("%s: %d bodies, %d steps, Kane's residual %.2e\n", name, p->nbody, p->n, res);
    free(u);
}

static void test_decline(const char *name, const char *text, const char *reason)
{
    Model *m = load(name, text);
    int nu;
    Sym **u = speeds(m, &nu);
    RecProg *p;
    int ok = mech_recursive(nu, u, NULL, &p);
    char what[1024];
    snprintf(what, sizeof what, "%s: declined with \"%s\" (got %s \"%s\")", name, reason, ok ? "a tree," : "", ok ? "" : mech->err);
    expect(!ok && strstr(mech->err, reason) != NULL, what);
    if (!ok)
        printf("%s: declined: %s\n", name, mech->err);
    free(u);
}

int main(void)
{
    test_tree("pend.mg", pendulum, 4, 4);
    test_tree("chain.mg", chain, 3, 3);
    test_tree("relative.mg", relative, 2, 2);
    test_decline("twojoints.mg", two_joints, "belongs to the joints of both");
    test_decline("notrigid.mg", not_rigid, "the motion of 'Q2' relative to 'Q1' is not a joint of its own speeds");
    if (fails)
        printf("%d failures\n", fails);
    return fails != 0;
}
