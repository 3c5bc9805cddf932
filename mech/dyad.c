/* mech/dyad.c - dyadics: sums of coef * f_i> g_j>. */
#include "mech.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int dt_cmp(const void *x, const void *y)
{
    const DTerm *a = x, *b = y;
    if (a->f->id != b->f->id)
        return a->f->id < b->f->id ? -1 : 1;
    if (a->i != b->i)
        return a->i - b->i;
    if (a->g->id != b->g->id)
        return a->g->id < b->g->id ? -1 : 1;
    return a->j - b->j;
}

static Dyad *dyad_make(DTerm *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, dt_cmp);
    int k = 0;
    for (int i = 0; i < n; i++) {
        if (k > 0 && t[k - 1].f == t[i].f && t[k - 1].i == t[i].i && t[k - 1].g == t[i].g && t[k - 1].j == t[i].j)
            t[k - 1].c = ex_add(t[k - 1].c, t[i].c);
        else
            t[k++] = t[i];
    }
    Dyad *d = arena_alloc(sizeof *d);
    d->t = arena_alloc((size_t)(k ? k : 1) * sizeof *d->t);
    for (int i = 0; i < k; i++)
        if (!ex_is_zero(t[i].c))
            d->t[d->n++] = t[i];
    free(t);
    return d;
}

Dyad *dyad_zero(void) { return arena_alloc(sizeof(Dyad)); }

Dyad *dyad_unit(void)
{
    DTerm *t = xmalloc(3 * sizeof *t);
    for (int i = 0; i < 3; i++)
        t[i] = (DTerm){mech->N, i, mech->N, i, ex_one};
    return dyad_make(t, 3);
}

Dyad *dyad_outer(Vec *a, Vec *b)
{
    int n = a->n * b->n;
    DTerm *t = xmalloc((size_t)(n ? n : 1) * sizeof *t);
    int k = 0;
    for (int i = 0; i < a->n; i++)
        for (int j = 0; j < b->n; j++)
            t[k++] = (DTerm){a->t[i].f, a->t[i].i, b->t[j].f, b->t[j].i, ex_mul(a->t[i].c, b->t[j].c)};
    return dyad_make(t, k);
}

Dyad *dyad_add(Dyad *a, Dyad *b)
{
    int n = a->n + b->n;
    DTerm *t = xmalloc((size_t)(n ? n : 1) * sizeof *t);
    if (a->n)
        memcpy(t, a->t, (size_t)a->n * sizeof *t);
    if (b->n)
        memcpy(t + a->n, b->t, (size_t)b->n * sizeof *t);
    return dyad_make(t, n);
}

Dyad *dyad_scale(Dyad *a, Ex *s)
{
    DTerm *t = xmalloc((size_t)(a->n ? a->n : 1) * sizeof *t);
    for (int i = 0; i < a->n; i++) {
        t[i] = a->t[i];
        t[i].c = ex_mul(s, a->t[i].c);
    }
    return dyad_make(t, a->n);
}

int dyad_dot_vec(Dyad *d, Vec *v, Vec **out)
{
    Vec *s = vec_zero();
    for (int i = 0; i < d->n; i++) {
        Ex *c;
        if (!vec_dot(vec_unit(d->t[i].g, d->t[i].j), v, &c))
            return 0;
        if (!ex_is_zero(c))
            s = vec_add(s, vec_scale(vec_unit(d->t[i].f, d->t[i].i), ex_mul(d->t[i].c, c)));
    }
    *out = s;
    return 1;
}

int vec_dot_dyad(Vec *v, Dyad *d, Vec **out)
{
    Vec *s = vec_zero();
    for (int i = 0; i < d->n; i++) {
        Ex *c;
        if (!vec_dot(v, vec_unit(d->t[i].f, d->t[i].i), &c))
            return 0;
        if (!ex_is_zero(c))
            s = vec_add(s, vec_scale(vec_unit(d->t[i].g, d->t[i].j), ex_mul(d->t[i].c, c)));
    }
    *out = s;
    return 1;
}

int dyad_express(Dyad *d, Frame *f, Dyad **out)
{
    Dyad *s = dyad_zero();
    for (int i = 0; i < d->n; i++) {
        Vec *a, *b;
        if (!vec_express(vec_unit(d->t[i].f, d->t[i].i), f, &a) || !vec_express(vec_unit(d->t[i].g, d->t[i].j), f, &b))
            return 0;
        s = dyad_add(s, dyad_scale(dyad_outer(a, b), d->t[i].c));
    }
    *out = s;
    return 1;
}

/* as vectors print (vec_to_zline), except that a sum in parentheses keeps its blanks */
void dyad_to_zline(ZpLine *l, Dyad *d)
{
    if (d->n == 0) {
        zp_text(l, "0>>");
        return;
    }
    static const char ax[3] = {'x', 'y', 'z'};
    for (int i = 0; i < d->n; i++) {
        DTerm *t = &d->t[i];
        int neg = zp_negative(t->c);
        Ex *c = neg ? ex_neg(t->c) : t->c;
        const char *sep = i == 0 ? (neg ? "-" : "") : (neg ? " - " : " + ");
        if (*sep)
            zp_text(l, sep);
        if (!ex_is_one(c)) {
            if (c->kind == EX_ADD) {
                zp_text(l, "(");
                zp_value(l, c);
                zp_text(l, ")*");
            } else {
                zp_factor(l, c);
                zp_text(l, "*");
            }
        }
        zp_text(l, arena_printf("%s%c>*%s%c>", t->f->name, ax[t->i], t->g->name, ax[t->j]));
    }
}

char *dyad_to_text(Dyad *d)
{
    ZpLine *l = zp_line();
    dyad_to_zline(l, d);
    return zp_plain(l);
}
