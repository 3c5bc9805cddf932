# bench/count_ops.awk - a rough static count of the arithmetic in the right-hand side of
# a C file that mgc generated:
#
#   awk -f bench/count_ops.awk NAME.c   ->   "ops=N calls=C lu=U" (N includes the C calls)
#
# Counted in the bodies of model_rhs and of model_solve (the mass-matrix assembly of
# ODE(eqs, unknowns), which model_rhs calls) and its parts model_solve_partN (mgc --split),
# after removing comments:
#   * each binary + - * / (a '-' right after '(', '=', ',', an operator or 'return' is a
#     negation and not counted; ++, --, +=, -=, ->, and the '*' of a declaration are not
#     counted),
#   * each call of a function (sin, cos, pow, sqrt, ...), counted once as one operation,
#     but not the calls of model_solve, mgrt_lu_solve and mgrt_fail, nor if/for/while/
#     sizeof/return;
# ops = operators + calls.  The numeric solve of ODE(eqs, unknowns) is not in the C but in
# libmgrt: for n unknowns about n^3/3 + 2n^2 floating-point operations when the C calls
# mgrt_linear_solve(n, ..., 1 or 2) (a symmetric mass matrix: Cholesky), else 2n^3/3 + 2n^2
# (LU with pivoting; plus about n^2 comparisons and divisions for the pivot search);
# lu= prints that estimate (0 when there is no numeric solve).  When the C factors a
# symmetric matrix itself (the unrolled L D L^T, up to 16 unknowns), its operations are in
# the count and lu= is 0: the fallback after the label mg_general (mgrt_linear_solve, only
# for a matrix that is not positive definite) is not counted.
# Straight-line code only: a loop body is counted once.
function count(s,   i, j, c, prev, nxt, ops, word) {
    ops = 0; ncalls = 0; prev = "("
    for (i = 1; i <= length(s); i++) {
        c = substr(s, i, 1)
        if (c ~ /[A-Za-z_]/) {
            word = c
            while (i < length(s) && substr(s, i + 1, 1) ~ /[A-Za-z_0-9]/) {
                i++
                word = word substr(s, i, 1)
            }
            j = i + 1
            while (substr(s, j, 1) == " ") j++
            if (substr(s, j, 1) == "(" && word !~ /^(if|for|while|sizeof|return|model_solve|model_solve_part[0-9]+|mgrt_lu_solve|mgrt_fail|void)$/)
                ncalls++
            prev = (word == "return") ? "(" : "w"
            continue
        }
        if (c ~ /[0-9.]/) {
            # a number, with an exponent such as 1e-08 (its sign is not an operator)
            while (i < length(s) && substr(s, i + 1, 1) ~ /[0-9.eE]/) {
                i++
                if (substr(s, i, 1) ~ /[eE]/ && substr(s, i + 1, 1) ~ /[-+]/) i++
            }
            prev = "w"
            continue
        }
        if (c == " " || c == "\t" || c == "\n") continue
        nxt = substr(s, i + 1, 1)
        if ((c == "+" || c == "-") && (nxt == c || nxt == "=" || nxt == ">")) {
            i++; prev = "("; continue
        }
        if (c == "*" && prev != "w" && prev != ")" && prev != "]") { prev = "("; continue }  # unary or declaration
        if (c == "+" || c == "*" || c == "/") {
            if (prev == "w" || prev == ")" || prev == "]") ops++
            prev = "("
            continue
        }
        if (c == "-") {
            if (prev == "w" || prev == ")" || prev == "]") ops++
            prev = "("
            continue
        }
        prev = (c == ")" || c == "]") ? c : "("
    }
    return ops + ncalls
}
{ sub(/\/\*.*\*\//, "") }
/^static (int|void) model_(rhs|solve|solve_part[0-9]+)\(/ { infn = 1; depth = 0; started = 0; next }
infn {
    line = $0
    # declarations: "double mg_A[441], mg_b[21];" has no arithmetic
    if (line ~ /^[ \t]*double [A-Za-z_0-9\[\], ]*;[ \t]*$/) line = ""
    if (line ~ /^[ \t]*\(void\)/) line = ""
    if (line ~ /^[ \t]*double \*mg_z, double \*mg_A, double \*mg_b\)/) line = ""   # a part's parameters
    if (line ~ /^mg_general:/) fallback = 1
    if (fallback) line = ""
    if (!fallback && match($0, /mgrt_(lu|linear)_solve\([0-9]+/)) {
        t = substr($0, RSTART, RLENGTH)
        sub(/^[a-z_]*\(/, "", t)
        nlu = t + 0
        sym = ($0 ~ /mgrt_linear_solve\([^)]*, *[12]\)/)
    }
    for (k = 1; k <= length($0); k++) {
        ch = substr($0, k, 1)
        if (ch == "{") { depth++; started = 1 }
        if (ch == "}") depth--
    }
    body = body "\n" line
    if (started && depth == 0) { infn = 0; fallback = 0 }
}
END {
    total = count(body)
    if (nlu == 0) lu = 0
    else if (sym) lu = int(nlu * nlu * nlu / 3 + 2 * nlu * nlu)        # Cholesky, two triangular solves
    else lu = int(2 * nlu * nlu * nlu / 3 + 2 * nlu * nlu)             # LU, two triangular solves
    printf "ops=%d calls=%d lu=%d\n", total, ncalls, lu
}
