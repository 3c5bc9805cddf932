/* tests/unit/test_units.c - units/units.c against language.md section 9:
 * every name of the table of 9.3, composite units of the acceptance scripts,
 * the messages of 9.3 and the dimension strings of 9.6.
 * Prints each failing case; exits 1 on any failure.
 */
#include "units.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int n_checks, n_failed;

static void check(int ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void check(int ok, const char *fmt, ...)
{
    n_checks++;
    if (ok) return;
    n_failed++;
    va_list ap;
    va_start(ap, fmt);
    fputs("FAIL: ", stdout);
    vprintf(fmt, ap);
    putchar('\n');
    va_end(ap);
}

static int close_to(double got, double want)
{
    return got == want || fabs(got - want) <= 1e-15 * fabs(want);
}

static const char *dim_str(UDim d)
{
    static char buf[4][64];                /* a few results alive at once in one printf */
    static int k;
    k = (k + 1) % 4;
    return udim_str(d, buf[k], sizeof buf[k]);
}

/* {==== every name of 9.3 ==== */

static const struct {
    const char *name;
    double factor;                         /* the table's double literal */
    int m, l, t, angle;
    const char *dim;                       /* 9.6 string */
} table[] = {
    {"m", 1, 0, 1, 0, 0, "m"}, {"meter", 1, 0, 1, 0, 0, "m"}, {"meters", 1, 0, 1, 0, 0, "m"},
    {"metre", 1, 0, 1, 0, 0, "m"}, {"metres", 1, 0, 1, 0, 0, "m"},
    {"cm", 0.01, 0, 1, 0, 0, "m"}, {"mm", 0.001, 0, 1, 0, 0, "m"}, {"km", 1000, 0, 1, 0, 0, "m"},
    {"inch", 0.0254, 0, 1, 0, 0, "m"}, {"inches", 0.0254, 0, 1, 0, 0, "m"}, {"in", 0.0254, 0, 1, 0, 0, "m"},
    {"ft", 0.3048, 0, 1, 0, 0, "m"}, {"foot", 0.3048, 0, 1, 0, 0, "m"}, {"feet", 0.3048, 0, 1, 0, 0, "m"},
    {"yard", 0.9144, 0, 1, 0, 0, "m"}, {"yards", 0.9144, 0, 1, 0, 0, "m"}, {"yd", 0.9144, 0, 1, 0, 0, "m"},
    {"mile", 1609.344, 0, 1, 0, 0, "m"}, {"miles", 1609.344, 0, 1, 0, 0, "m"},
    {"kg", 1, 1, 0, 0, 0, "kg"}, {"kilogram", 1, 1, 0, 0, 0, "kg"}, {"kilograms", 1, 1, 0, 0, 0, "kg"},
    {"g", 0.001, 1, 0, 0, 0, "kg"}, {"gram", 0.001, 1, 0, 0, 0, "kg"}, {"grams", 0.001, 1, 0, 0, 0, "kg"},
    {"mg", 1.0E-6, 1, 0, 0, 0, "kg"},
    {"tonne", 1000, 1, 0, 0, 0, "kg"}, {"tonnes", 1000, 1, 0, 0, 0, "kg"},
    {"metricTon", 1000, 1, 0, 0, 0, "kg"}, {"metric_ton", 1000, 1, 0, 0, 0, "kg"},
    {"lbm", 0.45359237, 1, 0, 0, 0, "kg"}, {"lb_m", 0.45359237, 1, 0, 0, 0, "kg"},
    {"ozm", 0.028349523125, 1, 0, 0, 0, "kg"}, {"oz_m", 0.028349523125, 1, 0, 0, 0, "kg"},
    {"slug", 14.593902937206365, 1, 0, 0, 0, "kg"}, {"slugs", 14.593902937206365, 1, 0, 0, 0, "kg"},
    {"ton", 907.18474, 1, 0, 0, 0, "kg"}, {"tons", 907.18474, 1, 0, 0, 0, "kg"},
    {"usTon", 907.18474, 1, 0, 0, 0, "kg"},
    {"s", 1, 0, 0, 1, 0, "s"}, {"sec", 1, 0, 0, 1, 0, "s"}, {"secs", 1, 0, 0, 1, 0, "s"},
    {"second", 1, 0, 0, 1, 0, "s"}, {"seconds", 1, 0, 0, 1, 0, "s"},
    {"ms", 0.001, 0, 0, 1, 0, "s"},
    {"min", 60, 0, 0, 1, 0, "s"}, {"minute", 60, 0, 0, 1, 0, "s"}, {"minutes", 60, 0, 0, 1, 0, "s"},
    {"hr", 3600, 0, 0, 1, 0, "s"}, {"hour", 3600, 0, 0, 1, 0, "s"}, {"hours", 3600, 0, 0, 1, 0, "s"},
    {"day", 86400, 0, 0, 1, 0, "s"}, {"days", 86400, 0, 0, 1, 0, "s"},
    {"rad", 1, 0, 0, 0, 1, "noUnits"}, {"radian", 1, 0, 0, 0, 1, "noUnits"},
    {"radians", 1, 0, 0, 0, 1, "noUnits"},
    {"deg", 0.017453292519943295, 0, 0, 0, 1, "noUnits"},
    {"degree", 0.017453292519943295, 0, 0, 0, 1, "noUnits"},
    {"degrees", 0.017453292519943295, 0, 0, 0, 1, "noUnits"},
    {"rev", 6.283185307179586, 0, 0, 0, 1, "noUnits"},
    {"revolution", 6.283185307179586, 0, 0, 0, 1, "noUnits"},
    {"revolutions", 6.283185307179586, 0, 0, 0, 1, "noUnits"},
    {"rpm", 0.10471975511965977, 0, 0, -1, 1, "1/s"},
    {"Hz", 1, 0, 0, -1, 0, "1/s"},
    {"N", 1, 1, 1, -2, 0, "kg*m/s^2"}, {"newton", 1, 1, 1, -2, 0, "kg*m/s^2"},
    {"newtons", 1, 1, 1, -2, 0, "kg*m/s^2"}, {"kN", 1000, 1, 1, -2, 0, "kg*m/s^2"},
    {"lbf", 4.4482216152605, 1, 1, -2, 0, "kg*m/s^2"},
    {"J", 1, 1, 2, -2, 0, "kg*m^2/s^2"}, {"joule", 1, 1, 2, -2, 0, "kg*m^2/s^2"},
    {"joules", 1, 1, 2, -2, 0, "kg*m^2/s^2"}, {"kJ", 1000, 1, 2, -2, 0, "kg*m^2/s^2"},
    {"W", 1, 1, 2, -3, 0, "kg*m^2/s^3"}, {"watt", 1, 1, 2, -3, 0, "kg*m^2/s^3"},
    {"watts", 1, 1, 2, -3, 0, "kg*m^2/s^3"}, {"kW", 1000, 1, 2, -3, 0, "kg*m^2/s^3"},
    {"noUnits", 1, 0, 0, 0, 0, "noUnits"},
};

static void test_table(void)
{
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        const char *name = table[i].name;
        UnitValue v, p;
        char upper[32], lower[32], err[128];
        size_t j;
        for (j = 0; name[j]; j++) {
            upper[j] = (char)toupper((unsigned char)name[j]);
            lower[j] = (char)tolower((unsigned char)name[j]);
        }
        upper[j] = lower[j] = '\0';

        int found = unit_lookup(name, &v);
        check(found, "unit_lookup(\"%s\") not found", name);
        if (!found) continue;
        check(v.factor == table[i].factor, "%s: factor %.17g, want %.17g", name, v.factor, table[i].factor);
        check(v.dim.num[UD_M] == table[i].m && v.dim.num[UD_L] == table[i].l &&
              v.dim.num[UD_T] == table[i].t && v.dim.den[UD_M] == 1 && v.dim.den[UD_L] == 1 &&
              v.dim.den[UD_T] == 1, "%s: dimension %s", name, dim_str(v.dim));
        check(strcmp(dim_str(v.dim), table[i].dim) == 0, "%s: dim string %s, want %s",
              name, dim_str(v.dim), table[i].dim);
        check(v.angle == table[i].angle, "%s: angle %d, want %d", name, v.angle, table[i].angle);

        /* conversion in and back out (9.5) */
        double si = 2.5 * v.factor;
        check(close_to(si / v.factor, 2.5), "%s: 2.5 -> %.17g SI -> %.17g", name, si, si / v.factor);

        /* case-insensitive, through both entry points */
        check(unit_lookup(upper, &p) && p.factor == v.factor && udim_eq(p.dim, v.dim),
              "unit_lookup(\"%s\")", upper);
        check(unit_lookup(lower, &p) && p.factor == v.factor && udim_eq(p.dim, v.dim),
              "unit_lookup(\"%s\")", lower);
        check(unit_parse(upper, &p, err, sizeof err) && p.factor == v.factor &&
              udim_eq(p.dim, v.dim) && p.angle == v.angle, "unit_parse(\"%s\")", upper);
    }
}

