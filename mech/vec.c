/* mech/vec.c - vectors and dyadics as sums over unit vectors of any frames;
 * rotation matrices between frames through the orientation tree; angular
 * velocities; Dot, Cross, Express, Dt in a frame. */
#include "mech.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

Mech *mech;

void mech_init(Ex *(*apply)(Ex *, void *), void *ctx)
{
    mech = arena_alloc(sizeof *mech);
    mech->apply = apply;
    mech->apply_ctx = ctx;
    mech->next_id = 1;
}

int mech_fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(mech->err, sizeof mech->err, fmt, ap);
    va_end(ap);
    mech->err_silent = 0;
    mech->err_flag = NULL;
    return 0;
}

/* The recovery rule (docs/design.md, error policy): a missing orientation, angular velocity,
 * position or velocity of one object is reported once; later failures for the same reason,
 * which follow from it, are silent. */
int mech_fail_on(int *reported, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(mech->err, sizeof mech->err, fmt, ap);
    va_end(ap);
    mech->err_silent = *reported;
    mech->err_flag = reported;
    return 0;
}

void mech_err_reported(void)
{
    if (mech->err_flag)
        *mech->err_flag = 1;
}

Frame *frame_new(const char *name, int newtonian, int body)
{
    Frame *f = arena_alloc(sizeof *f);
    f->name = arena_strdup(name);
    f->id = mech->next_id++;
    f->newtonian = newtonian;
    f->body = body;
    vec_push(&mech->frames, f);
    if (newtonian) {
        mech->N = f;
        f->oriented = 1;
    }
    return f;
}

Point *point_new(const char *name, Frame *fixed_in, int particle)
{
    Point *p = arena_alloc(sizeof *p);
    p->name = arena_strdup(name);
    p->id = mech->next_id++;
    p->fixed_in = fixed_in;
    p->particle = particle;
    vec_push(&mech->points, p);
    return p;
}

/* ---- vectors ---- */

static int vt_cmp(const void *x, const void *y)
{
    const VTerm *a = x, *b = y;
    if (a->f->id != b->f->id)
        return a->f->id < b->f->id ? -1 : 1;
    return a->i - b->i;
}

/* sort, merge, drop zeros; takes ownership of a malloc'ed array */
static Vec *vec_make(VTerm *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, vt_cmp);
    int k = 0;
    for (int i = 0; i < n; i++) {
        if (k > 0 && t[k - 1].f == t[i].f && t[k - 1].i == t[i].i)
            t[k - 1].c = ex_add(t[k - 1].c, t[i].c);
        else
            t[k++] = t[i];
    }
    Vec *v = arena_alloc(sizeof *v);
    v->t = arena_alloc((size_t)(k ? k : 1) * sizeof *v->t);
    for (int i = 0; i < k; i++)
        if (!ex_is_zero(t[i].c))
            v->t[v->n++] = t[i];
    free(t);
    return v;
}

Vec *vec_zero(void)
{
    Vec *v = arena_alloc(sizeof *v);
    return v;
}

Vec *vec_unit(Frame *f, int i)
{
    VTerm *t = xmalloc(sizeof *t);
    t[0] = (VTerm){f, i, ex_one};
    return vec_make(t, 1);
}

static Vec *vec_lin(Vec *a, Ex *sa, Vec *b, Ex *sb)
{
    int n = a->n + (b ? b->n : 0);
    VTerm *t = xmalloc((size_t)(n ? n : 1) * sizeof *t);
    int k = 0;
    for (int i = 0; i < a->n; i++)
        t[k++] = (VTerm){a->t[i].f, a->t[i].i, sa ? ex_mul(sa, a->t[i].c) : a->t[i].c};
    for (int i = 0; b && i < b->n; i++)
        t[k++] = (VTerm){b->t[i].f, b->t[i].i, sb ? ex_mul(sb, b->t[i].c) : b->t[i].c};
    return vec_make(t, k);
}

Vec *vec_add(Vec *a, Vec *b) { return vec_lin(a, NULL, b, NULL); }
Vec *vec_sub(Vec *a, Vec *b) { return vec_lin(a, NULL, b, ex_int(-1)); }
Vec *vec_scale(Vec *a, Ex *s) { return vec_lin(a, s, NULL, NULL); }

