#!/bin/sh
# tests/e2e/rt_link.sh - a hand-written program in the shape mgc generates (standard headers and
# mgrt.h only) links against build/libmgrt.a and CVODE alone, and runs as language.md 10.4/10.5 say.
# Runs in a scratch directory; MGC_TOP is the checkout (tests/run.sh sets it).
. "$(dirname "$0")/lib/common.sh"
lib="$top/build/libmgrt.a"
[ -f "$lib" ] || { echo "build/libmgrt.a is not built (make build/libmgrt.a)"; exit 77; }

cat > pend.c <<'EOF'
/* pend.c - shaped like mgc's output for the pendulum of language.md 11.1 */
#include <math.h>
#include <stddef.h>
#include "mgrt.h"

static const mgrt_var consts[] = {{"g", "m/s^2", 9.81}, {"L", "m", 1.0}};
static const mgrt_var states[] = {{"phi", "noUnits", 0.52359877559829882}, {"phi'", "1/s", 0.0}};

static int rhs(double t, const double *y, double *dy, const double *c)
{
    (void)t;
    dy[0] = y[1];
    dy[1] = -c[0] / c[1] * sin(y[0]);
    return 0;
}

static int output(double t, const double *y, const double *c, double *cols)
{
    (void)c;
    cols[0] = t;
    cols[1] = y[0];
    return 0;
}

static const char *const names1[] = {"t", "phi"};
static const char *const units1[] = {"sec", "deg"};
static const double factors1[] = {1.0, 0.017453292519943295};
static const mgrt_list lists[] = {{2, 0, 1, names1, units1, factors1}};

static const mgrt_model model = {
    .name = "pend", .source = "pend.mg",
    .nconst = 2, .consts = consts, .nderived = 0, .derive = NULL,
    .nstate = 2, .states = states, .rhs = rhs, .jac = NULL,
    .ncols = 2, .output = output, .nlist = 1, .lists = lists,
    .tInitial = 0.0, .tFinal = 4.0, .tStep = 0.1, .absError = 1.0E-8, .relError = 1.0E-8,
};

int main(int argc, char **argv) { return mgrt_main(argc, argv, &model); }
EOF

${CC:-cc} -std=c11 -Wall -Wextra -Werror -I"$top/runtime" -o pend pend.c "$lib" \
    -lsundials_cvode -lsundials_nvecserial -lm 2>cc.err
check "pend.c links with libmgrt.a and CVODE only" test -x pend
[ -x pend ] || { cat cc.err; exit 1; }

./pend --no-plot >out.txt 2>err.txt
check "./pend exits 0" test $? -eq 0
printf '%% FILE: pend.1\n%%\n%%       t             phi\n%%     (sec)          (deg)\n\n  0.000000E+00   3.000000E+01 \n' >want
head -6 pend.1 >got
check "pend.1 starts as in language.md 10.4" cmp -s want got
check "pend.1 has 41 rows" test "$(tail -n +6 pend.1 | wc -l)" -eq 41
tail -n +3 pend.1 >want
check "stdout is lines 3.. of pend.1" cmp -s want out.txt
check "stderr is empty" test ! -s err.txt

./pend -q --no-plot --set "phi=45 deg" --set L=2 m >out.txt 2>err.txt
check "--set phi=45 deg, L=2 m exits 0, prints nothing" test $? -eq 0 -a ! -s out.txt
check "first row is 45 degrees" test "$(sed -n 6p pend.1)" = "  0.000000E+00   4.500000E+01 "

./pend --bogus >out.txt 2>err.txt
check "--bogus exits 2" test $? -eq 2
check "one error line" test "$(cat err.txt)" = "pend: error: unknown option '--bogus'; see --help"

./pend --help >out.txt 2>err.txt
check "--help exits 0" test $? -eq 0
check "--help lists phi'" grep -q "phi'" out.txt

if command -v gnuplot >/dev/null 2>&1; then
    ./pend -q --out plots >out.txt 2>err.txt
    check "with gnuplot: exit 0, stderr empty" test $? -eq 0 -a ! -s err.txt
    check "plots/pend.1.png drawn" test -s plots/pend.1.png
fi
exit $fail