/* Table values that 9.3 defines by a computation. */
static void test_derived_factors(void)
{
    UnitValue deg, rev, rpm, lbm, ozm, slug, lbf, ft, ton;
    unit_lookup("deg", &deg); unit_lookup("rev", &rev); unit_lookup("rpm", &rpm);
    unit_lookup("lbm", &lbm); unit_lookup("ozm", &ozm); unit_lookup("slug", &slug);
    unit_lookup("lbf", &lbf); unit_lookup("ft", &ft); unit_lookup("ton", &ton);
    check(close_to(deg.factor, M_PI / 180), "deg = pi/180");
    check(close_to(rev.factor, 2 * M_PI), "rev = 2*pi");
    check(close_to(rpm.factor, 2 * M_PI / 60), "rpm = 2*pi/60");
    check(ozm.factor == lbm.factor / 16, "ozm = lbm/16");
    check(ton.factor == 2000 * lbm.factor, "ton = 2000 lbm");
    check(close_to(slug.factor, lbf.factor / ft.factor), "slug = lbf*s^2/ft");
    /* 9.5: Input phi = 30 deg, w0 = 120 rpm */
    check(30 * deg.factor == 0.5235987755982988, "30 deg = %.17g", 30 * deg.factor);
    check(120 * rpm.factor == 12.566370614359172, "120 rpm = %.17g", 120 * rpm.factor);
}

