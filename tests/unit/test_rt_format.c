/* tests/unit/test_rt_format.c - libmgrt end to end on hand-written models: the exact file
 * format of language.md 10.4, print times, options of 10.5, run-time failures, plots.
 *
 * Runs in a scratch directory (tests/run.sh). Calls mgrt_main many times in one process,
 * with stdout and stderr redirected to files, and prints every comparison it makes.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mgrt.h"

static int failures, checks;

#define CHECK(cond, ...) check_((cond), #cond, __VA_ARGS__)
static void check_(int ok, const char *expr, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void check_(int ok, const char *expr, const char *fmt, ...)
{
    va_list ap;
    checks++;
    printf("%s ", ok ? "ok  " : "FAIL");
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    if (!ok) {
        printf("   [%s]", expr);
        failures++;
    }
    printf("\n");
}

/* {==== helpers ==== */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return NULL;
    size_t cap = 4096, n = 0;
    char *s = malloc(cap);
    size_t got;
    while ((got = fread(s + n, 1, cap - n - 1, f)) > 0) {
        n += got;
        if (cap - n < 2) {
            cap *= 2;
            s = realloc(s, cap);
        }
    }
    s[n] = '\0';
    fclose(f);
    return s;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static int exists(const char *path) { return file_size(path) >= 0; }

/* Line i (0-based) of text, copied into buf; returns 0 past the end. */
static int line_at(const char *text, int i, char *buf, size_t n)
{
    const char *p = text;
    for (int k = 0; k < i; k++) {
        p = strchr(p, '\n');
        if (p == NULL)
            return 0;
        p++;
    }
    if (*p == '\0')
        return 0;
    size_t len = strcspn(p, "\n");
    if (len >= n)
        len = n - 1;
    memcpy(buf, p, len);
    buf[len] = '\0';
    return 1;
}

static int count_lines(const char *text)
{
    int n = 0;
    for (const char *p = text; *p; p++)
        n += *p == '\n';
    return n;
}

/* Does s look exactly like one number printed with " %- 14.6E"? */
static int is_field(const char *s)
{
    char buf[32];
    double v;
    if (sscanf(s, "%lf", &v) != 1)
        return 0;
    snprintf(buf, sizeof buf, " %- 14.6E", v);
    return strncmp(buf, s, 15) == 0 && strlen(buf) == 15;
}

/* Parse one data row: every field is 15 characters in the exact format, then "\n". */
static int parse_row(const char *line, int ncol, double *v)
{
    if ((int)strlen(line) != 15 * ncol)
        return 0;
    for (int j = 0; j < ncol; j++) {
        if (!is_field(line + 15 * j))
            return 0;
        v[j] = strtod(line + 15 * j, NULL);
    }
    return 1;
}

/* Run mgrt_main with stdout -> out.txt and stderr -> err.txt. argv ends with NULL. */
static int run(const mgrt_model *m, ...)
{
    char *argv[64];
    int argc = 0;
    va_list ap;
    va_start(ap, m);
    argv[argc++] = (char *)m->name;
    while ((argv[argc] = va_arg(ap, char *)) != NULL)
        argc++;
    va_end(ap);

    fflush(stdout);
    fflush(stderr);
    int so = dup(1), se = dup(2);
    int fo = open("out.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int fe = open("err.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fo, 1);
    dup2(fe, 2);
    close(fo);
    close(fe);
    int rc = mgrt_main(argc, argv, m);
    fflush(stdout);
    fflush(stderr);
    dup2(so, 1);
    dup2(se, 2);
    close(so);
    close(se);
    return rc;
}

static void show_err(void)
{
    char *e = slurp("err.txt");
    if (e && *e)
        printf("     stderr: %s", e);
    free(e);
}
/* }==== */

/* {==== model 1: harmonic oscillator x'' = -w^2 x, with a length constant L ==== */
static const mgrt_var osc_consts[] = {{"w", "1/s", 1.0}, {"L", "m", 1.0}};
static const mgrt_var osc_states[] = {{"x", "m", 1.0}, {"x'", "m/s", 0.0}};

static int osc_rhs(double t, const double *y, double *dy, const double *c)
{
    (void)t;
    dy[0] = y[1];
    dy[1] = -c[0] * c[0] * y[0];
    return 0;
}

static int osc_jac(double t, const double *y, double *J, const double *c)
{
    (void)t; (void)y;
    J[0 + 1 * 2] = 1.0;            /* d dx / d x' */
    J[1 + 0 * 2] = -c[0] * c[0];   /* d dx' / d x */
    return 0;
}

static int osc_output(double t, const double *y, const double *c, double *cols)
{
    cols[0] = t; cols[1] = y[0]; cols[2] = y[1];
    cols[3] = t; cols[4] = y[0]; cols[5] = c[1];
    return 0;
}

static const char *const osc_n1[] = {"t", "x", "x'"};
static const char *const osc_u1[] = {"sec", "m", "m/s"};
static const double osc_f1[] = {1, 1, 1};
static const char *const osc_n2[] = {"t", "x", "L"};
static const char *const osc_u2[] = {"sec", "cm", "m"};
static const double osc_f2[] = {1, 0.01, 1};
static const mgrt_list osc_lists[] = {
    {3, 0, 0, osc_n1, osc_u1, osc_f1},
    {3, 3, 1, osc_n2, osc_u2, osc_f2},
};