Vec *vec_map(Vec *a, Ex *(*f)(Ex *, void *), void *ctx)
{
    VTerm *t = xmalloc((size_t)(a->n ? a->n : 1) * sizeof *t);
    for (int i = 0; i < a->n; i++)
        t[i] = (VTerm){a->t[i].f, a->t[i].i, f(a->t[i].c, ctx)};
    return vec_make(t, a->n);
}

Vec *vec_apply(Vec *a)
{
    if (!mech->apply)
        return a;
    return vec_map(a, mech->apply, mech->apply_ctx);
}

int vec_is_zero(Vec *a) { return a->n == 0; }

static Ex *apply_one(Ex *e) { return mech->apply ? mech->apply(e, mech->apply_ctx) : e; }

static Ex *diff_cb(Ex *e, void *ctx) { return ex_diff(e, ctx); }
Vec *vec_diff(Vec *a, Sym *x) { return vec_map(a, diff_cb, x); }

/* ---- rotations ---- */

static void ident(Ex *R[3][3])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            R[i][j] = i == j ? ex_one : ex_zero;
}

void mat3_mul(Ex *A[3][3], Ex *B[3][3], Ex *C[3][3])
{
    Ex *T[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            Ex *s = ex_zero;
            for (int k = 0; k < 3; k++)
                if (!ex_is_zero(A[i][k]) && !ex_is_zero(B[k][j]))
                    s = ex_add(s, ex_mul(A[i][k], B[k][j]));
            T[i][j] = s;
        }
    memcpy(C, T, sizeof T);
}

/* this frame relative to ancestor `to`: the product of the parent matrices */
static void up_to(Frame *f, Frame *to, Ex *out[3][3])
{
    ident(out);
    for (Frame *x = f; x != to; x = x->parent)
        mat3_mul(out, x->R, out);
}

/* the orientation parent: only a frame with a rotation matrix is connected to it */
static Frame *oparent(Frame *f) { return f->oriented && !f->newtonian ? f->parent : NULL; }

static Frame *common_ancestor(Frame *a, Frame *b)
{
    for (Frame *x = a; x; x = oparent(x))
        for (Frame *y = b; y; y = oparent(y))
            if (x == y)
                return x;
    return NULL;
}

/* the same through angular velocities (which a frame may have without an orientation) */
static Frame *w_ancestor(Frame *a, Frame *b)
{
    for (Frame *x = a; x; x = x->parent)
        for (Frame *y = b; y; y = y->parent)
            if (x == y)
                return x;
    return NULL;
}

/* rotation matrices between pairs of frames, cached: (b, a) -> b_a.  Orientations are
 * set once and never change, so an entry stays valid; the table belongs to one Mech. */
typedef struct RotCache { Frame *b, *a; Ex *R[3][3]; } RotCache;
static RotCache *rcache;
static size_t caprcache, nrcache;
static Mech *rcache_owner;

static size_t rot_slot(Frame *b, Frame *a)
{
    uint64_t h = (uint64_t)b->id * 0x9e3779b97f4a7c15ull ^ (uint64_t)a->id * 0xc2b2ae3d27d4eb4full;
    return (size_t)(h ^ (h >> 31)) & (caprcache - 1);
}

static RotCache *rot_find(Frame *b, Frame *a, int insert)
{
    if (rcache_owner != mech) {             /* a new model: forget the old frames */
        rcache = NULL;
        caprcache = nrcache = 0;
        rcache_owner = mech;
    }
    if (insert && 2 * (nrcache + 1) > caprcache) {
        size_t cap = caprcache ? 2 * caprcache : 256;
        RotCache *old = rcache;
        size_t oldcap = caprcache;
        rcache = arena_alloc(cap * sizeof *rcache);
        caprcache = cap;
        nrcache = 0;
        for (size_t i = 0; i < oldcap; i++)
            if (old[i].b) {
                RotCache *e = rot_find(old[i].b, old[i].a, 1);
                *e = old[i];
            }
    }
    if (!caprcache)
        return NULL;
    for (size_t j = rot_slot(b, a);; j = (j + 1) & (caprcache - 1)) {
        if (rcache[j].b == b && rcache[j].a == a)
            return &rcache[j];
        if (!rcache[j].b) {
            if (!insert)
                return NULL;
            rcache[j].b = b;
            rcache[j].a = a;
            nrcache++;
            return &rcache[j];
        }
    }
}