/* }==== */

/* {==== composite units ==== */

static void test_composites(void)
{
    static const struct {
        const char *text;
        double factor;
        const char *dim;
        int angle;
    } cases[] = {
        {"N*m^2/kg^2", 1, "m^3/kg/s^2", 0},
        {"kg*m^2/sec", 1, "kg*m^2/s", 0},
        {"Joules", 1, "kg*m^2/s^2", 0},
        {"rad/hour", 1.0 / 3600, "1/s", 1},
        {"km/hour", 1000.0 / 3600, "m/s", 0},
        {"hours", 3600, "s", 0},
        {"degrees", 0.017453292519943295, "noUnits", 1},
        {"km", 1000, "m", 0},
        {"N*s/m", 1, "kg/s", 0},
        {"m/s^2", 1, "m/s^2", 0},
        {"km/s^2", 1000, "m/s^2", 0},
        {"1/s", 1, "1/s", 0},
        {"kg*m^(-2)", 1, "kg/m^2", 0},
        {"kg*m^-2", 1, "kg/m^2", 0},
        {"(m/s)^2", 1, "m^2/s^2", 0},
        {"m/s/s", 1, "m/s^2", 0},
        {"kg*m^2", 1, "kg*m^2", 0},
        {"N*m/rad", 1, "kg*m^2/s^2", 1},
        {"rad/s", 1, "1/s", 1},
        {"m^(1/2)", 1, "m^(1/2)", 0},
        {"s^(-1/2)", 1, "1/s^(1/2)", 0},
        {"(km)^(1/2)", 31.622776601683793, "m^(1/2)", 0},      /* sqrt(1000) */
        {"1", 1, "noUnits", 0},
        {"1/kg/s", 1, "1/kg/s", 0},
        {"m/kg/s", 1, "m/kg/s", 0},
        {"m/(kg*s)", 1, "m/kg/s", 0},
        {"ft/min", 0.3048 / 60, "m/s", 0},
        {"lbf*ft", 4.4482216152605 * 0.3048, "kg*m^2/s^2", 0},
        {"KG*M/S^2", 1, "kg*m/s^2", 0},
        {" kg * m ^ 2 / sec ", 1, "kg*m^2/s", 0},
        {"m ^ ( - 1 / 2 )", 1, "1/m^(1/2)", 0},
        {"m^0", 1, "noUnits", 0},
        {"noUnits", 1, "noUnits", 0},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        UnitValue v;
        char err[128] = "";
        if (!unit_parse(cases[i].text, &v, err, sizeof err)) {
            check(0, "unit_parse(\"%s\") failed: %s", cases[i].text, err);
            continue;
        }
        check(close_to(v.factor, cases[i].factor), "%s: factor %.17g, want %.17g",
              cases[i].text, v.factor, cases[i].factor);
        check(strcmp(dim_str(v.dim), cases[i].dim) == 0, "%s: dim %s, want %s",
              cases[i].text, dim_str(v.dim), cases[i].dim);
        check(v.angle == cases[i].angle, "%s: angle %d, want %d", cases[i].text, v.angle, cases[i].angle);
    }

    /* 9.5 Out: an output column prints value_SI / factor */
    UnitValue h, km;
    unit_parse("hours", &h, NULL, 0);
    unit_parse("km/hour", &km, NULL, 0);
    check(48 * h.factor / h.factor == 48 && 0.2 * h.factor == 720, "48 hours round trip");
    check(close_to(36 * km.factor, 10), "36 km/hour = 10 m/s");

    /* The eight mass units of a homework problem, smallest first. */
    static const char *const mass[] = {"mg", "g", "oz_m", "lb_m", "kg", "slug", "ton", "tonne"};
    UnitValue prev = {0, {{0}, {1, 1, 1}}, 0}, v;
    for (size_t i = 0; i < sizeof mass / sizeof mass[0]; i++) {
        int ok = unit_parse(mass[i], &v, NULL, 0);
        check(ok && udim_eq(v.dim, udim_base(UD_M)), "%s is a mass", mass[i]);
        check(ok && v.factor > prev.factor, "%s (%.17g) > previous (%.17g)", mass[i], v.factor, prev.factor);
        prev = v;
    }
    static const char *const same[][2] = {
        {"ton", "usTon"}, {"tonne", "metricTon"}, {"tonne", "metric_ton"}, {"tonne", "tonnes"},
    };
    for (size_t i = 0; i < sizeof same / sizeof same[0]; i++) {
        UnitValue a, b;
        check(unit_lookup(same[i][0], &a) && unit_lookup(same[i][1], &b) && a.factor == b.factor,
              "%s = %s", same[i][0], same[i][1]);
    }
}