static const mgrt_model osc = {
    "osc", "osc.mg", 2, osc_consts, 0, NULL, 2, osc_states, osc_rhs, osc_jac,
    6, osc_output, 2, osc_lists, 0.0, 10.0, 0.1, 1.0E-10, 1.0E-10, NULL, NULL, NULL, NULL, NULL, NULL,
};
/* }==== */

/* {==== model 2: the orbit of acceptance-orbit.md 1.3 ==== */
static const mgrt_var orb_consts[] = {{"G", "m^3/kg/s^2", 6.67E-11}, {"mE", "kg", 5.97E24}, {"m", "kg", 200}};
static const mgrt_var orb_states[] = {
    {"theta", "noUnits", 0.0}, {"r", "m", 42108.0E3}, {"theta'", "1/s", 0.3 / 3600}, {"r'", "m/s", 0.0}};

static int orb_rhs(double t, const double *y, double *dy, const double *c)
{
    (void)t;
    double G = c[0], mE = c[1], r = y[1], thp = y[2], rp = y[3];
    dy[0] = thp;
    dy[1] = rp;
    dy[2] = -2 * thp * rp / r;
    dy[3] = r * thp * thp - G * mE / (r * r);
    return 0;
}

static int orb_output(double t, const double *y, const double *c, double *cols)
{
    double G = c[0], mE = c[1], m = c[2], th = y[0], r = y[1], thp = y[2], rp = y[3];
    double x = r * cos(th), yy = r * sin(th);
    cols[0] = x; cols[1] = yy;
    cols[2] = t; cols[3] = th; cols[4] = r; cols[5] = x; cols[6] = yy;
    cols[7] = m * r * r * thp;
    cols[8] = 0.5 * m * (rp * rp + r * r * thp * thp) - G * m * mE / r;
    return 0;
}

static const char *const orb_n1[] = {"x", "y"};
static const char *const orb_u1[] = {"km", "km"};
static const double orb_f1[] = {1000, 1000};
static const char *const orb_n2[] = {"t", "theta", "r", "x", "y", "HConstant", "KePe"};
static const char *const orb_u2[] = {"hours", "degrees", "km", "km", "km", "kg*m^2/sec", "Joules"};
static const double orb_f2[] = {3600, 0.017453292519943295, 1000, 1000, 1000, 1, 1};
static const mgrt_list orb_lists[] = {
    {2, 0, 1, orb_n1, orb_u1, orb_f1},
    {7, 2, 0, orb_n2, orb_u2, orb_f2},
};

static const mgrt_model orbit = {
    "orbit", "orbit.mg", 3, orb_consts, 0, NULL, 4, orb_states, orb_rhs, NULL,
    9, orb_output, 2, orb_lists, 0.0, 48 * 3600.0, 0.2 * 3600.0, 1.0E-7, 1.0E-8, NULL, NULL, NULL, NULL, NULL, NULL,
};
/* }==== */

/* {==== model 3: long column names push later fields right ==== */
static int zero_rhs(double t, const double *y, double *dy, const double *c)
{
    (void)t; (void)y; (void)c;
    dy[0] = 0;
    return 0;
}

static int wide_output(double t, const double *y, const double *c, double *cols)
{
    (void)c;
    cols[0] = t; cols[1] = y[0]; cols[2] = -y[0]; cols[3] = 2 * y[0]; cols[4] = 1e-300;
    return 0;
}

static const mgrt_var one_state[] = {{"q", "m", 1.0}};
static const char *const wide_n[] = {"t", "averyveryverylongname_x", "y", "z", "w"};
static const char *const wide_u[] = {"s", "m", "m", "m", "m"};
static const double wide_f[] = {1, 1, 1, 1, 1};
static const mgrt_list wide_list[] = {{5, 0, 0, wide_n, wide_u, wide_f}};
static const mgrt_model wide = {
    "wide", "wide.mg", 0, NULL, 0, NULL, 1, one_state, zero_rhs, NULL,
    5, wide_output, 1, wide_list, 0.0, 1.0, 0.5, 1.0E-8, 1.0E-8, NULL, NULL, NULL, NULL, NULL, NULL,
};
/* }==== */

/* {==== model 4: blow-up x' = x^2, x(0) = 1 (x = 1/(1-t)) ==== */
static int blow_rhs(double t, const double *y, double *dy, const double *c)
{
    (void)t; (void)c;
    dy[0] = y[0] * y[0];
    return 0;
}

static int tx_output(double t, const double *y, const double *c, double *cols)
{
    (void)c;
    cols[0] = t; cols[1] = y[0];
    return 0;
}

static const mgrt_var blow_state[] = {{"x", NULL, 1.0}};
static const char *const tx_n[] = {"t", "x"};
static const char *const tx_u[] = {"s", "UNITS"};
static const double tx_f[] = {1, 1};
static const mgrt_list tx_list[] = {{2, 0, 0, tx_n, tx_u, tx_f}};
static const mgrt_model blow = {
    "blow", "blow.mg", 0, NULL, 0, NULL, 1, blow_state, blow_rhs, NULL,
    2, tx_output, 1, tx_list, 0.0, 2.0, 0.01, 1.0E-8, 1.0E-8, NULL, NULL, NULL, NULL, NULL, NULL,
};
/* }==== */