int frame_rotation(Frame *b, Frame *a, Ex *out[3][3])
{
    if (b == a) {
        ident(out);
        return 1;
    }
    RotCache *c = rot_find(b, a, 0);
    if (c) {
        memcpy(out, c->R, sizeof c->R);
        return 1;
    }
    Frame *L = common_ancestor(b, a);
    if (!L) {
        Frame *unknown = !b->oriented ? b : a;
        Frame *other = unknown == b ? a : b;
        if (!other->newtonian && mech->N && unknown != mech->N)
            other = mech->N;
        return mech_fail_on(&unknown->kin_reported, "orientation of '%s' relative to '%s' is not known", unknown->name,
                            other->name);
    }
    Ex *BL[3][3], *AL[3][3];
    up_to(b, L, BL);
    up_to(a, L, AL);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            Ex *s = ex_zero;
            for (int k = 0; k < 3; k++)
                if (!ex_is_zero(BL[i][k]) && !ex_is_zero(AL[j][k]))
                    s = ex_add(s, ex_mul(BL[i][k], AL[j][k]));
            out[i][j] = s;
        }
    c = rot_find(b, a, 1);
    memcpy(c->R, out, sizeof c->R);
    return 1;
}

int frame_orient(Frame *b, Frame *a, Ex *R[3][3], Vec *w)
{
    b->parent = a;
    memcpy(b->R, R, sizeof b->R);
    b->oriented = 1;
    b->w = w;
    b->alf = NULL;
    return 1;
}

/* w of f relative to ancestor `to` */
static int w_up(Frame *f, Frame *to, Vec **out)
{
    Vec *s = vec_zero();
    for (Frame *x = f; x != to; x = x->parent) {
        if (!x->w)
            return mech_fail_on(&x->kin_reported, "angular velocity of '%s' in '%s' is not known", x->name, x->parent->name);
        s = vec_add(s, x->w);
    }
    *out = s;
    return 1;
}

int frame_w(Frame *b, Frame *a, Vec **out)
{
    if (b == a) {
        *out = vec_zero();
        return 1;
    }
    Frame *L = w_ancestor(b, a);
    if (!L)
        return mech_fail_on(&b->kin_reported, "angular velocity of '%s' in '%s' is not known", b->name, a->name);
    Vec *wb, *wa;
    if (!w_up(b, L, &wb) || !w_up(a, L, &wa))
        return 0;
    *out = vec_apply(vec_sub(wb, wa));
    return 1;
}

int frame_alf(Frame *b, Frame *a, Vec **out)
{
    if (b == a) {
        *out = vec_zero();
        return 1;
    }
    if (b->alf && b->parent == a) {
        *out = vec_apply(b->alf);
        return 1;
    }
    /* a given alf_B_P> (P the parent) composes with the frames above P:
     * alf_B_A> = alf_B_P> + alf_P_A> + w_P_A> x w_B_P> */
    if (b->alf && b->w && b->parent) {
        int above = 0;
        for (Frame *x = b->parent->parent; x && !above; x = x->parent)
            above = x == a;
        if (above) {
            Vec *ap, *wp, *c;
            if (!frame_alf(b->parent, a, &ap) || !frame_w(b->parent, a, &wp) || !vec_cross(wp, b->w, &c))
                return 0;
            *out = vec_apply(vec_add(vec_add(b->alf, ap), c));
            return 1;
        }
    }
    Vec *w;
    if (!frame_w(b, a, &w))
        return 0;
    if (!vec_dt(w, a, out))
        return 0;
    *out = vec_apply(*out);
    return 1;
}

/* ---- products ---- */

int vec_dot(Vec *a, Vec *b, Ex **out)
{
    /* the products are collected and summed once (a sum built term by term costs n^2) */
    int cap = a->n * b->n, k = 0;
    Ex **terms = xmalloc((size_t)(cap ? cap : 1) * sizeof *terms);
    for (int i = 0; i < a->n; i++)
        for (int j = 0; j < b->n; j++) {
            VTerm *x = &a->t[i], *y = &b->t[j];
            Ex *d;
            if (x->f == y->f)
                d = x->i == y->i ? ex_one : ex_zero;
            else {
                Ex *R[3][3];
                if (!frame_rotation(x->f, y->f, R)) {
                    free(terms);
                    return 0;
                }
                d = R[x->i][y->i];
            }
            if (!ex_is_zero(d))
                terms[k++] = ex_mulv(3, (Ex *[]){x->c, y->c, d});  /* no x->c*y->c node */
        }
    *out = ex_addv(k, terms);
    free(terms);
    return 1;
}