/* }==== */

/* {==== messages ==== */

static void test_messages(void)
{
    static const struct {
        const char *text, *msg;
    } cases[] = {
        {"lb", "ambiguous unit 'lb'; write lbm (mass) or lbf (force)"},
        {"LB", "ambiguous unit 'LB'; write lbm (mass) or lbf (force)"},
        {"oz", "ambiguous unit 'oz'; write ozm (mass) or lbf (force)"},
        {"meterz", "unknown unit 'meterz'; did you mean 'meters'?"},
        {"hourz", "unknown unit 'hourz'; did you mean 'hours'?"},
        {"kgg", "unknown unit 'kgg'; did you mean 'kg'?"},
        {"Newtonz", "unknown unit 'Newtonz'; did you mean 'newtons'?"},
        {"METRICTONS", "unknown unit 'METRICTONS'; did you mean 'metricTon'?"},
        {"zzz", "unknown unit 'zzz'"},
        {"x", "unknown unit 'x'"},
        {"lbs", "unknown unit 'lbs'; did you mean 'lbm'?"},
        {"kmh", "unknown unit 'kmh'; did you mean 'km'?"},
        {"mx", "unknown unit 'mx'"},                     /* distance 1 is not less than half of 2 */
        {"kilometers", "unknown unit 'kilometers'"},      /* no prefix rule */
        {"kg*meterz/s", "unknown unit 'meterz'; did you mean 'meters'?"},
        {"m/", "malformed unit 'm/'"},
        {"^2", "malformed unit '^2'"},
        {"m^", "malformed unit 'm^'"},
        {"(m", "malformed unit '(m'"},
        {"m^(1/0)", "malformed unit 'm^(1/0)'"},
        {"m)", "malformed unit 'm)'"},
        {"", "malformed unit ''"},
        {"  m/  ", "malformed unit 'm/'"},
        {"2/s", "malformed unit '2/s'"},
        {"m s", "malformed unit 'm s'"},
        {"m^1/2", "malformed unit 'm^1/2'"},
        {"m^(1/2", "malformed unit 'm^(1/2'"},
        {"m^(-1/-2)", "malformed unit 'm^(-1/-2)'"},
        {"m^2.5", "malformed unit 'm^2.5'"},
        {"m**2", "malformed unit 'm**2'"},
        {"_m", "malformed unit '_m'"},
        {"km^999", "unit 'km^999' is out of range"},
        {"m^1001", "unit 'm^1001' is out of range"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        UnitValue v;
        char err[128] = "";
        int ok = unit_parse(cases[i].text, &v, err, sizeof err);
        check(!ok && strcmp(err, cases[i].msg) == 0, "unit_parse(\"%s\"): %s, \"%s\"; want \"%s\"",
              cases[i].text, ok ? "accepted" : "rejected", err, cases[i].msg);
    }

    /* unit_unknown_message on a bare name, and a short buffer */
    char buf[128];
    check(strcmp(unit_unknown_message("meterz", buf, sizeof buf),
                 "unknown unit 'meterz'; did you mean 'meters'?") == 0, "unit_unknown_message: %s", buf);
    check(strcmp(unit_unknown_message("oz", buf, sizeof buf),
                 "ambiguous unit 'oz'; write ozm (mass) or lbf (force)") == 0, "unit_unknown_message: %s", buf);
    char small[8];
    check(strcmp(unit_unknown_message("meterz", small, sizeof small), "unknown") == 0,
          "truncated message: \"%s\"", small);
    UnitValue v;
    check(!unit_lookup("lb", &v) && !unit_lookup("oz", &v) && !unit_lookup("", &v), "lb, oz, '' not found");
}

/* }==== */

/* {==== dimensions ==== */

static UDim dim3(int m, int l, int t)
{
    UDim d = udim_none();
    d.num[UD_M] = m; d.num[UD_L] = l; d.num[UD_T] = t;
    return d;
}

static void test_dims(void)
{
    static const struct {
        int m, l, t;
        const char *str;
    } cases[] = {
        {0, 0, 0, "noUnits"}, {1, 1, -2, "kg*m/s^2"}, {-1, 1, -1, "m/kg/s"}, {0, 0, -1, "1/s"},
        {-1, 0, -1, "1/kg/s"}, {1, 2, -1, "kg*m^2/s"}, {-2, 3, -2, "m^3/kg^2/s^2"},
        {0, -2, 0, "1/m^2"}, {2, 0, 0, "kg^2"}, {1, 0, 1, "kg*s"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const char *s = dim_str(dim3(cases[i].m, cases[i].l, cases[i].t));
        check(strcmp(s, cases[i].str) == 0, "udim_str(%d,%d,%d) = %s, want %s",
              cases[i].m, cases[i].l, cases[i].t, s, cases[i].str);
    }

    UDim m = udim_base(UD_L), kg = udim_base(UD_M), s = udim_base(UD_T);
    UDim force = udim_div(udim_mul(kg, m), udim_mul(s, s));
    check(udim_eq(force, dim3(1, 1, -2)), "kg*m/(s*s) = %s", dim_str(force));
    check(udim_eq(udim_div(udim_div(m, s), s), udim_div(m, udim_pow(s, 2, 1))), "m/s/s = m/s^2");
    check(!udim_eq(m, s) && !udim_eq(force, udim_none()), "udim_eq distinguishes");
    check(udim_is_none(udim_div(force, force)) && !udim_is_none(m), "udim_is_none");

    UDim half = udim_pow(m, 1, 2);
    check(strcmp(dim_str(half), "m^(1/2)") == 0, "m^(1/2): %s", dim_str(half));
    check(strcmp(dim_str(udim_pow(m, -1, 2)), "1/m^(1/2)") == 0, "m^(-1/2): %s", dim_str(udim_pow(m, -1, 2)));
    check(udim_eq(udim_mul(half, half), m) && udim_mul(half, half).den[UD_L] == 1, "m^(1/2)*m^(1/2) = m");
    check(udim_eq(udim_pow(udim_pow(m, 4, 6), 3, 1), udim_pow(m, 2, 1)), "(m^(4/6))^3 = m^2");
    check(udim_pow(m, 4, 6).num[UD_L] == 2 && udim_pow(m, 4, 6).den[UD_L] == 3, "4/6 reduced to 2/3");
    UDim energy = dim3(1, 2, -2);
    check(strcmp(dim_str(udim_pow(energy, 1, 2)), "kg^(1/2)*m/s") == 0, "sqrt(J) = %s",
          dim_str(udim_pow(energy, 1, 2)));
    check(strcmp(dim_str(udim_mul(udim_pow(kg, 1, 3), udim_pow(s, -2, 3))), "kg^(1/3)/s^(2/3)") == 0,
          "kg^(1/3)/s^(2/3)");

    UDim zero = {{0}, {0}};                /* zero-initialised: treated as dimensionless */
    check(udim_is_none(zero) && udim_eq(zero, udim_none()), "zero UDim is dimensionless");
    check(strcmp(dim_str(zero), "noUnits") == 0, "zero UDim string");

    char small[4];
    check(strcmp(udim_str(force, small, sizeof small), "kg*") == 0, "truncated udim_str: %s", small);

    /* angle flag of products (OR) and powers */
    UnitValue rad, sec, v;
    unit_lookup("rad", &rad);
    unit_lookup("s", &sec);
    check(unit_mul(rad, sec).angle && unit_div(sec, rad).angle && !unit_mul(sec, sec).angle,
          "angle flag is the OR of the factors");
    check(unit_pow(rad, 2, 1).angle, "rad^2 is an angle unit");
    unit_lookup("km", &v);
    check(unit_pow(v, 2, 1).factor == 1e6 && unit_pow(v, -1, 1).factor == 1e-3, "km^2, km^-1");
    check(unit_div(v, sec).factor == 1000, "km/s");
}

/* }==== */

int main(void)
{
    test_table();
    test_derived_factors();
    test_composites();
    test_messages();
    test_dims();
    if (n_failed) {
        printf("units: %d of %d checks failed\n", n_failed, n_checks);
        return 1;
    }
    printf("units: %d checks passed\n", n_checks);
    return 0;
}
