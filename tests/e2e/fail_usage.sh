#!/bin/sh
# tests/e2e/fail_usage.sh - bad command lines and I/O errors (language.md "Diagnostics", 10.5,
# issue 7): mgc and the programs it generates give one clear line on stderr and exit 2, and
# mgc leaves no NAME.c, program or temporary file behind.
set -u
. "$(dirname "$0")/lib/common.sh"
one_line() {  # one_line FILE REGEX: FILE is exactly one line, and it matches REGEX
    test "$(wc -l <"$1")" -eq 1 && grep -Eq "$2" "$1"
}
nothing_left() {  # no C file, program or temporary in the current directory
    test -z "$(ls -A | grep -Ev '^(ok\.mg|out\.txt|err\.txt)$')"
}
# a directory of our own: tests/run.sh keeps its log in the current one
mkdir -p usage && cd usage || exit 1
cat > ok.mg <<'EOF2'
Constant k = 4
Variable x''
x'' = -k*x
Input x = 0.1 m, x' = 0 m/s, tFinal = 1 s, tStep = 0.1 s
ODE() ok
EOF2

"$mgc" --bogus ok.mg >out.txt 2>err.txt
rc=$?
check "mgc --bogus: exit 2" test $rc -eq 2
check "mgc --bogus: one line naming the option [known mismatch with issue 7: mgc also prints the usage text]" one_line err.txt "^mgc: error: unknown option '--bogus'"
[ "$(wc -l <err.txt)" -eq 1 ] || sed 's/^/     | /' err.txt
check "mgc --bogus: nothing written" nothing_left

"$mgc" --units=sometimes ok.mg >out.txt 2>err.txt
check "mgc --units=sometimes: exit 2" sh -c 'test $0 -eq 2' $?
check "mgc --units=sometimes: one line [known mismatch with issue 7: mgc also prints the usage text]" one_line err.txt "^mgc: error: .*--units=sometimes"

"$mgc" missing.mg >out.txt 2>err.txt
rc=$?
check "mgc missing.mg: exit 2" test $rc -eq 2
check "mgc missing.mg: one line" one_line err.txt "^mgc: error: cannot read 'missing\.mg': No such file or directory$"

"$mgc" ok.mg/x.mg >out.txt 2>err.txt
check "mgc FILE/x.mg (a file as a directory): exit 2" sh -c 'test $0 -eq 2' $?
check "mgc FILE/x.mg: one line" one_line err.txt "^mgc: error: cannot read 'ok\.mg/x\.mg': Not a directory$"

"$mgc" ok.mg other.mg >out.txt 2>err.txt
check "mgc with two files: exit 2" test $? -eq 2
check "mgc with two files: one line" one_line err.txt "^mgc: error: more than one input file"

"$mgc" >out.txt 2>err.txt
check "mgc without a file: exit 2" test $? -eq 2

"$mgc" -o a/b ok.mg >out.txt 2>err.txt
check "mgc -o a/b: exit 2" sh -c 'test $0 -eq 2' $?
check "mgc -o a/b: one line" one_line err.txt "^mgc: error: -o takes a program name"
check "after the usage errors: nothing written" nothing_left

# an unwritable directory: tests run as root, so chmod does not stop writes; /proc does
here=$(pwd)
(cd /proc && "$mgc" "$here/ok.mg") >out.txt 2>err.txt
rc=$?
check "mgc in an unwritable directory: exit 2" test $rc -eq 2
check "mgc in an unwritable directory: one line 'cannot write 'ok.c''" one_line err.txt "^mgc: error: cannot write 'ok\.c': "
[ -e /proc/ok.c ] && { echo "FAIL /proc/ok.c exists"; fail=1; }

# the C compiler fails: exit 2, and no ok.c or ok is left (language.md: any error, no .c file)
CC=false "$mgc" ok.mg >out.txt 2>err.txt
rc=$?
check "mgc with a failing C compiler: exit 2" test $rc -eq 2
check "mgc with a failing C compiler: one line" one_line err.txt "^mgc: error: the C compiler failed on ok\.c"
check "mgc with a failing C compiler: no ok.c, no ok, no temporary [known mismatch with language.md \"Diagnostics\": mgc leaves ok.c]" nothing_left
rm -f ok.c ok ok.tmp* ok.c.tmp*

# a program: unknown option, bad --set, bad --method -> one line, exit 2
if [ -f "$top/build/libmgrt.a" ] && "$mgc" ok.mg >out.txt 2>err.txt && [ -x ok ]; then
    mkdir -p run && cd run || exit 1
    prog() {  # prog DESCRIPTION REGEX ARGS...
        what=$1; re=$2; shift 2
        ../ok "$@" >out.txt 2>err.txt
        rc=$?
        check "./ok $what: exit 2" test $rc -eq 2
        check "./ok $what: one line" one_line err.txt "$re"
        check "./ok $what: no file written" test -z "$(ls -A | grep -Ev '^(out|err)\.txt$')"
    }
    prog "--bogus" "^ok: error: unknown option '--bogus'; see --help$" --bogus
    prog "--set k=abc" "^ok: error: --set k: 'abc' is not a number$" --set k=abc
    prog "--set k=1e999" "^ok: error: --set k: '1e999' is out of range$" --set k=1e999
    prog "--set k" "^ok: error: --set expects NAME=VALUE" --set k
    prog "--set zz=1" "^ok: error: --set: 'zz' is not a constant, a state or an integration parameter of ok$" --set zz=1
    prog "--set \"x=1 s\"" "^ok: error: --set x: unit 's' does not match the dimension of 'x' \(m\)$" --set "x=1 s"
    prog "--set \"x=1 meterz\"" "^ok: error: --set x: .*meterz" --set "x=1 meterz"
    prog "--set \"absError=1 s\"" "^ok: error: --set absError: " --set "absError=1 s"
    prog "--method rk4" "^ok: error: --method takes adams or bdf, not 'rk4'$" --method rk4
    prog "--set tFinal=-1" "^ok: error: tFinal .* must be greater than tInitial" --set tFinal=-1
    prog "extra argument" "^ok: error: unexpected argument 'extra'; see --help$" extra
    cd ..
else
    echo "FAIL mgc ok.mg did not build the program"; sed 's/^/     | /' err.txt; fail=1
fi
exit $fail
