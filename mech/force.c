/* mech/force.c - the applied forces and torques (language.md 5): one record per (on, from) of
 * each, in a registry keyed by the pair of ids, so that a model with thousands of bodies does
 * not scan a list per AddForce; and the law of a damper with a rate exponent. */
#include "mech.h"

#include <stdint.h>
#include <string.h>

static size_t pair_hash(int a, int b)
{
    uint64_t h = (uint64_t)(unsigned)a * 0x9e3779b97f4a7c15u ^ (uint64_t)(unsigned)b * 0xc2b2ae3d27d4eb4fu;
    return (size_t)(h ^ (h >> 31));
}

/* room for one more record: the slots (and the keys, as many pairs as half the slots) doubled */
static void registry_grow(Registry *r)
{
    size_t cap = r->cap ? 2 * r->cap : 64;
    int *slot = arena_alloc(cap * sizeof *slot), *key = arena_alloc(cap * sizeof *key);
    for (int i = 0; i < r->all.n; i++) {
        size_t j = pair_hash(r->key[2 * i], r->key[2 * i + 1]) & (cap - 1);
        while (slot[j])
            j = (j + 1) & (cap - 1);
        slot[j] = i + 1;
    }
    if (r->all.n)
        memcpy(key, r->key, 2 * (size_t)r->all.n * sizeof *key);
    r->slot = slot;
    r->key = key;
    r->cap = cap;
}

/* the record of the pair (a, b); where there is none, a copy of proto (size bytes, in the
 * arena) becomes it */
static void *registry_get(Registry *r, int a, int b, const void *proto, size_t size)
{
    if (2 * ((size_t)r->all.n + 1) > r->cap)
        registry_grow(r);
    size_t j = pair_hash(a, b) & (r->cap - 1);
    for (; r->slot[j]; j = (j + 1) & (r->cap - 1)) {
        int i = r->slot[j] - 1;
        if (r->key[2 * i] == a && r->key[2 * i + 1] == b)
            return r->all.v[i];
    }
    void *rec = arena_alloc(size);
    memcpy(rec, proto, size);
    r->key[2 * r->all.n] = a;
    r->key[2 * r->all.n + 1] = b;
    vec_push(&r->all, rec);
    r->slot[j] = r->all.n;
    return rec;
}

static Force *force_of(Point *on, Point *from)
{
    return registry_get(&mech->forces, on->id, from ? from->id : 0, &(Force){on, from, vec_zero(), vec_zero(), vec_zero()}, sizeof(Force));
}

static Torque *torque_of(Frame *on, Frame *from)
{
    return registry_get(&mech->torques, on->id, from ? from->id : 0, &(Torque){on, from, vec_zero(), vec_zero()}, sizeof(Torque));
}

void add_force(Point *on, Point *from, Vec *F)
{
    Force *f = force_of(on, from);
    f->F = vec_add(f->F, F);
}

void add_torque(Frame *on, Frame *from, Vec *T)
{
    Torque *t = torque_of(on, from);
    t->T = vec_add(t->T, T);
}

void add_force_damper(Point *on, Point *from, Vec *F)
{
    Force *f = force_of(on, from);
    f->F = vec_add(f->F, F);
    f->Fd = vec_add(f->Fd, F);
}

void add_force_spring(Point *on, Point *from, Vec *F)
{
    Force *f = force_of(on, from);
    f->F = vec_add(f->F, F);
    f->Fs = vec_add(f->Fs, F);
}

void add_torque_damper(Frame *on, Frame *from, Vec *T)
{
    Torque *t = torque_of(on, from);
    t->T = vec_add(t->T, T);
    t->Td = vec_add(t->Td, T);
}

void force_replaced(Point *on, Point *from)
{
    Force *f = force_of(on, from);
    f->Fd = f->Fs = vec_zero();
}

void torque_replaced(Frame *on, Frame *from) { torque_of(on, from)->Td = vec_zero(); }

Vec *point_force(Point *p, Point *from) { return vec_apply(force_of(p, from)->F); }

Vec *frame_torque(Frame *b, Frame *from) { return vec_apply(torque_of(b, from)->T); }

/* The damper law of language.md 5.1 on the relative velocity (or angular velocity) rel:
 * -c*rel (n NULL or 1), -c*|rel|^(n-1)*rel otherwise.  |rel|^2 is the sum of the squares of
 * rel's measures in one basis (the first term's frame), so that it is never negative in
 * floating point; where (n-1)/2 is a whole number it is a polynomial, and otherwise
 * |rel|^(n-1) is (|rel|^2 + 1E-100)^((n-1)/2): equal to it in double precision when |rel| >
 * 1e-42 (SI), and regular at rel = 0, where the term is 0> with no 0/0 in the value or in its
 * derivatives (Jacobians), for every n > 0 (docs/language-choices.md). */
int damper_law(Vec *rel, Ex *c, Ex *n, Vec **out)
{
    if (!n || ex_is_one(n) || vec_is_zero(rel)) {
        *out = vec_scale(rel, ex_neg(c));
        return 1;
    }
    Vec *r1;
    Ex *s;
    if (!vec_express(rel, rel->t[0].f, &r1) || !vec_dot(r1, r1, &s))
        return 0;
    Ex *k = ex_div(ex_sub(n, ex_one), ex_int(2));
    int64_t ki;
    Ex *mag = ex_is_int(k, &ki) && ki >= 0 ? ex_pow(s, k) : ex_pow(ex_add(s, ex_float(1e-100, "1E-100")), k);
    *out = vec_scale(r1, ex_neg(ex_mul(c, mag)));
    return 1;
}