/* {==== model 5: singular matrix after t = 0.5 ==== */
static int sing_rhs(double t, const double *y, double *dy, const double *c)
{
    (void)c;
    if (t > 0.5) {
        mgrt_fail("singular coefficient matrix in ODE equations");
        return -1;
    }
    dy[0] = -y[0];
    return 0;
}

static const mgrt_model sing = {
    "sing", "sing.mg", 0, NULL, 0, NULL, 1, blow_state, sing_rhs, NULL,
    2, tx_output, 1, tx_list, 0.0, 1.0, 0.1, 1.0E-8, 1.0E-8, NULL, NULL, NULL, NULL, NULL, NULL,
};
/* }==== */

/* {==== model 6: missing values, derived constants ==== */
static const mgrt_var miss_consts[] = {{"k", NULL, NAN}, {"m", "kg", 2.0}};
static const mgrt_var miss_states[] = {{"phi", "noUnits", 0.0}, {"phi'", "1/s", NAN}};

static int miss_derive(double *c)
{
    c[2] = sqrt(c[0] / c[1]);   /* wn = sqrt(k/m) */
    return 0;
}

static int miss_rhs(double t, const double *y, double *dy, const double *c)
{
    (void)t;
    dy[0] = y[1];
    dy[1] = -c[2] * c[2] * y[0];
    return 0;
}

static int miss_output(double t, const double *y, const double *c, double *cols)
{
    cols[0] = t; cols[1] = y[0]; cols[2] = c[2];
    return 0;
}

static const char *const miss_n[] = {"t", "phi", "wn"};
static const char *const miss_u[] = {"sec", "deg", "1/s"};
static const double miss_f[] = {1, 0.017453292519943295, 1};
static const mgrt_list miss_list[] = {{3, 0, 0, miss_n, miss_u, miss_f}};
static const mgrt_model miss = {
    "miss", "miss.mg", 2, miss_consts, 1, miss_derive, 2, miss_states, miss_rhs, NULL,
    3, miss_output, 1, miss_list, 0.0, 1.0, NAN, 1.0E-8, 1.0E-8, NULL, NULL, NULL, NULL, NULL, NULL,
};
/* }==== */

/* {==== model 7: an output column that becomes NaN ==== */
static int nan_output(double t, const double *y, const double *c, double *cols)
{
    (void)c;
    cols[0] = t; cols[1] = t > 0.35 ? sqrt(-1.0 - y[0] * y[0]) : y[0];
    return 0;
}

static const mgrt_model nanout = {
    "nanout", "nanout.mg", 0, NULL, 0, NULL, 1, blow_state, sing_rhs, NULL,
    2, nan_output, 1, tx_list, 0.0, 0.5, 0.1, 1.0E-8, 1.0E-8, NULL, NULL, NULL, NULL, NULL, NULL,
};
/* }==== */

/* {==== tests ==== */
/* Check the rows of a table: count, format, t column, and x = cos(t) when cosx. */
static void check_table(const char *path, int ncol, int nrows, double tlast, int cosx)
{
    char *text = slurp(path);
    char line[4096];
    double v[16];
    int bad = 0, rows = 0;
    double maxerr = 0, t = NAN;
    CHECK(text != NULL, "%s exists", path);
    if (text == NULL)
        return;
    for (int i = 5; line_at(text, i, line, sizeof line); i++, rows++) {
        if (!parse_row(line, ncol, v)) {
            if (!bad)
                printf("     bad row %d: '%s'\n", rows, line);
            bad++;
            continue;
        }
        t = v[0];
        if (cosx && fabs(v[1] - cos(t)) > maxerr)
            maxerr = fabs(v[1] - cos(t));
    }
    CHECK(rows == nrows, "%s has %d rows (expected %d)", path, rows, nrows);
    CHECK(bad == 0, "%s: every row matches \" %%- 14.6E\" x %d (%d bad)", path, ncol, bad);
    if (!isnan(tlast))
        CHECK(fabs(t - tlast) <= 5e-7 * fabs(tlast), "%s: last row at t = %.9g (expected %.9g)", path, t, tlast);
    if (cosx)
        CHECK(maxerr < 1e-6, "%s: |x - cos(t)| <= %.3g < 1e-6", path, maxerr);
    free(text);
}

