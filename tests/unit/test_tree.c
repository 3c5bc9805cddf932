/* tests/unit/test_tree.c - mech_tree (mech/tree.h), the tree of bodies for the recursive
 * equations of motion: the pendulum on a cart written with absolute angles (particles whose
 * links are rotated from N, points in a chain) and the 3-D chain of rigid bodies (frames
 * rotated from each other) become chains with one speed per joint, the partial velocity of
 * each link's mass in its joint's speed has the link's length as its magnitude, and each
 * body's partial angular velocity is the unit joint axis; the builder declines, with the
 * reason, when a speed belongs to two joints, when a body does not move with all of a
 * parent's speeds, and when a motion relative to the parent depends on another joint's
 * speed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ast.h"
#include "eval.h"
#include "tree.h"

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
    EvalOptions opt = {name, "t", NULL, UNITS_ERROR, 0, 0};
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

static double magnitude(Vec *v)
{
    Ex *e;
    if (!vec_magnitude(v, &e))
        return NAN;
    return ex_eval(e, value_of, NULL);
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

static const char *name_of(TreeBody *b) { return b->p ? b->p->name : b->b->name; }

static void test_pendulum(void)
{
    Model *m = load("pend.mg", pendulum);
    int nu;
    Sym **u = speeds(m, &nu);
    Tree *t;
    if (!mech_tree(nu, u, &t)) {
        printf("FAIL pendulum: declined: %s\n", mech->err);
        fails++;
        free(u);
        return;
    }
    const char *want[] = {"C", "P1", "P2", "P3"};
    const char *len[] = {NULL, "L1", "L2", "L3"};  /* |dv/dx'| = 1, |dv/dqi'| = Li */
    expect(t->n == 4, "pendulum: 4 bodies");
    for (int k = 0; k < t->n && k < 4; k++) {
        TreeBody *b = &t->b[k];
        char what[160];
        snprintf(what, sizeof what, "pendulum body %d is %s (got %s), parent %d (got %d), joint speed %s (got %d speeds)",
                 k, want[k], name_of(b), k - 1, b->parent, u[k]->name, b->nj);
        expect(strcmp(name_of(b), want[k]) == 0 && b->parent == k - 1 && b->nj == 1 && b->js[0] == k && !b->b &&
                   b->frame == mech->N, what);
        if (b->nj == 1) {
            Sym fake;
            memset(&fake, 0, sizeof fake);
            fake.name = len[k] ? len[k] : "";
            double l = magnitude(b->pv[0]), want_l = len[k] ? value_of(&fake, NULL) : 1;
            snprintf(what, sizeof what, "pendulum %s: |partial velocity| %.15g, want %.15g", name_of(b), l, want_l);
            expect(fabs(l - want_l) < 1e-12, what);
            expect(vec_is_zero(b->pw[0]), "a particle of the pendulum does not turn");
        }
    }
    printf("pendulum on a cart, absolute angles: %d bodies in a chain, one speed per joint\n", t->n);
    free(u);
}

static void test_chain(void)
{
    Model *m = load("chain.mg", chain);
    int nu;
    Sym **u = speeds(m, &nu);
    Tree *t;
    if (!mech_tree(nu, u, &t)) {
        printf("FAIL chain: declined: %s\n", mech->err);
        fails++;
        free(u);
        return;
    }
    expect(t->n == 3, "chain: 3 bodies");
    for (int k = 0; k < t->n && k < 3; k++) {
        TreeBody *b = &t->b[k];
        char what[160];
        snprintf(what, sizeof what, "chain body %d is B%d (got %s), parent %d (got %d), joint q%d'", k, k + 1, name_of(b), k - 1,
                 b->parent, k + 1);
        expect(b->b && b->parent == k - 1 && b->nj == 1 && b->js[0] == k && b->frame == b->b && b->inertia, what);
        if (b->nj == 1) {
            double w = magnitude(b->pw[0]);
            snprintf(what, sizeof what, "chain B%d: |partial angular velocity| %.15g, want 1 (the joint axis)", k + 1, w);
            expect(fabs(w - 1) < 1e-12, what);
        }
    }
    printf("3-D chain: %d rigid bodies in a chain, one speed per joint\n", t->n);
    free(u);
}

static void test_decline(const char *name, const char *text, const char *reason)
{
    Model *m = load(name, text);
    int nu;
    Sym **u = speeds(m, &nu);
    Tree *t;
    int ok = mech_tree(nu, u, &t);
    char what[1024];
    snprintf(what, sizeof what, "%s: declined with \"%s\" (got %s \"%s\")", name, reason, ok ? "a tree," : "", ok ? "" : mech->err);
    expect(!ok && strstr(mech->err, reason) != NULL, what);
    if (!ok)
        printf("%s: declined: %s\n", name, mech->err);
    free(u);
}

int main(void)
{
    test_pendulum();
    test_chain();
    test_decline("twojoints.mg", two_joints, "belongs to the joints of both 'Q2' and 'Q3'");
    test_decline("notrigid.mg", not_rigid, "the motion of 'Q2' relative to 'Q1' depends on speeds of other joints");
    if (fails)
        printf("%d failures\n", fails);
    return fails != 0;
}
