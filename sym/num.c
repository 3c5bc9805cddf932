/* sym/num.c - exact rationals (64-bit, overflow detected) and floats.
 *
 * Overflow policy: exact results are kept in 64-bit numerators and
 * denominators, computed through 128-bit intermediates.  A result that does not
 * fit sets the overflow flag (ex_overflowed) and continues as a float, so the
 * caller can report "number too large for exact arithmetic"; digits are never
 * dropped silently. */
#include "expr.h"

#include <math.h>

static int overflow;

int ex_overflowed(void) { return overflow; }
void ex_clear_overflow(void) { overflow = 0; }

static int64_t gcd64(int64_t a, int64_t b)
{
    if (a < 0)
        a = -a;
    if (b < 0)
        b = -b;
    while (b) {
        int64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

Num num_flt(double f)
{
    Num n = {1, 0, 1, f, NULL};
    return n;
}

/* p/q from 128-bit parts: reduced, or a float with the overflow flag set */
static Num rat128(__int128 p, __int128 q)
{
    if (q == 0)                         /* only from num_inv(0): callers test for zero first */
        return num_flt(p > 0 ? INFINITY : p < 0 ? -INFINITY : NAN);
    if (q < 0) {
        p = -p;
        q = -q;
    }
    __int128 a = p < 0 ? -p : p, b = q;
    while (b) {
        __int128 t = a % b;
        a = b;
        b = t;
    }
    if (a > 1) {
        p /= a;
        q /= a;
    }
    if (p > INT64_MAX || p < -INT64_MAX || q > INT64_MAX) {
        overflow = 1;
        return num_flt((double)p / (double)q);
    }
    Num n = {0, (int64_t)p, (int64_t)q, 0, NULL};
    n.f = (double)n.p / (double)n.q;
    return n;
}

Num num_rat(int64_t p, int64_t q) { return rat128(p, q); }
Num num_int(int64_t v) { return num_rat(v, 1); }

int num_is_zero(Num a) { return a.flt ? a.f == 0 : a.p == 0; }
int num_is_one(Num a) { return a.flt ? a.f == 1 : (a.p == 1 && a.q == 1); }
int num_is_int(Num a) { return !a.flt && a.q == 1; }
int num_sign(Num a) { double v = num_val(a); return v > 0 ? 1 : v < 0 ? -1 : 0; }
double num_val(Num a) { return a.flt ? a.f : (double)a.p / (double)a.q; }

int num_eq(Num a, Num b)
{
    if (a.flt != b.flt)
        return 0;
    if (a.flt)
        return a.f == b.f || (isnan(a.f) && isnan(b.f));
    return a.p == b.p && a.q == b.q;
}

Num num_add(Num a, Num b)
{
    if (a.flt || b.flt)
        return num_flt(num_val(a) + num_val(b));
    return rat128((__int128)a.p * b.q + (__int128)b.p * a.q, (__int128)a.q * b.q);
}

Num num_mul(Num a, Num b)
{
    if (a.flt || b.flt)
        return num_flt(num_val(a) * num_val(b));
    int64_t g1 = gcd64(a.p, b.q), g2 = gcd64(b.p, a.q);
    if (!g1)
        g1 = 1;
    if (!g2)
        g2 = 1;
    return rat128((__int128)(a.p / g1) * (b.p / g2), (__int128)(a.q / g2) * (b.q / g1));
}

Num num_neg(Num a)
{
    if (a.flt)
        return num_flt(-a.f);
    return rat128(-(__int128)a.p, a.q);
}

Num num_inv(Num a)
{
    if (a.flt)
        return num_flt(1 / a.f);
    return rat128(a.q, a.p);
}

/* exact integer k-th root of v >= 0, if there is one */
static int iroot(int64_t v, int64_t k, int64_t *out)
{
    if (v < 0)
        return 0;
    double r = round(pow((double)v, 1.0 / (double)k));
    for (int64_t c = (int64_t)r - 1; c <= (int64_t)r + 1; c++) {
        if (c < 0)
            continue;
        __int128 x = 1;
        for (int64_t i = 0; i < k && x <= (__int128)v; i++)
            x *= c;
        if (x == v) {
            *out = c;
            return 1;
        }
    }
    return 0;
}

int num_pow(Num a, Num e, Num *out)
{
    if (a.flt || e.flt) {
        double x = num_val(a), y = num_val(e), v = pow(x, y);
        if (!isfinite(v) && isfinite(x) && isfinite(y))
            return 0;                   /* (-2.0)^0.5, 0.0^-1: kept as written, not folded to nan */
        *out = num_flt(v);
        return 1;
    }
    if (e.q == 1) {
        int64_t k = e.p;
        if (a.p == 0) {
            if (k < 0)
                return 0;               /* division by zero: the caller decides */
            *out = k == 0 ? num_int(1) : num_int(0);
            return 1;
        }
        Num base = k < 0 ? num_inv(a) : a, r = num_int(1);
        if (k < 0)
            k = -k;
        if (k > 4096 && !(base.p == 1 && base.q == 1) && !(base.p == -1 && base.q == 1)) {
            overflow = 1;
            *out = num_flt(pow(num_val(a), num_val(e)));
            return 1;
        }
        while (k) {                     /* square and multiply */
            if (k & 1)
                r = num_mul(r, base);
            k >>= 1;
            if (k)
                base = num_mul(base, base);
        }
        *out = r;
        return 1;
    }
    /* rational exponent p/q: exact only for perfect powers of positive numbers */
    if (a.p < 0 || e.q > 64)
        return 0;
    int64_t rp, rq;
    if (!iroot(a.p, e.q, &rp) || !iroot(a.q, e.q, &rq))
        return 0;
    return num_pow(num_rat(rp, rq), num_int(e.p), out);
}

/* exact floor, ceil, round (half away from zero) and trunc of a rational */
Num num_round(Num a, int how)
{
    if (a.flt) {
        double v = how == 'f' ? floor(a.f) : how == 'c' ? ceil(a.f) : how == 'r' ? round(a.f) : trunc(a.f);
        return num_flt(v);
    }
    if (a.q == 1)
        return a;
    int64_t t = a.p / a.q, r = a.p % a.q;          /* truncated toward zero; r has p's sign */
    switch (how) {
    case 'f': return num_int(r < 0 ? t - 1 : t);
    case 'c': return num_int(r > 0 ? t + 1 : t);
    case 'r': {
        /* |r|/q >= 1/2 rounds away from zero */
        __int128 twice = (__int128)(r < 0 ? -r : r) * 2;
        if (twice >= a.q)
            return num_int(a.p < 0 ? t - 1 : t + 1);
        return num_int(t);
    }
    default: return num_int(t);
    }
}

int num_cmp(Num a, Num b)
{
    if (!a.flt && !b.flt) {
        __int128 l = (__int128)a.p * b.q, r = (__int128)b.p * a.q;
        return (l > r) - (l < r);
    }
    double x = num_val(a), y = num_val(b);
    return (x > y) - (x < y);
}

/* gcd of two positive rationals: gcd(numerators)/lcm(denominators) */
Num num_gcd(Num a, Num b)
{
    if (a.flt || b.flt)
        return num_int(1);
    int64_t gp = gcd64(a.p, b.p), gq = gcd64(a.q, b.q);
    __int128 l = (__int128)(a.q / gq) * b.q;
    if (!gp || l > INT64_MAX)
        return num_int(1);              /* no common factor worth taking, and no overflow flag */
    return rat128(gp, l);
}

/* Is a/b (rationals, b != 0) representable without overflow? */
int num_quotient_fits(Num a, Num b)
{
    if (a.flt || b.flt)
        return 1;
    __int128 n = (__int128)a.p * b.q, d = (__int128)a.q * b.p;
    if (d < 0) {
        n = -n;
        d = -d;
    }
    __int128 x = n < 0 ? -n : n, y = d;
    while (y) {
        __int128 t = x % y;
        x = y;
        y = t;
    }
    if (x > 1) {
        n /= x;
        d /= x;
    }
    return n <= INT64_MAX && n >= -INT64_MAX && d <= INT64_MAX;
}