static void test_osc_basic(void)
{
    printf("-- harmonic oscillator: header, rows, stdout\n");
    int rc = run(&osc, "--no-plot", NULL);
    CHECK(rc == 0, "osc --no-plot exits %d", rc);
    char *t1 = slurp("osc.1");
    const char *head1 = "% FILE: osc.1\n%\n%       t              x             x'\n"
                        "%     (sec)           (m)           (m/s)\n\n";
    CHECK(t1 && strncmp(t1, head1, strlen(head1)) == 0, "osc.1 header is exact");
    char l[256];
    CHECK(t1 && line_at(t1, 5, l, sizeof l) &&
          strcmp(l, "  0.000000E+00   1.000000E+00   0.000000E+00 ") == 0,
          "first row '%s'", t1 && line_at(t1, 5, l, sizeof l) ? l : "");
    check_table("osc.1", 3, 101, 10.0, 1);
    /* stdout: lines 3.. of osc.1 */
    char *out = slurp("out.txt");
    const char *from3 = t1 ? strstr(t1, "%       t") : NULL;
    CHECK(out && from3 && strcmp(out, from3) == 0, "stdout is lines 3 to the end of osc.1 (%d lines)",
          out ? count_lines(out) : -1);
    char *err = slurp("err.txt");
    CHECK(err && *err == '\0', "nothing on stderr");
    CHECK(exists("osc.2.plt"), "osc.2.plt written (plot list)");
    CHECK(!exists("osc.2.png"), "--no-plot: no osc.2.png");
    CHECK(!exists("osc.1.plt"), "no osc.1.plt (not a plot list)");
    char *p = slurp("osc.2.plt");
    CHECK(p && strstr(p, "\"osc.2\" using 1:2") && strstr(p, "\"x (cm)\"") && strstr(p, "\"L (m)\"") &&
          strstr(p, "commentschars \"%\"") && strstr(p, "\"osc.2.png\""),
          "osc.2.plt plots osc.2 columns against t with a legend and writes osc.2.png");
    free(p);
    char *t2 = slurp("osc.2");
    CHECK(t2 && line_at(t2, 6, l, sizeof l) && strcmp(l, "  1.000000E-01   9.950042E+01   1.000000E+00 ") == 0,
          "osc.2 row 2 converts x to cm: '%s'", t2 && line_at(t2, 6, l, sizeof l) ? l : "");
    free(t1); free(t2); free(out); free(err);

    rc = run(&osc, "-q", "--no-plot", NULL);
    out = slurp("out.txt");
    CHECK(rc == 0 && out && *out == '\0', "-q: exit %d, stdout empty", rc);
    free(out);
}

static void test_print_times(void)
{
    printf("-- print times\n");
    int rc = run(&osc, "-q", "--no-plot", "--set", "tFinal=1.05", NULL);
    CHECK(rc == 0, "tFinal=1.05 tStep=0.1 exits %d", rc);
    check_table("osc.1", 3, 12, 1.05, 1);
    rc = run(&osc, "-q", "--no-plot", "--set", "tFinal=1.00000001", NULL);
    check_table("osc.1", 3, 11, 1.00000001, 1);  /* 1.0 is within 1E-7*tStep of tFinal: dropped */
    rc = run(&osc, "-q", "--no-plot", "--set", "tFinal=0.5 min", "--set", "tStep=1", NULL);
    CHECK(rc == 0, "--set tFinal=0.5 min exits %d", rc);
    check_table("osc.1", 3, 31, 30.0, 1);
    rc = run(&osc, "-q", "--no-plot", "--set", "tInitial=1", "--set", "tFinal=2", NULL);
    char *t = slurp("osc.1"), l[256];
    CHECK(rc == 0 && t && line_at(t, 5, l, sizeof l) && strncmp(l, "  1.000000E+00   1.000000E+00", 29) == 0,
          "tInitial=1: first row '%s' holds the initial values", t && line_at(t, 5, l, sizeof l) ? l : "");
    free(t);
}

static void test_methods(void)
{
    printf("-- methods\n");
    int rc = run(&osc, "-q", "--no-plot", "--method", "bdf", "--stats", NULL);
    CHECK(rc == 0, "--method bdf (analytic jac) exits %d", rc);
    char *e = slurp("err.txt");
    CHECK(e && strstr(e, "osc: stats: method bdf, steps ") && strstr(e, "jacobian evals") &&
          strstr(e, "analytic"), "--stats line: %s", e ? e : "");
    free(e);
    check_table("osc.1", 3, 101, 10.0, 1);

    mgrt_model nojac = osc;
    nojac.jac = NULL;
    rc = run(&nojac, "-q", "--no-plot", "--method=bdf", NULL);
    CHECK(rc == 0, "--method=bdf (DQ jac) exits %d", rc);
    check_table("osc.1", 3, 101, 10.0, 1);

    rc = run(&osc, "-q", "--no-plot", "--stats", NULL);
    e = slurp("err.txt");
    CHECK(rc == 0 && e && strstr(e, "method adams") && !strstr(e, "jacobian"), "adams --stats: %s", e);
    free(e);
}