int vec_express(Vec *a, Frame *f, Vec **out)
{
    int n = 3 * a->n;
    VTerm *t = xmalloc((size_t)(n ? n : 1) * sizeof *t);
    int k = 0;
    for (int i = 0; i < a->n; i++) {
        VTerm *x = &a->t[i];
        if (x->f == f) {
            t[k++] = *x;
            continue;
        }
        Ex *R[3][3];
        if (!frame_rotation(x->f, f, R)) {
            free(t);
            return 0;
        }
        for (int j = 0; j < 3; j++)
            if (!ex_is_zero(R[x->i][j]))
                t[k++] = (VTerm){f, j, ex_mul(x->c, R[x->i][j])};
    }
    *out = vec_make(t, k);
    return 1;
}

int vec_cross(Vec *a, Vec *b, Vec **out)
{
    Vec *s = vec_zero();
    for (int i = 0; i < a->n; i++) {
        VTerm *x = &a->t[i];
        Vec *bb;                 /* b in x's frame, so that unit vectors cross simply */
        if (!vec_express(b, x->f, &bb))
            return 0;
        VTerm *t = xmalloc((size_t)(bb->n ? bb->n : 1) * sizeof *t);
        int k = 0;
        for (int j = 0; j < bb->n; j++) {
            VTerm *y = &bb->t[j];
            if (y->i == x->i)
                continue;
            int m = 3 - x->i - y->i;
            int sign = ((y->i - x->i + 3) % 3) == 1 ? 1 : -1;   /* x cross y = +z etc. */
            t[k++] = (VTerm){x->f, m, ex_mul(ex_int(sign), ex_mul(x->c, y->c))};
        }
        s = vec_add(s, vec_make(t, k));
    }
    *out = s;
    return 1;
}

int vec_dt(Vec *a, Frame *f, Vec **out)
{
    Vec *s = vec_zero();
    int i = 0;
    while (i < a->n) {
        Frame *b = a->t[i].f;
        int j = i;
        while (j < a->n && a->t[j].f == b)
            j++;
        VTerm *t = xmalloc((size_t)(j - i) * sizeof *t);
        VTerm *d = xmalloc((size_t)(j - i) * sizeof *d);
        for (int k = i; k < j; k++) {
            t[k - i] = a->t[k];
            d[k - i] = (VTerm){b, a->t[k].i, apply_one(ex_dt(a->t[k].c))};
        }
        Vec *part = vec_make(t, j - i);
        s = vec_add(s, vec_make(d, j - i));
        if (b != f) {
            Vec *w, *c;
            if (!frame_w(b, f, &w) || !vec_cross(w, part, &c))
                return 0;
            s = vec_add(s, c);
        }
        i = j;
    }
    *out = s;
    return 1;
}

int vec_magnitude(Vec *a, Ex **out)
{
    Ex *d;
    if (!vec_dot(a, a, &d))
        return 0;
    *out = ex_pow(d, ex_rat(1, 2));
    return 1;
}

/* ---- printing ---- */

static const char axis_name[3] = {'x', 'y', 'z'};

/* "coef*Nx> + ..." in the notation of language.md 11.1: a coefficient whose text begins
 * with '-' (not a sum) prints as " - " and its negation, a sum in parentheses */
void vec_to_zline(ZpLine *l, Vec *a)
{
    if (a->n == 0) {
        zp_text(l, "0>");
        return;
    }
    for (int i = 0; i < a->n; i++) {
        Ex *c = a->t[i].c;
        int neg = zp_negative(c);
        Ex *body = neg ? ex_neg(c) : c;
        const char *sep = i == 0 ? (neg ? "-" : "") : (neg ? " - " : " + ");
        if (*sep)
            zp_text(l, sep);
        const char *unit = arena_printf("%s%s%c>", ex_is_one(body) ? "" : "*", a->t[i].f->name, axis_name[a->t[i].i]);
        if (!ex_is_one(body))
            zp_factor(l, body);
        zp_text(l, unit);
    }
}

char *vec_to_text(Vec *a)
{
    ZpLine *l = zp_line();
    vec_to_zline(l, a);
    return zp_plain(l);
}