static void test_orbit(void)
{
    printf("-- orbit (acceptance-orbit.md 1.4-1.6)\n");
    int rc = run(&orbit, "-q", "--no-plot", NULL);
    CHECK(rc == 0, "orbit exits %d", rc);
    const char *head2 =
        "% FILE: orbit.2\n"
        "%\n"
        "%       t            theta            r              x              y          HConstant        KePe\n"
        "%    (hours)       (degrees)        (km)           (km)           (km)       (kg*m^2/sec)     (Joules)\n"
        "\n"
        "  0.000000E+00   0.000000E+00   4.210800E+04   4.210800E+04   0.000000E+00   2.955139E+13  -6.600142E+08 \n";
    const char *head1 = "% FILE: orbit.1\n%\n%       x              y\n%     (km)           (km)\n\n";
    char *t2 = slurp("orbit.2"), *t1 = slurp("orbit.1");
    CHECK(t2 && strncmp(t2, head2, strlen(head2)) == 0, "orbit.2 header and first row are byte-exact");
    CHECK(t1 && strncmp(t1, head1, strlen(head1)) == 0, "orbit.1 header is byte-exact");
    check_table("orbit.1", 2, 241, NAN, 0);
    char l[512];
    double v[7] = {0}, h0 = 0, e0 = 0, dh = 0, de = 0;
    int rows = 0, bad = 0;
    static const double ref[][5] = {
        {10.0, 120.9762, 64919.951, -33413.117, 55661.151},
        {20.4, 179.5379, 78554.659, -78552.104, 633.576},
        {24.0, 197.5496, 77004.616, -73420.541, -23219.284},
        {48.0, 456.3328, 56716.872, -6256.050, 56370.785},
    };
    double worst_km = 0, worst_deg = 0;
    for (int i = 5; t2 && line_at(t2, i, l, sizeof l); i++, rows++) {
        if (!parse_row(l, 7, v)) {
            bad++;
            continue;
        }
        if (rows == 0) {
            h0 = v[5];
            e0 = v[6];
        }
        if (fabs(v[5] / h0 - 1) > dh) dh = fabs(v[5] / h0 - 1);
        if (fabs(v[6] / e0 - 1) > de) de = fabs(v[6] / e0 - 1);
        for (int k = 0; k < 4; k++)
            if (fabs(v[0] - ref[k][0]) < 1e-9) {
                for (int j = 2; j < 5; j++)
                    if (fabs(v[j] - ref[k][j]) > worst_km) worst_km = fabs(v[j] - ref[k][j]);
                if (fabs(v[1] - ref[k][1]) > worst_deg) worst_deg = fabs(v[1] - ref[k][1]);
            }
    }
    CHECK(rows == 241 && bad == 0, "orbit.2: %d rows (241), %d malformed", rows, bad);
    CHECK(v[0] == 48.0, "orbit.2 last row at t = %g hours", v[0]);
    CHECK(dh <= 1e-6, "HConstant constant: max relative change %.3g <= 1e-6 (first %.6E)", dh, h0);
    CHECK(de <= 1e-6, "KePe constant: max relative change %.3g <= 1e-6 (first %.6E)", de, e0);
    CHECK(worst_km <= 1.0 && worst_deg <= 0.01, "reference rows: worst %.4f km (<= 1), %.5f deg (<= 0.01)",
          worst_km, worst_deg);
    free(t1); free(t2);
}

static void test_wide(void)
{
    printf("-- header layout with a name longer than 15 characters\n");
    int rc = run(&wide, "-q", NULL);
    CHECK(rc == 0, "wide exits %d", rc);
    /* field starts: 1, 16, max(31, 38+2) = 40, max(46, 48+2) = 50, max(61, 58+2) = 61 */
    const char *l3 = "%       t       averyveryverylongname_x        y         z          w";
    const char *l4 = "%      (s)            (m)                     (m)       (m)        (m)";
    char *t = slurp("wide.1"), a[256], b[256];
    line_at(t ? t : "", 2, a, sizeof a);
    line_at(t ? t : "", 3, b, sizeof b);
    CHECK(t && strcmp(a, l3) == 0, "line 3 '%s'", a);
    CHECK(t && strcmp(b, l4) == 0, "line 4 '%s'", b);
    CHECK(strrchr(a, 'y') - a == 47 && strrchr(a, 'w') - a == 68, "y at %d (47), w at %d (68)",
          (int)(strrchr(a, 'y') - a), (int)(strrchr(a, 'w') - a));
    check_table("wide.1", 5, 3, 1.0, 0);
    char l[256];
    CHECK(t && line_at(t, 5, l, sizeof l) &&
          strcmp(l, "  0.000000E+00   1.000000E+00  -1.000000E+00   2.000000E+00   1.000000E-300") == 0,
          "negative and 3-digit exponents: '%s'", l);
    free(t);
}

static void test_csv_out(void)
{
    printf("-- --csv, --out\n");
    int rc = run(&osc, "-q", "--no-plot", "--csv", "--out", "sub/dir", NULL);
    CHECK(rc == 0, "--csv --out sub/dir exits %d", rc);
    CHECK(exists("sub/dir/osc.1") && exists("sub/dir/osc.2") && exists("sub/dir/osc.2.plt") &&
          exists("sub/dir/osc.1.csv") && exists("sub/dir/osc.2.csv"), "files are in sub/dir");
    char *c = slurp("sub/dir/osc.1.csv"), l[256];
    CHECK(c && line_at(c, 0, l, sizeof l) && strcmp(l, "t(sec),x(m),x'(m/s)") == 0, "csv header '%s'", l);
    CHECK(c && line_at(c, 2, l, sizeof l) && strcmp(l, "1.000000E-01,9.950042E-01,-9.983342E-02") == 0,
          "csv row 2 '%s'", l);
    CHECK(c && count_lines(c) == 102, "csv has 1 + 101 lines (%d)", c ? count_lines(c) : -1);
    free(c);
    rc = run(&osc, "-q", "--no-plot", "--out=sub/dir2", NULL);
    CHECK(rc == 0 && exists("sub/dir2/osc.1") && !exists("sub/dir2/osc.1.csv"), "--out=DIR without --csv");
    FILE *f = fopen("plainfile", "w");
    if (f) fclose(f);
    rc = run(&osc, "-q", "--no-plot", "--out", "plainfile/x", NULL);
    CHECK(rc == 2, "--out under a plain file exits %d (2)", rc);
    show_err();
}

/* --set VALUE [unit] and the value of L (column 3 of osc.2, in m) */
static double set_L(int *rc, const char *a, const char *b)
{
    char *t, l[256];
    double v[3] = {NAN, NAN, NAN};
    *rc = b ? run(&osc, "-q", "--no-plot", "--set", a, b, NULL) : run(&osc, "-q", "--no-plot", "--set", a, NULL);
    t = slurp("osc.2");
    if (*rc == 0 && t && line_at(t, 5, l, sizeof l))
        parse_row(l, 3, v);
    free(t);
    return v[2];
}

static void test_set(void)
{
    printf("-- --set\n");
    int rc;
    double L = set_L(&rc, "L=2 km", NULL);
    CHECK(rc == 0 && L == 2000, "--set \"L=2 km\": L = %g m (2000)", L);
    L = set_L(&rc, "L=3", "km");
    CHECK(rc == 0 && L == 3000, "--set L=3 km (unit as next argument): L = %g m (3000)", L);
    L = set_L(&rc, "l=5", NULL);
    CHECK(rc == 0 && L == 5, "--set l=5 (case-insensitive, no unit): L = %g", L);
    L = set_L(&rc, "L=250 cm", NULL);
    CHECK(rc == 0 && L == 2.5, "--set \"L=250 cm\": L = %g", L);

    rc = run(&osc, "-q", "--no-plot", "--set", "x'=1 m/s", "--set", "x=0", NULL);
    char *t = slurp("osc.1"), l[256];
    double v[3] = {0};
    int n = t ? count_lines(t) : 0;
    if (t && line_at(t, n - 1, l, sizeof l))
        parse_row(l, 3, v);
    CHECK(rc == 0 && fabs(v[1] - sin(10.0)) < 1e-6, "--set x'=1 m/s, x=0: x(10) = %.7f (sin 10 = %.7f)", v[1],
          sin(10.0));
    free(t);

    static const struct { const char *arg; const char *msg; } bad[] = {
        {"zz=1", "osc: error: --set: 'zz' is not a constant, a state or an integration parameter of osc\n"},
        {"L=abc", "osc: error: --set L: 'abc' is not a number\n"},
        {"L=1x", "osc: error: --set L: '1x' is not a number\n"},
        {"L=2km", "osc: error: --set L: '2km' is not a number; put a blank before the unit\n"},
        {"L=1e999", "osc: error: --set L: '1e999' is out of range\n"},
        {"L=nan", "osc: error: --set L: 'nan' is not a number\n"},
        {"L=", "osc: error: --set L: no value; write --set L=VALUE [unit]\n"},
        {"L=0x10", "osc: error: --set L: '0x10' is not a number\n"},
        {"L=1e308 km", "osc: error: --set L: '1e308 km' is out of range\n"},
        {"L", "osc: error: --set expects NAME=VALUE [unit], not 'L'\n"},
        {"L=2 kg", "osc: error: --set L: unit 'kg' does not match the dimension of 'L' (m)\n"},
        {"tFinal=2 m", "osc: error: --set tFinal: unit 'm' does not match the dimension of 'tFinal' (s)\n"},
        {"absError=1e-6 s", "osc: error: --set absError: absError takes no unit, not 's'\n"},
        {"tStep=0", "osc: error: tStep (0 s) must be greater than 0\n"},
        {"tFinal=-1", "osc: error: tFinal (-1 s) must be greater than tInitial (0 s)\n"},
        {"relError=-1", "osc: error: relError (-1) must not be negative\n"},
        {"absError=0", "osc: error: absError (0) must be greater than 0\n"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        rc = run(&osc, "-q", "--no-plot", "--set", bad[i].arg, NULL);
        char *e = slurp("err.txt");
        CHECK(rc == 2 && e && strcmp(e, bad[i].msg) == 0, "--set '%s' exits %d: %s", bad[i].arg, rc,
              e ? e : "(none)");
        free(e);
    }
    rc = run(&osc, "-q", "--no-plot", "--set", "L=2 kmz", NULL);
    char *e = slurp("err.txt");
    CHECK(rc == 2 && e && strncmp(e, "osc: error: --set L: unknown unit 'kmz'", 39) == 0,
          "unknown unit exits %d: %s", rc, e ? e : "");
    free(e);
    /* the next argument is only a unit when it parses as one */
    rc = run(&osc, "-q", "--no-plot", "--set", "L=2", "bogus", NULL);
    e = slurp("err.txt");
    CHECK(rc == 2 && e && strcmp(e, "osc: error: unexpected argument 'bogus'; see --help\n") == 0,
          "--set L=2 bogus: %s", e ? e : "");
    free(e);
}

static void test_options(void)
{
    printf("-- options\n");
    int rc = run(&osc, "--bogus", NULL);
    char *e = slurp("err.txt");
    CHECK(rc == 2 && e && strcmp(e, "osc: error: unknown option '--bogus'; see --help\n") == 0,
          "--bogus exits %d: %s", rc, e ? e : "");
    free(e);
    rc = run(&osc, "--method", "rk4", NULL);
    e = slurp("err.txt");
    CHECK(rc == 2 && e && strcmp(e, "osc: error: --method takes adams or bdf, not 'rk4'\n") == 0,
          "--method rk4 exits %d: %s", rc, e ? e : "");
    free(e);
    rc = run(&osc, "--out", NULL);
    CHECK(rc == 2, "--out without DIR exits %d", rc);
    remove("osc.1");
    rc = run(&osc, "--help", NULL);
    char *o = slurp("out.txt");
    CHECK(rc == 0 && o && strstr(o, "usage: osc [options]") && strstr(o, "  L        = 1  m\n") &&
          strstr(o, "  x'       = 0  m/s\n") && strstr(o, "  tFinal   = 10  s\n") && strstr(o, "--set NAME=VALUE"),
          "--help exits %d and lists constants, states and parameters", rc);
    CHECK(!exists("osc.1"), "--help writes no file");
    if (o && rc == 0)
        printf("%s", o);
    free(o);
}

static void test_missing(void)
{
    printf("-- missing values and derived constants\n");
    remove("miss.1");
    int rc = run(&miss, "-q", NULL);
    char *e = slurp("err.txt");
    const char *msg = "miss: error: no value for k (unknown unit), phi' (1/s); give each with --set NAME=VALUE [unit]\n";
    CHECK(rc == 2 && e && strcmp(e, msg) == 0, "missing k, phi' exits %d: %s", rc, e ? e : "");
    CHECK(!exists("miss.1"), "nothing written");
    free(e);
    rc = run(&miss, "-q", "--set", "k=8", NULL);
    e = slurp("err.txt");
    CHECK(rc == 2 && e && strcmp(e, "miss: error: no value for phi' (1/s); give each with --set NAME=VALUE [unit]\n") == 0,
          "only phi' missing: %s", e ? e : "");
    free(e);
    rc = run(&miss, "-q", "--set", "k=8", "--set", "PHI'=0.5 rad/s", NULL);
    CHECK(rc == 0, "--set k=8 --set PHI'=0.5 rad/s exits %d", rc);
    show_err();
    char *t = slurp("miss.1"), l[256];
    double v[3] = {0};
    if (t && line_at(t, 6, l, sizeof l))
        parse_row(l, 3, v);
    /* wn = sqrt(8/2) = 2; tStep defaults to (1-0)/100; phi = 0.25 sin(2t) in deg */
    CHECK(v[0] == 0.01 && v[2] == 2.0 && fabs(v[1] - 0.25 * sin(0.02) * 180 / M_PI) < 1e-6,
          "derived wn = %g (2), default tStep: t = %g (0.01), phi = %.6f deg", v[2], v[0], v[1]);
    free(t);
    check_table("miss.1", 3, 101, 1.0, 0);
}

static void test_failures(void)
{
    printf("-- run-time failures\n");
    int rc = run(&blow, "-q", NULL);
    char *e = slurp("err.txt"), l[512];
    CHECK(rc == 1, "blow-up x' = x^2 exits %d (1)", rc);
    CHECK(e && strncmp(e, "blow: error at t = 9.9", 22) == 0 && line_at(e, 1, l, sizeof l) &&
          strncmp(l, "blow: state: x = ", 17) == 0 && count_lines(e) == 2,
          "stderr has the error and state lines:\n%s", e ? e : "");
    free(e);
    check_table("blow.1", 2, 100, 0.99, 0);
    char *t = slurp("blow.1");
    double v[2] = {0};
    int n = t ? count_lines(t) : 0;
    if (t && line_at(t, n - 1, l, sizeof l))
        parse_row(l, 2, v);
    CHECK(fabs(v[1] / 100.0 - 1) < 1e-3, "last row x(0.99) = %.6E (1/(1-0.99) = 100)", v[1]);
    free(t);

    rc = run(&blow, "-q", "--method", "bdf", NULL);
    e = slurp("err.txt");
    CHECK(rc == 1 && e && strncmp(e, "blow: error at t = ", 19) == 0 && strstr(e, "blow: state: x = "),
          "blow-up with bdf exits %d:\n%s", rc, e ? e : "");
    free(e);

    rc = run(&sing, "-q", NULL);
    e = slurp("err.txt");
    double tf = NAN;
    if (e)
        sscanf(e, "sing: error at t = %lf", &tf);
    CHECK(rc == 1 && e && strstr(e, ": singular coefficient matrix in ODE equations\nsing: state: x = "),
          "singular model exits %d:\n%s", rc, e ? e : "");
    CHECK(tf > 0.5 && tf <= 0.6, "failure time %g is in (0.5, 0.6]", tf);
    free(e);
    t = slurp("sing.1");
    n = t ? count_lines(t) - 5 : 0;
    CHECK(n >= 5 && n <= 6, "sing.1 keeps its %d rows up to t = 0.5", n);
    free(t);

    rc = run(&nanout, "-q", NULL);
    e = slurp("err.txt");
    CHECK(rc == 1 && e && strstr(e, "nanout: error at t = 4.000000E-01: output 'x' (column 2 of nanout.1) is not finite (NaN or Inf)\n"),
          "NaN output column exits %d:\n%s", rc, e ? e : "");
    free(e);
    check_table("nanout.1", 2, 4, 0.3, 0);
}

static void test_plots(void)
{
    printf("-- gnuplot\n");
    if (system("command -v gnuplot >/dev/null 2>&1") != 0) {
        printf("gnuplot is not installed: skipping the .png checks\n");
    } else {
        int rc = run(&orbit, "-q", NULL);
        char *e = slurp("err.txt");
        long sz = file_size("orbit.1.png");
        CHECK(rc == 0 && e && *e == '\0', "orbit with gnuplot exits %d, stderr '%s'", rc, e ? e : "");
        CHECK(sz > 1000, "orbit.1.png is %ld bytes (> 1000)", sz);
        CHECK(!exists("orbit.2.png"), "no orbit.2.png (Output, not OutputPlot)");
        free(e);
        rc = run(&orbit, "-q", "--svg", "--out", "svgdir", NULL);
        sz = file_size("svgdir/orbit.1.svg");
        CHECK(rc == 0 && sz > 1000, "--svg --out svgdir: svgdir/orbit.1.svg is %ld bytes", sz);
    }

    /* without gnuplot on PATH: one note, exit 0 */
    const char *old = getenv("PATH");
    char *saved = old ? strdup(old) : NULL;
    mkdir("emptybin", 0755);
    char cwd[4096], dir[4200];
    if (getcwd(cwd, sizeof cwd) == NULL)
        cwd[0] = '\0';
    snprintf(dir, sizeof dir, "%s/emptybin", cwd);
    setenv("PATH", dir, 1);
    remove("osc.2.png");
    int rc = run(&osc, "-q", NULL);
    char *e = slurp("err.txt");
    CHECK(rc == 0 && e && strcmp(e, "osc: note: gnuplot not found; run 'gnuplot osc.2.plt' to draw osc.2.png\n") == 0,
          "PATH without gnuplot: exit %d, stderr '%s'", rc, e ? e : "");
    CHECK(!exists("osc.2.png"), "no osc.2.png");
    free(e);
    rc = run(&osc, "-q", "--out", "nd", NULL);
    e = slurp("err.txt");
    CHECK(rc == 0 && e && strcmp(e, "osc: note: gnuplot not found; run 'cd nd && gnuplot osc.2.plt' to draw osc.2.png\n") == 0,
          "with --out: '%s'", e ? e : "");
    free(e);
    rc = run(&osc, "-q", "--no-plot", NULL);
    e = slurp("err.txt");
    CHECK(rc == 0 && e && *e == '\0', "--no-plot: no note");
    free(e);
    mgrt_list both[2] = {osc_lists[0], osc_lists[1]};
    both[0].plot = 1;
    mgrt_model osc2 = osc;
    osc2.lists = both;
    rc = run(&osc2, "-q", "--svg", NULL);
    e = slurp("err.txt");
    CHECK(rc == 0 && e && strcmp(e, "osc: note: gnuplot not found; run 'gnuplot osc.1.plt osc.2.plt' to draw "
                                    "osc.1.svg and osc.2.svg\n") == 0, "two plot lists: '%s'", e ? e : "");
    free(e);

    /* a gnuplot that fails: a warning with its last line of stderr, still exit 0 */
    mkdir("fakebin", 0755);
    FILE *f = fopen("fakebin/gnuplot", "w");
    if (f) {
        fprintf(f, "#!/bin/sh\necho noise on stdout\necho 'first line' >&2\necho \"\\\"$1\\\" line 3: bad\" >&2\nexit 3\n");
        fclose(f);
    }
    chmod("fakebin/gnuplot", 0755);
    snprintf(dir, sizeof dir, "%s/fakebin:/bin:/usr/bin", cwd);
    setenv("PATH", dir, 1);
    rc = run(&osc, "-q", NULL);
    e = slurp("err.txt");
    char *o = slurp("out.txt");
    CHECK(rc == 0 && e && strcmp(e, "osc: warning: gnuplot failed on osc.2.plt (exit status 3): \"osc.2.plt\" line 3: bad\n") == 0
          && o && *o == '\0', "failing gnuplot: exit %d, stderr '%s'", rc, e ? e : "");
    free(e);
    free(o);
    if (saved) {
        setenv("PATH", saved, 1);
        free(saved);
    } else {
        unsetenv("PATH");
    }
}
/* }==== */

int main(void)
{
    test_osc_basic();
    test_print_times();
    test_methods();
    test_orbit();
    test_wide();
    test_csv_out();
    test_set();
    test_options();
    test_missing();
    test_failures();
    test_plots();
    printf("%d checks, %d failed\n", checks, failures);
    return failures ? 1 : 0;
}
