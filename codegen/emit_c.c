/* codegen/emit_c.c - the ODE system as readable C: one function for the
 * right-hand side, one for the output columns, tables of the constants and
 * states, and main() calling libmgrt.  Every equation carries a comment with
 * the script line it came from.  The functions' bodies come from the walk
 * (walk.h) through the C emitter below; what only C has is here too: the
 * unrolled L D L^T, the coefficient matrix split into several functions, the
 * Jacobian, the mgrt_model table and the embedding header. */
#include "codegen.h"

#include "walk.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- C identifiers for symbols ---- */

static const char *const taken[] = {
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum",
    "extern", "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return",
    "short", "signed", "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void",
    "volatile", "while", "main", "t", "y", "dy", "c", "col", "sin", "cos", "tan", "asin", "acos", "atan",
    "atan2", "sinh", "cosh", "tanh", "exp", "log", "log10", "fabs", "fmin", "fmax", "floor", "ceil",
    "round", "trunc", "pow", "sqrt", "mg_sign", "MG_PI", "NAN", "HUGE_VAL", "errno", NULL};

/* ---- emitting ---- */

static void c_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void c_double(FILE *f, double v)
{
    if (isnan(v))
        fputs("NAN", f);
    else {
        char b[64];
        snprintf(b, sizeof b, "%.17g", v);
        if (!strpbrk(b, ".eE"))
            strcat(b, ".0");
        fputs(b, f);
    }
}

/* The names of one model's functions and tables: model_rhs, model_consts, ..., list1_names and
 * the table `model`; in a program of several runs (language.md 10.3) run1_rhs, ...,
 * run1_list1_names and run1_model, one set per run (cg_emit_runs). */
static const char *P = "model", *LP = "", *S = "model";

static const char *fname(const char *what)
{
    return arena_printf("%s_%s", P, what);
}


/* A symmetric coefficient matrix of up to LDL_UNROLL_MAX unknowns (a mass matrix) is
 * factored in the C itself: A = L D L^T, unrolled, entries that are zero in the
 * expressions (and the fill-in they imply) skipped.  It is the Cholesky factorization
 * mgrt_linear_solve would do, without its loops, copies and pivot search, and it takes
 * the same decisions: the first call records each diagonal entry as its row's scale,
 * and a diagonal entry that falls to 1e-10 of it, a pivot d_i not above 1e-10 of A_ii,
 * or a non-finite diagonal leaves A and b (untouched) to mgrt_linear_solve, which
 * pivots or reports the matrix singular.  Above the limit the straight-line code grows
 * as n^3/6 lines and the compile time with it, so the loops of libmgrt take over. */
enum { LDL_UNROLL_MAX = 16 };

static void emit_ldlt(Walk *g, int n)
{
    FILE *f = g->f;
    const Model *m = g->m;
    /* nz[i*n+j], j <= i: w_ij = l_ij * d_j (and l_ij) may be nonzero */
    char *nz = xcalloc((size_t)(n * n), 1);
    char *bz = xcalloc((size_t)n, 1);
    fprintf(f, "    /* A = L D L^T (A is symmetric; its lower triangle, unrolled): row i has\n"
               "     * w_ij = A_ij - sum_k<j w_ik l_jk, l_ij = w_ij / d_j, d_i = A_ii - sum_k<i w_ik l_ik;\n"
               "     * then L u = b, x = L^-T (u / d).  Anything doubtful goes to mgrt_linear_solve. */\n");
    fprintf(f, "    if (!(mg_ref[0] > 0))\n        for (int i = 0; i < %d; i++)\n"
               "            mg_ref[i] = mg_A[i * %d] > 0 ? mg_A[i * %d] : 1;\n", n, n + 1, n + 1);
    /* the pattern first: which l_ij and u_i can be nonzero, and which 1/d_j are used */
    for (int i = 0; i < n; i++)
        for (int j = 0; j <= i; j++) {
            int any = !ex_is_zero(m->imp_A[i * n + j]);
            for (int k = 0; k < j && !any; k++)
                any = nz[i * n + k] && nz[j * n + k];
            nz[i * n + j] = (char)any;
        }
    for (int i = 0; i < n; i++) {
        int any = !ex_is_zero(m->imp_b[i]);
        for (int k = 0; k < i && !any; k++)
            any = nz[i * n + k] && bz[k];
        bz[i] = (char)any;
    }
    char *rused = xcalloc((size_t)n, 1);
    for (int j = 0; j < n; j++) {
        rused[j] = bz[j];
        for (int i = j + 1; i < n && !rused[j]; i++)
            rused[j] = nz[i * n + j];
    }
    for (int i = 0; i < n; i++) {
        for (int j = 0; j <= i; j++) {
            if (j == i || !nz[i * n + j])
                continue;
            fprintf(f, "    const double mg_w%d_%d = ", i, j);
            int first = 1;
            if (!ex_is_zero(m->imp_A[i * n + j])) {
                fprintf(f, "mg_A[%d]", i * n + j);
                first = 0;
            }
            for (int k = 0; k < j; k++)
                if (nz[i * n + k] && nz[j * n + k]) {
                    fprintf(f, "%smg_w%d_%d*mg_l%d_%d", first ? "-" : " - ", i, k, j, k);
                    first = 0;
                }
            fprintf(f, ";\n    const double mg_l%d_%d = mg_w%d_%d*mg_r%d;\n", i, j, i, j, j);
        }
        fprintf(f, "    const double mg_d%d = mg_A[%d]", i, i * n + i);
        for (int k = 0; k < i; k++)
            if (nz[i * n + k])
                fprintf(f, " - mg_w%d_%d*mg_l%d_%d", i, k, i, k);
        fprintf(f, ";\n    if (!(mg_A[%d] > 1e-10*mg_ref[%d]) || !isfinite(mg_A[%d]) || !(mg_d%d > 1e-10*mg_A[%d]))\n"
                   "        goto mg_general;\n", i * n + i, i, i * n + i, i, i * n + i);
        if (rused[i])
            fprintf(f, "    const double mg_r%d = 1/mg_d%d;\n", i, i);
    }
    for (int i = 0; i < n; i++) {
        if (!bz[i])
            continue;
        fprintf(f, "    const double mg_u%d = ", i);
        int first = 1;
        if (!ex_is_zero(m->imp_b[i])) {
            fprintf(f, "mg_b[%d]", i);
            first = 0;
        }
        for (int k = 0; k < i; k++)
            if (nz[i * n + k] && bz[k]) {
                fprintf(f, "%smg_l%d_%d*mg_u%d", first ? "-" : " - ", i, k, k);
                first = 0;
            }
        fprintf(f, ";\n");
    }
    /* x_i = u_i / d_i - sum_k>i l_ki x_k, from the last row up; xz: x_k may be nonzero */
    char *xz = xcalloc((size_t)n, 1);
    for (int i = n - 1; i >= 0; i--) {
        int any = bz[i];
        for (int k = i + 1; k < n && !any; k++)
            any = nz[k * n + i] && xz[k];
        xz[i] = (char)any;
        fprintf(f, "    mg_x[%d] = ", i);
        int first = 1;
        if (bz[i]) {
            fprintf(f, "mg_u%d*mg_r%d", i, i);
            first = 0;
        }
        for (int k = i + 1; k < n; k++)
            if (nz[k * n + i] && xz[k]) {
                fprintf(f, "%smg_l%d_%d*mg_x[%d]", first ? "-" : " - ", k, i, k);
                first = 0;
            }
        fprintf(f, "%s;\n", first ? "0" : "");
    }
    fprintf(f, "    return 0;\nmg_general:\n");
    free(rused);
    free(nz);
    free(bz);
    free(xz);
}

/* A coefficient matrix whose expressions exceed split_nodes distinct nodes (by default
 * CG_SPLIT_DEFAULT, about 90 KB of C) is assembled by several functions of about
 * SPLIT_BYTES each: gcc's time and memory grow
 * faster than linearly with the size of one function (chain3d n = 12, 370 KB in one
 * function: 22 s and 840 MB; in 7 parts: 5.6 s and 250 MB, and twice as fast to run, with
 * fewer spills).  The shared subexpressions are then the elements of one array mg_z that
 * model_solve declares and passes to each part, the assigned names it computes first are
 * passed in mg_n. */
enum { SPLIT_BYTES = 40000 };

/* the parts being written: the symbols each prints (recorded as the printer names them),
 * and its text, in a memory stream */
typedef struct Track {
    Walk *g;
    Uses *cur;
    FILE *pf;                   /* the part being written */
    char *text;
    size_t len;
    PtrVec texts, uses;         /* the parts done */
} Track;

static const char *track_id(Sym *s, void *ctx)
{
    Track *tr = ctx;
    if (!uses_has(tr->cur, s))
        uses_add(tr->cur, s);
    return walk_id(s, &tr->g->nm);
}

static FILE *membuf(char **text, size_t *len)
{
    FILE *f = open_memstream(text, len);
    if (!f) {
        fprintf(stderr, "mgc: out of memory\n");
        abort();
    }
    return f;
}

static void part_begin(Track *tr)
{
    tr->text = NULL;
    tr->len = 0;
    tr->pf = membuf(&tr->text, &tr->len);
    tr->cur = xcalloc(1, sizeof *tr->cur);
    tr->cur->m = tr->g->m;
}

static void part_end(Track *tr)
{
    fclose(tr->pf);
    vec_push(&tr->texts, tr->text);
    vec_push(&tr->uses, tr->cur);
}

/* cse's next stream: a new part once this one has SPLIT_BYTES (also between the locals
 * of one entry, whose first use can bring in many) */
static FILE *part_next(void *ctx, FILE *cur)
{
    Track *tr = ctx;
    if (cur != tr->pf || ftell(cur) < SPLIT_BYTES)
        return cur;
    part_end(tr);
    part_begin(tr);
    return tr->pf;
}

/* the shared subexpressions of the parts: elements of the array mg_z that model_solve
 * declares and passes to each */
static const char *array_local(void *ctx, FILE *f, const char *indent, int k, const char *text)
{
    (void)ctx;
    char *id = arena_printf("mg_z[%d]", k);
    fprintf(f, "%s%s = %s;\n", indent, id, text);
    return id;
}

static void c_fn_begin(Walk *w, CgFn fn);

static void emit_solve_split(Walk *g, Uses *u, Ex **roots, int nr, int symmetric)
{
    FILE *f = g->f;
    const Model *m = g->m;
    int n = m->nimp;
    Uses um = {.m = g->m};      /* what model_solve itself prints */
    Track tr = {.g = g, .cur = &um};
    Cse *cs = cse_new(&ex_langs[LANG_C], track_id, &tr, array_local, NULL);
    for (int i = 0; i < m->nname; i++)
        if (uses_has(u, m->names[i].sym))
            cse_use(cs, m->names[i].def);
    for (int i = 0; i < nr + n; i++)
        cse_use(cs, roots[i]);

    /* model_solve's own text: the assigned names, which the parts get in mg_n */
    char *mtext = NULL;
    size_t mlen = 0;
    FILE *mf = membuf(&mtext, &mlen);
    int nn = 0;
    for (int i = 0; i < m->nname; i++) {
        const MName *nm = &m->names[i];
        if (!uses_has(u, nm->sym))
            continue;
        const char *id = walk_id(nm->sym, &g->nm);
        const char *text = cse_def(cs, mf, "    ", nm->def, id);
        walk_comment_to(g, mf, "    ", nm->line, nm->text);
        fprintf(mf, "    const double %s = %s;\n    mg_n[%d] = %s;\n", id, text, nn++, id);
    }
    fclose(mf);

    /* the parts: the entries in order, a new part whenever one has SPLIT_BYTES of text */
    part_begin(&tr);
    cse_set_next(cs, part_next, &tr);
    for (int k = 0, i = 0; k < nr + n; k++) {
        const char *t = cse_expr(cs, tr.pf, "    ", roots[k]);
        FILE *pf = cse_stream(cs, tr.pf);
        if (k < nr) {
            while (symmetric && i % n > i / n)      /* the k-th entry computed: mg_A[i] */
                i++;
            fprintf(pf, "    mg_A[%d] = %s;\n", i++, t);
        } else {
            fprintf(pf, "    mg_b[%d] = %s;\n", k - nr, t);
        }
        cse_next(cs, pf);
    }
    cse_set_next(cs, NULL, NULL);
    part_end(&tr);
    tr.cur = &um;
    PtrVec texts = tr.texts, uses = tr.uses;
    int nparts = texts.n;

    int nz = cse_nlocals(cs);
    for (int p = 0; p < nparts; p++) {
        Uses *pu = uses.v[p];
        fprintf(f, "/* part %d of %d of model_solve's coefficient matrix and right-hand side */\n", p + 1, nparts);
        fprintf(f, "static void %s_solve_part%d(double t, const double *y, const double *c, const double *mg_n,\n"
                   "                              double *mg_z, double *mg_A, double *mg_b)\n{\n", P, p + 1);
        fprintf(f, "    (void)t;\n    (void)y;\n    (void)c;\n    (void)mg_n;\n    (void)mg_z;\n    (void)mg_A;\n    (void)mg_b;\n");
        walk_declare(g, pu, 1);
        for (int i = 0, j = 0; i < m->nname; i++)
            if (uses_has(u, m->names[i].sym)) {
                if (uses_has(pu, m->names[i].sym))
                    fprintf(f, "    const double %s = mg_n[%d];\n", walk_id(m->names[i].sym, &g->nm), j);
                j++;
            }
        fputs(texts.v[p], f);
        fprintf(f, "}\n\n");
        free(texts.v[p]);
        uses_free(pu);
        free(pu);
    }
    /* model_solve up to its assembly; the caller writes the solve */
    c_fn_begin(g, CG_SOLVE);
    f = g->f;                   /* c_fn_begin's memory stream */
    walk_declare(g, &um, 1);
    fprintf(f, "    double mg_n[%d], mg_z[%d];    /* the names, the shared subexpressions */\n", nn + 1, nz + 1);
    fputs(mtext, f);
    free(mtext);
    fprintf(f, "    double mg_A[%d], mg_b[%d];\n", n * n, n);
    if (symmetric && n > 1)
        fprintf(f, "    /* symmetric: the lower triangle (libmgrt copies it to the upper one if needed) */\n");
    for (int p = 0; p < nparts; p++)
        fprintf(f, "    %s_solve_part%d(t, y, c, mg_n, mg_z, mg_A, mg_b);\n", P, p + 1);
    cse_free(cs);
    uses_free(&um);
}

/* ---- the C emitter: the walk's pieces as C ---- */

static const char *const c_arrays[] = {
    [CG_C] = "c", [CG_Y] = "y", [CG_DY] = "dy", [CG_COL] = "col",
    [CG_A] = "mg_A", [CG_B] = "mg_b", [CG_X] = "mg_x", [CG_JACM] = "jac",
    [CG_SF] = "mg_f", [CG_SMAG] = "mg_mag", [CG_SJ] = "mg_J",
};

/* The functions of a run are written to a memory stream, so that the parts of their long
 * sums and products (cse.c), functions of their own, can be written before them: gcc -O2
 * compiles a function in a time that grows faster than linearly with its length (a
 * right-hand side of 4,000 terms, each a call of pow: 9 s in one function, 2 s in 20 parts;
 * the 20,000-term sum of issue 16 took more than 7 minutes). */
typedef struct CFns {
    FILE *file;                 /* the program; NULL: not inside a function */
    char *body, *parts;
    size_t blen, plen;
    FILE *pf;                   /* the parts of the function being written, once there are some */
    const char *fn;             /* its name */
    int nparts;                 /* the parts of the run so far */
} CFns;

static const char *c_part(void *ctx, const char *text, int n, const char *const *ids)
{
    Walk *w = ctx;
    CFns *b = w->ctx;
    if (!b || !b->file)
        return NULL;
    if (!b->pf)
        b->pf = membuf(&b->parts, &b->plen);
    const char *name = arena_printf("%s_part%d", b->fn, ++b->nparts);
    fprintf(b->pf, "/* a part of a long sum or product of %s */\nstatic MGRT_NOINLINE double %s(", b->fn, name);
    char *call = arena_printf("%s(", name);
    int k = 0;
    for (int i = 0; i < n; i++) {
        if (!strcmp(ids[i], w->em->pi))
            continue;
        fprintf(b->pf, "%sdouble %s", k ? ", " : "", ids[i]);
        call = arena_printf("%s%s%s", call, k++ ? ", " : "", ids[i]);
    }
    fprintf(b->pf, "%s)\n{\n    return %s;\n}\n\n", k ? "" : "void", text);
    return arena_printf("%s)", call);
}

/* SolveSetInput's residuals mg_f, term magnitudes mg_mag and Jacobian mg_J (walk_setinput) */
static void c_setinput_begin(Walk *w)
{
    const MSetInput *si = w->orig->setinput;
    FILE *f = w->f;
    int n = si->n;
    walk_comment_to(w, f, "", si->line, si->text);
    fprintf(f, "/* SolveSetInput: mg_f = the equations, mg_mag = the largest of each one's terms, mg_J[i*%d + j] =\n"
               " * d mg_f[i] / d x[j], with x:", n);
    for (int j = 0; j < n; j++)
        fprintf(f, " %s", si->x[j]->name);
    fprintf(f, " */\nstatic int %s_setinput(const double *c, const double *y, double *mg_f, double *mg_J, double *mg_mag)\n{\n", P);
    fprintf(f, "    const double t = ");
    c_double(f, w->m->tInitial);
    fprintf(f, ";\n    (void)t;\n    (void)y;\n    (void)c;\n");
}

/* fmax(fabs(v0), fmax(fabs(v1), ... fabs(vn-1))) */
static const char *c_max_abs(Walk *w, int n, const char *const *v)
{
    (void)w;
    const char *s = arena_printf("fabs(%s)", v[n - 1]);
    for (int k = n - 2; k >= 0; k--)
        s = arena_printf("fmax(fabs(%s), %s)", v[k], s);
    return s;
}

static void c_fn_begin(Walk *w, CgFn fn)
{
    static const char *const fn_names[] = {
        [CG_RHS] = "rhs", [CG_OUTPUT] = "output", [CG_SOLVE] = "solve", [CG_JAC] = "jac",
        [CG_DERIVE] = "derive", [CG_INITIAL] = "initial", [CG_SETINPUT] = "setinput",
    };
    CFns *b = w->ctx;
    if (b && !b->file && fn != CG_SETINPUT) {  /* model_setinput: written as it goes, without parts */
        b->file = w->f;
        b->body = NULL;
        b->blen = 0;
        w->f = membuf(&b->body, &b->blen);
        b->fn = fname(fn_names[fn]);
    }
    FILE *f = w->f;
    const Model *m = w->m;
    switch (fn) {
    case CG_SETINPUT:
        c_setinput_begin(w);
        return;
    case CG_RHS:
        fprintf(f, "/* the right-hand side: dy = f(t, y) */\n");
        fprintf(f, "static int %s_rhs(double t, const double *y, double *dy, const double *c)\n{\n", P);
        break;
    case CG_OUTPUT:
        fprintf(f, "/* the output columns of every list, in SI units */\n");
        fprintf(f, "static int %s_output(double t, const double *y, const double *c, double *col)\n{\n", P);
        break;
    case CG_JAC:
        fprintf(f, "/* the Jacobian of the right-hand side, column-major: jac[i + j*%d] = d dy[i] / d y[j] */\n", m->nstate);
        fprintf(f, "static int %s_jac(double t, const double *y, double *jac, const double *c)\n{\n", P);
        break;
    case CG_SOLVE:
        walk_comment_to(w, f, "", m->imp_line, m->imp_text);
        if (m->rec)
            fprintf(f, "/* in its recursive form: the articulated-body algorithm over %d bodies (%d with a joint of\n"
                       " * their own), in N's basis, each body's motion referred to its mass centre */\n",
                    m->rec->nbody, m->rec->njoint);
        fprintf(f, m->rec ? "/* the unknowns x:" : "/* the unknowns x of A x = b:");
        for (int i = 0; i < m->nimp; i++)
            fprintf(f, " x[%d] = %s", i, m->imp_x[i]->name);
        fprintf(f, " */\nstatic int %s_solve(double t, const double *y, const double *c, double *mg_x)\n{\n", P);
        break;
    case CG_DERIVE:
        fprintf(f, "/* constants defined by expressions of the others%s */\n",
                hoist_count(w->hs) ? ", and the products and sums of constants the functions below use (mg_k...)" : "");
        fprintf(f, "static int %s_derive(double *c)\n{\n", P);
        return;
    case CG_INITIAL:
        fprintf(f, "/* Input values given as EvaluateToNumber(...): computed at start */\n");
        fprintf(f, "static int %s_initial(double *c, double *y)\n{\n    const double t = ", P);
        c_double(f, m->tInitial);
        fprintf(f, ";\n    (void)t;\n    (void)c;\n    (void)y;\n");
        return;
    }
    fprintf(f, "    (void)t;\n    (void)y;\n    (void)c;\n");
}

static void c_fn_end(Walk *w, CgFn fn)
{
    if (fn != CG_SOLVE)             /* c_solve's phase 1 ends model_solve */
        fprintf(w->f, "    return 0;\n}\n\n");
    CFns *b = w->ctx;
    if (b && b->file) {
        fclose(w->f);
        w->f = b->file;
        b->file = NULL;
        if (b->pf) {
            fclose(b->pf);
            b->pf = NULL;
            fputs(b->parts, w->f);
            free(b->parts);
        }
        fputs(b->body, w->f);
        free(b->body);
    }
}

static void c_solve_call(Walk *w, int n)
{
    fprintf(w->f, "    double mg_x[%d];\n", n);
    fprintf(w->f, "    if (%s_solve(t, y, c, mg_x) < 0)\n        return -1;\n", P);
}

static void c_store(Walk *w, const char *id, const char *target, const char *text, const char *note, int used)
{
    if (id) {
        fprintf(w->f, "    const double %s = %s = %s;\n", id, target, text);
        if (!used)
            fprintf(w->f, "    (void)%s;\n", id);
    } else {
        fprintf(w->f, "    %s = %s;    /* %s */\n", target, text, note);
    }
}

static void c_solve(Walk *w, int n, int symmetric, int phase)
{
    FILE *f = w->f;
    if (phase == 0) {
        fprintf(f, "    double mg_A[%d], mg_b[%d];\n", n * n, n);
        if (symmetric && n > 1)
            fprintf(f, "    /* symmetric: the lower triangle (libmgrt copies it to the upper one if needed) */\n");
        return;
    }
    fprintf(f, "    static double mg_ref[%d];    /* each row's scale at the first call */\n", n);
    if (symmetric && n <= LDL_UNROLL_MAX)
        emit_ldlt(w, n);
    fprintf(f, "    if (mgrt_linear_solve(%d, mg_A, mg_b, mg_ref, %d) != 0) {\n", n, symmetric ? 2 : 0);
    fprintf(f, "        mgrt_fail(\"singular coefficient matrix in ODE equations\");\n        return -1;\n    }\n");
    fprintf(f, "    for (int i = 0; i < %d; i++)\n        mg_x[i] = mg_b[i];\n    return 0;\n}\n\n", n);
}

/* The recursive form in parts of REC_PART steps (when it has more than 2 parts' worth): gcc's
 * register allocation grows faster than the size of one function, and the articulated-body
 * algorithm of 100 bodies is 15,000 steps.  Each part is a function; the steps a later part or
 * the unknowns read go through mg_s. */
enum { REC_PART = 400 };

static void c_pivot(Walk *w, const char *id);

typedef struct RecIdx { const MRec *r; int *slot; size_t cap; } RecIdx;

/* the steps of r by symbol (free ri.slot) */
static RecIdx rec_idx_new(const MRec *r)
{
    RecIdx ri = {r, NULL, 16};
    while (ri.cap < 2 * (size_t)r->n + 2)
        ri.cap *= 2;
    ri.slot = xcalloc(ri.cap, sizeof *ri.slot);
    for (int k = 0; k < r->n; k++) {
        size_t j = ((size_t)(unsigned)r->sym[k]->id * 2654435761u) & (ri.cap - 1);
        while (ri.slot[j])
            j = (j + 1) & (ri.cap - 1);
        ri.slot[j] = k + 1;
    }
    return ri;
}

static int rec_index(const RecIdx *ri, Sym *s)
{
    size_t j = ((size_t)(unsigned)s->id * 2654435761u) & (ri->cap - 1);
    while (ri->slot[j]) {
        if (ri->r->sym[ri->slot[j] - 1] == s)
            return ri->slot[j] - 1;
        j = (j + 1) & (ri->cap - 1);
    }
    return -1;
}

/* the steps e reads directly (a step's own definition is not entered) */
static void rec_reads(const RecIdx *ri, Ex *e, IdSet *seen, int part, char *exported)
{
    if (e->kind == EX_NUM || !idset_add(seen, e->id))
        return;
    if (e->kind == EX_SYM) {
        int k = rec_index(ri, e->u.sym);
        if (k >= 0 && (part < 0 || k / REC_PART < part))
            exported[k] = 1;
        return;
    }
    Ex *pair[2];
    Ex *const *ops;
    int n = ex_operands(e, pair, &ops);
    for (int i = 0; i < n; i++)
        rec_reads(ri, ops[i], seen, part, exported);
}

static void rec_note(Walk *g, const char *note)
{
    fprintf(g->f, "    /* ");
    for (const char *p = note; *p; p++)
        fputc(*p == '*' && p[1] == '/' ? ' ' : *p, g->f);
    fprintf(g->f, " */\n");
}

/* ---- the recursive form with one function per shape of body ----
 * The steps of one body in one pass (a segment, MRec.seg) are the same computation for every
 * body of the same shape (a chain's links, which differ in their coordinates and their
 * parents' values only).  Segments whose steps print the same, with the values they read from
 * outside (constants, states, earlier segments' steps, t) as inputs e0, e1, ..., share one
 * function; each body calls it with a table of where its inputs are in mg_v
 * (t, the constants, the states, then the steps other segments read) and where its results
 * go.  A chain of 100 bodies has a handful of functions instead of 15,000 statements: gcc
 * compiles it in a fraction of the time, and the code stays in the instruction cache. */

typedef struct Seg {
    int k0, n;              /* its steps */
    int cls;                /* its shape */
    int nin;
    Sym **in;               /* the inputs in the order of e0, e1, ... */
    int out0;               /* where its exported steps go in mg_v */
} Seg;

typedef struct CanonMemo { int id; char *text; } CanonMemo;

typedef struct Shared {
    Walk *g;
    const MRec *r;
    RecIdx ri;
    int *segof, *posof;     /* by step */
    Seg *segs;
    int nseg;
    const Seg *cur;         /* the segment being printed */
    PtrVec in;              /* its inputs, while they are found */
    int *vslot;             /* by symbol id hash: index + 1 into mg_v of constants and states */
    Sym **vsym;
    size_t vcap;
    const char **local;     /* the local of each step of the segment printed */
    int bail;
    CanonMemo *memo;        /* canon's text without inputs, by node, in one segment */
    size_t mcap, mn;
} Shared;

/* a growing string (malloc'ed) */
typedef struct SB { char *s; size_t n, cap; } SB;

enum { CANON_MAX = 20000 };       /* characters of a step's text for shared functions */

static void sb_put(SB *b, const char *t)
{
    size_t k = strlen(t);
    if (b->n + k + 1 > b->cap) {
        b->cap = (b->n + k + 1) * 2 + 64;
        b->s = xrealloc(b->s, b->cap);
    }
    memcpy(b->s + b->n, t, k + 1);
    b->n += k;
}

static void sb_fmt(SB *b, const char *fmt, int v)
{
    char t[64];
    snprintf(t, sizeof t, fmt, v);
    sb_put(b, t);
}

/* a number's exact text (rationals p/q, floats by their bits) without the arena */
static void sb_num(SB *b, Num n)
{
    char t[64];
    if (!n.flt && n.q == 1 && n.p > -1000000 && n.p < 1000000) {
        /* the common case (1, -1, 2), without printf */
        char *e = t + sizeof t - 1, *q = e;
        int64_t v = n.p < 0 ? -n.p : n.p;
        *q = 0;
        do
            *--q = (char)('0' + v % 10);
        while ((v /= 10) != 0);
        if (n.p < 0)
            *--q = '-';
        sb_put(b, q);
        return;
    }
    if (n.flt)
        snprintf(t, sizeof t, "%a", n.f);
    else if (n.q == 1)
        snprintf(t, sizeof t, "%lld", (long long)n.p);
    else
        snprintf(t, sizeof t, "%lld/%lld", (long long)n.p, (long long)n.q);
    sb_put(b, t);
}

typedef struct Op { char *key; Ex *e; Num c; int i; } Op;

static int op_cmp(const void *a, const void *b)
{
    const Op *x = a, *y = b;
    int c = strcmp(x->key, y->key);
    return c ? c : x->i - y->i;
}

static int input_of(Shared *sh, Sym *s)
{
    for (int i = 0; i < sh->in.n; i++)
        if (sh->in.v[i] == s)
            return i;
    vec_push(&sh->in, s);
    return sh->in.n - 1;
}

/* e's text into b: the segment's own steps as t<position>, constants by name, pi, and every
 * other symbol as E (with_inputs: as e<input>, numbered in the order met); the operands of a
 * sum or product in the order of their texts without input numbers, so that the order of the
 * nodes (their ids) does not matter */
static void canon(Shared *sh, Ex *e, int seg, int with_inputs, SB *b);

static void memo_clear(Shared *sh)
{
    for (size_t i = 0; i < sh->mcap; i++) {
        free(sh->memo[i].text);
        sh->memo[i].text = NULL;
        sh->memo[i].id = 0;
    }
    sh->mn = 0;
}

/* e's text without input numbers (an operand's sort key), once per node and segment: a
 * node shared by several operands is not printed again at each level (2^depth texts) */
static const char *canon_key(Shared *sh, Ex *e, int seg)
{
    if (2 * (sh->mn + 1) > sh->mcap) {
        size_t oc = sh->mcap;
        CanonMemo *old = sh->memo;
        sh->mcap = oc ? 2 * oc : 256;
        sh->memo = xcalloc(sh->mcap, sizeof *sh->memo);
        for (size_t i = 0; i < oc; i++)
            if (old[i].text) {
                size_t j = (size_t)(unsigned)old[i].id * 2654435761u & (sh->mcap - 1);
                while (sh->memo[j].text)
                    j = (j + 1) & (sh->mcap - 1);
                sh->memo[j] = old[i];
            }
        free(old);
    }
    size_t j = (size_t)(unsigned)e->id * 2654435761u & (sh->mcap - 1);
    while (sh->memo[j].text && sh->memo[j].id != e->id)
        j = (j + 1) & (sh->mcap - 1);
    if (!sh->memo[j].text) {
        SB k = {0};
        canon(sh, e, seg, 2, &k);
        /* (the table may have grown meanwhile: find the slot again) */
        j = (size_t)(unsigned)e->id * 2654435761u & (sh->mcap - 1);
        while (sh->memo[j].text && sh->memo[j].id != e->id)
            j = (j + 1) & (sh->mcap - 1);
        if (sh->memo[j].text) {
            free(k.s);
            return sh->memo[j].text;
        }
        sh->memo[j].id = e->id;
        sh->memo[j].text = k.s ? k.s : xcalloc(1, 1);
        sh->mn++;
    }
    return sh->memo[j].text;
}

/* with_inputs 0 is canon_key's text (memoized); 2 is that text being made */
static void canon(Shared *sh, Ex *e, int seg, int with_inputs, SB *b)
{
    /* the text is of the tree, not the DAG: a step whose expression is that large (Lagrange's
     * generalized forces of a potential, -D(U, qj)) is no shape to share */
    if (sh->bail || b->n > CANON_MAX) {
        sh->bail = 1;
        return;
    }
    if (with_inputs == 0 && e->kind != EX_NUM && e->kind != EX_SYM) {
        sb_put(b, canon_key(sh, e, seg));
        return;
    }
    if (with_inputs == 2)
        with_inputs = 0;
    switch (e->kind) {
    case EX_NUM:
        sb_num(b, e->u.num);
        return;
    case EX_SYM: {
        Sym *s = e->u.sym;
        if (s->kind == SYM_PI) {
            sb_put(b, "pi");
            return;
        }
        if (s->kind == SYM_NAME)
            sh->bail = 1;
        int k = rec_index(&sh->ri, s);
        if (k >= 0 && sh->segof[k] == seg)
            sb_fmt(b, "t%d", sh->posof[k]);
        else if (with_inputs)
            sb_fmt(b, "e%d", input_of(sh, s));
        else
            sb_put(b, "E");
        return;
    }
    case EX_ADD: case EX_MUL: {
        int add = e->kind == EX_ADD, m = add ? e->u.add.n : e->u.mul.n;
        Op *ops = xmalloc((size_t)(m + 1) * sizeof *ops);
        for (int i = 0; i < m; i++) {
            SB k = {0};
            ops[i].e = add ? e->u.add.terms[i] : e->u.mul.bases[i];
            ops[i].c = add ? e->u.add.coefs[i] : e->u.mul.exps[i];
            ops[i].i = i;
            sb_num(&k, ops[i].c);
            sb_put(&k, ":");
            canon(sh, ops[i].e, seg, 0, &k);
            ops[i].key = k.s;
        }
        qsort(ops, (size_t)m, sizeof *ops, op_cmp);
        sb_put(b, add ? "(+ " : "(* ");
        sb_num(b, add ? e->u.add.coef : e->u.mul.coef);
        for (int i = 0; i < m; i++) {
            sb_put(b, " ");
            sb_num(b, ops[i].c);
            sb_put(b, ":");
            canon(sh, ops[i].e, seg, with_inputs, b);
            free(ops[i].key);
        }
        sb_put(b, ")");
        free(ops);
        return;
    }
    case EX_POW:
        sb_put(b, "(^ ");
        canon(sh, e->u.pow.base, seg, with_inputs, b);
        sb_put(b, " ");
        canon(sh, e->u.pow.exp, seg, with_inputs, b);
        sb_put(b, ")");
        return;
    case EX_FN:
        sb_put(b, "(");
        sb_put(b, fn_name(e->u.fn.fn));
        for (int i = 0; i < e->u.fn.n; i++) {
            sb_put(b, " ");
            canon(sh, e->u.fn.args[i], seg, with_inputs, b);
        }
        sb_put(b, ")");
        return;
    }
}

static const char *shared_name(Sym *s, void *ctx)
{
    Shared *sh = ctx;
    if (s->kind == SYM_PI)
        return "MG_PI";
    int k = rec_index(&sh->ri, s);
    if (k >= 0 && sh->segof[k] == sh->cur - sh->segs)
        return sh->local[sh->posof[k]];
    for (int i = 0; i < sh->cur->nin; i++)
        if (sh->cur->in[i] == s)
            return arena_printf("e%d", i);
    return "mg_unknown";            /* not reached: every input was found by canon */
}

static int vindex(Shared *sh, Sym *s)
{
    size_t j = ((size_t)(unsigned)s->id * 2654435761u) & (sh->vcap - 1);
    while (sh->vslot[j]) {
        if (sh->vsym[j] == s)
            return sh->vslot[j] - 1;
        j = (j + 1) & (sh->vcap - 1);
    }
    return -1;
}

static void vput(Shared *sh, Sym *s, int at)
{
    size_t j = ((size_t)(unsigned)s->id * 2654435761u) & (sh->vcap - 1);
    while (sh->vslot[j])
        j = (j + 1) & (sh->vcap - 1);
    sh->vslot[j] = at + 1;
    sh->vsym[j] = s;
}

/* mg_v[...] of a constant, state, t or exported step, in model_solve */
static const char *solve_name(Sym *s, void *ctx)
{
    Shared *sh = ctx;
    if (s->kind == SYM_PI)
        return "MG_PI";
    if (s->kind == SYM_T)
        return "t";
    int at = vindex(sh, s);
    return at >= 0 ? arena_printf("mg_v[%d]", at) : walk_id(s, &sh->g->nm);
}

static int emit_rec_shared(Walk *g)
{
    FILE *f = g->f;
    const Model *m = g->m;
    const MRec *r = m->rec;
    int n = m->nimp;
    if (!r->seg || r->n <= 2 * REC_PART || m->nname)
        return 0;
    Shared sh = {.g = g, .r = r};
    sh.ri = rec_idx_new(r);
    sh.segof = xmalloc((size_t)(r->n + 1) * sizeof *sh.segof);
    sh.posof = xmalloc((size_t)(r->n + 1) * sizeof *sh.posof);
    sh.segs = xmalloc((size_t)(r->n + 1) * sizeof *sh.segs);
    for (int k = 0; k < r->n; k++) {
        if (k == 0 || r->seg[k] != r->seg[k - 1])
            sh.segs[sh.nseg++] = (Seg){k, 0, -1, 0, NULL, 0};
        sh.segof[k] = sh.nseg - 1;
        sh.posof[k] = sh.segs[sh.nseg - 1].n++;
    }
    /* the shapes: each segment's text, inputs numbered */
    char **key = xmalloc((size_t)(sh.nseg + 1) * sizeof *key);
    int ncls = 0, *rep = xmalloc((size_t)(sh.nseg + 1) * sizeof *rep);
    size_t kcap = 16;
    while (kcap < 2 * (size_t)sh.nseg + 2)
        kcap *= 2;
    int *kslot = xcalloc(kcap, sizeof *kslot);
    for (int s = 0; s < sh.nseg && !sh.bail; s++) {
        Seg *sg = &sh.segs[s];
        sh.in.n = 0;
        memo_clear(&sh);
        SB kb = {0};
        for (int k = sg->k0; k < sg->k0 + sg->n; k++) {
            sb_fmt(&kb, "t%d", sh.posof[k]);
            sb_put(&kb, r->pivot[k] ? "!=" : "=");
            canon(&sh, r->def[k], s, 1, &kb);
            sb_put(&kb, ";");
        }
        char *t = kb.s ? kb.s : xcalloc(1, 1);
        key[s] = t;
        sg->nin = sh.in.n;
        sg->in = arena_alloc((size_t)(sh.in.n + 1) * sizeof *sg->in);
        memcpy(sg->in, sh.in.v, (size_t)sh.in.n * sizeof *sg->in);
        size_t j = (size_t)hash_bytes(t, strlen(t), 1469598103934665603ull) & (kcap - 1);
        while (kslot[j] && strcmp(key[rep[kslot[j] - 1]], t) != 0)
            j = (j + 1) & (kcap - 1);
        if (!kslot[j]) {
            rep[ncls] = s;
            kslot[j] = ++ncls;
        }
        sg->cls = kslot[j] - 1;
        if (rep[sg->cls] != s) {
            free(key[s]);
            key[s] = NULL;
        }
    }
    free(kslot);
    memo_clear(&sh);
    free(sh.memo);
    sh.memo = NULL;
    sh.mcap = 0;
    for (int c = 0; c < ncls; c++)
        free(key[rep[c]]);
    if (sh.bail || ncls * 3 > sh.nseg) {     /* assigned names, or too few segments alike */
        free(key);
        free(rep);
        free(sh.segs);
        free(sh.segof);
        free(sh.posof);
        free(sh.ri.slot);
        return 0;
    }

    /* what leaves each segment: read by another one or by the unknowns, for any body of the shape */
    char *exported = xcalloc((size_t)r->n + 1, 1);
    for (int s = 0; s < sh.nseg; s++)
        for (int i = 0; i < sh.segs[s].nin; i++) {
            int k = rec_index(&sh.ri, sh.segs[s].in[i]);
            if (k >= 0)
                exported[k] = 1;
        }
    {
        IdSet seen = {0};
        for (int i = 0; i < n; i++)
            rec_reads(&sh.ri, r->x[i], &seen, -1, exported);
        idset_free(&seen);
    }
    int maxn = 0;
    for (int s = 0; s < sh.nseg; s++)
        maxn = sh.segs[s].n > maxn ? sh.segs[s].n : maxn;
    char *cexp = xcalloc((size_t)ncls * (size_t)(maxn + 1), 1);     /* class c exports position p */
    for (int k = 0; k < r->n; k++)
        if (exported[k])
            cexp[(size_t)sh.segs[sh.segof[k]].cls * (size_t)(maxn + 1) + (size_t)sh.posof[k]] = 1;
    /* mg_v: t, the constants, the states, then each segment's exports */
    int nc = 0;
    for (int i = 0; i < m->nconst; i++) {
        int at = walk_const_index(g, m->consts[i].sym);
        nc = at + 1 > nc ? at + 1 : nc;
    }
    sh.vcap = 16;
    while (sh.vcap < 2 * (size_t)(r->n + nc + m->nstate) + 2)
        sh.vcap *= 2;
    sh.vslot = xcalloc(sh.vcap, sizeof *sh.vslot);
    sh.vsym = xcalloc(sh.vcap, sizeof *sh.vsym);
    vput(&sh, sym_t(), 0);
    for (int i = 0; i < m->nconst; i++)
        vput(&sh, m->consts[i].sym, 1 + walk_const_index(g, m->consts[i].sym));
    for (int i = 0; i < m->nstate; i++)
        vput(&sh, m->states[i].sym, 1 + nc + i);
    int nv = 1 + nc + m->nstate;
    for (int s = 0; s < sh.nseg; s++) {
        Seg *sg = &sh.segs[s];
        sg->out0 = nv;
        const char *ce = cexp + (size_t)sg->cls * (size_t)(maxn + 1);
        for (int p = 0; p < sg->n; p++)
            if (ce[p])
                vput(&sh, r->sym[sg->k0 + p], nv++);
    }

    /* one function per shape, printed from its first body's steps */
    int *count = xcalloc((size_t)ncls + 1, sizeof *count);
    for (int s = 0; s < sh.nseg; s++)
        count[sh.segs[s].cls]++;
    sh.local = xmalloc((size_t)(maxn + 1) * sizeof *sh.local);
    for (int c = 0; c < ncls; c++) {
        Seg *sg = &sh.segs[rep[c]];
        sh.cur = sg;
        const char *body = r->segname[sg->k0];
        fprintf(f, "/* the steps of %s", body ? body : "a body");
        int shown = 0;
        for (int s = rep[c] + 1; s < sh.nseg && shown < 6; s++)
            if (sh.segs[s].cls == c) {
                fprintf(f, ", %s", r->segname[sh.segs[s].k0] ? r->segname[sh.segs[s].k0] : "?");
                shown++;
            }
        if (count[c] > shown + 1)
            fprintf(f, ", ... (%d bodies of this shape)", count[c]);
        fprintf(f, "; e%s: what they read (mg_v[in[i]]), out: what others read */\n", sg->nin > 1 ? "0.." : "0");
        fprintf(f, "static int %s_seg%d(const double *mg_v, const int *in, double *out)\n{\n", P, c + 1);
        fprintf(f, "    (void)mg_v;\n    (void)in;\n    (void)out;\n");
        for (int i = 0; i < sg->nin; i++) {
            const char *nm = sg->in[i]->kind == SYM_T ? "t" : walk_id(sg->in[i], &g->nm);
            fprintf(f, "    const double e%d = mg_v[in[%d]];    /* %s */\n", i, i, nm);
        }
        PtrVec taken_ids = {0};     /* the constants' identifiers: no local may take them */
        {
            Uses cu = {.m = m};
            for (int p = 0; p < sg->n; p++)
                uses_scan(&cu, r->def[sg->k0 + p]);
            for (int i = 0; i < m->nconst; i++)
                vec_push(&taken_ids, (void *)walk_id(m->consts[i].sym, &g->nm));
            uses_free(&cu);
        }
        /* locals: the step's name less its body's */
        size_t bl = body ? strlen(body) : 0;
        for (int p = 0; p < sg->n; p++) {
            const char *id = walk_id(r->sym[sg->k0 + p], &g->nm);
            const char *l = id;
            if (bl && strncmp(id, body, bl) == 0 && id[bl])
                l = id[bl] == '_' ? id + bl + 1 : id + bl;
            if (!*l || (*l >= '0' && *l <= '9') || (l[0] == 'e' && l[1] >= '0' && l[1] <= '9') || strncmp(l, "mg_", 3) == 0 ||
                strcmp(l, "in") == 0 || strcmp(l, "out") == 0)
                l = arena_printf("s_%s", l);
            for (int q = 0; q < p + taken_ids.n; q++)
                if (strcmp(q < p ? sh.local[q] : (const char *)taken_ids.v[q - p], l) == 0) {
                    l = arena_printf("%s_", l);
                    q = -1;
                }
            sh.local[p] = l;
        }
        Cse *cs = cse_new(&ex_langs[LANG_C], shared_name, &sh, walk_local, g);
        for (int p = 0; p < sg->n; p++)
            cse_use(cs, r->def[sg->k0 + p]);
        int j = 0;
        const char *ce = cexp + (size_t)c * (size_t)(maxn + 1);
        for (int p = 0; p < sg->n; p++) {
            int k = sg->k0 + p;
            if (r->note[k])
                rec_note(g, r->note[k]);
            const char *text = cse_def(cs, f, "    ", r->def[k], sh.local[p]);
            fprintf(f, "    const double %s = %s;\n", sh.local[p], text);
            if (r->pivot[k])
                fprintf(f, "    if (!(%s > 0)) {\n        mgrt_fail(\"singular mass matrix in ODE equations (%s of a body is not positive)\");\n"
                           "        return -1;\n    }\n", sh.local[p], sh.local[p]);
            if (ce[p])
                fprintf(f, "    out[%d] = %s;\n", j++, sh.local[p]);
        }
        fprintf(f, "    return 0;\n}\n\n");
        cse_free(cs);
    }
    /* each body's table of inputs */
    for (int s = 0; s < sh.nseg; s++) {
        Seg *sg = &sh.segs[s];
        fprintf(f, "static const int %s_in%d[] = {", P, s + 1);
        for (int i = 0; i < sg->nin; i++)
            fprintf(f, "%s%d", i ? ", " : "", vindex(&sh, sg->in[i]));
        fprintf(f, "%s};\n", sg->nin ? "" : "0");
    }
    fputc('\n', f);
    c_fn_begin(g, CG_SOLVE);
    f = g->f;                       /* c_fn_begin's memory stream */
    fprintf(f, "    %sdouble mg_v[%d];    /* t, the constants, the states, then the steps that others read */\n",
            nv > 100000 ? "static " : "", nv);
    fprintf(f, "    mg_v[0] = t;\n    for (int i = 0; i < %d; i++)\n        mg_v[1 + i] = c[i];\n", nc);
    fprintf(f, "    for (int i = 0; i < %d; i++)\n        mg_v[%d + i] = y[i];\n", m->nstate, 1 + nc);
    for (int s = 0; s < sh.nseg; s++)
        fprintf(f, "    if (%s_seg%d(mg_v, %s_in%d, mg_v + %d) < 0)    /* %s */\n        return -1;\n", P, sh.segs[s].cls + 1, P, s + 1,
                sh.segs[s].out0, r->segname[sh.segs[s].k0] ? r->segname[sh.segs[s].k0] : "");
    Cse *cs = cse_new(&ex_langs[LANG_C], solve_name, &sh, walk_local, g);
    for (int i = 0; i < n; i++)
        cse_use(cs, r->x[i]);
    for (int i = 0; i < n; i++)
        walk_assign(g, walk_elem(g, CG_X, i, 0), cse_expr(cs, f, "    ", r->x[i]), m->imp_line, m->imp_x[i]->name);
    fprintf(f, "    return 0;\n}\n\n");
    c_fn_end(g, CG_SOLVE);          /* the memory stream to the file */
    cse_free(cs);
    free(count);
    free(sh.local);
    free(cexp);
    free(exported);
    free(sh.vslot);
    free(sh.vsym);
    free(key);
    free(rep);
    free(sh.segs);
    free(sh.segof);
    free(sh.posof);
    free(sh.ri.slot);
    return 1;
}

static int emit_rec_split(Walk *g)
{
    if (emit_rec_shared(g))
        return 1;
    FILE *f = g->f;
    const Model *m = g->m;
    const MRec *r = m->rec;
    int n = m->nimp, nparts = (r->n + REC_PART - 1) / REC_PART;
    if (r->n <= 2 * REC_PART)
        return 0;
    for (int i = 0; i < m->nname; i++) {
        Uses u = {.m = m};
        for (int k = 0; k < r->n && !uses_has(&u, m->names[i].sym); k++)
            uses_scan(&u, r->def[k]);
        int used = uses_has(&u, m->names[i].sym);
        uses_free(&u);
        if (used)
            return 0;               /* the assigned names stay in one function */
    }
    RecIdx ri = rec_idx_new(r);
    char *exported = xcalloc((size_t)r->n + 1, 1);
    for (int p = 1; p < nparts; p++) {
        IdSet seen = {0};
        for (int k = p * REC_PART; k < r->n && k < (p + 1) * REC_PART; k++)
            rec_reads(&ri, r->def[k], &seen, p, exported);
        idset_free(&seen);
    }
    {
        IdSet seen = {0};
        for (int i = 0; i < n; i++)
            rec_reads(&ri, r->x[i], &seen, -1, exported);
        idset_free(&seen);
    }
    int *at = xmalloc((size_t)(r->n + 1) * sizeof *at), ns = 0;
    for (int k = 0; k < r->n; k++)
        at[k] = exported[k] ? ns++ : -1;

    for (int p = 0; p < nparts; p++) {
        int k0 = p * REC_PART, k1 = k0 + REC_PART < r->n ? k0 + REC_PART : r->n;
        fprintf(f, "/* part %d of %d of model_solve's recursive form (steps %d to %d of %d) */\n", p + 1, nparts, k0 + 1, k1,
                r->n);
        fprintf(f, "static int %s_solve_part%d(double t, const double *y, const double *c, double *mg_s)\n{\n", P, p + 1);
        fprintf(f, "    (void)t;\n    (void)y;\n    (void)c;\n    (void)mg_s;\n");
        Uses pu = {.m = m};
        for (int k = k0; k < k1; k++)
            uses_scan(&pu, r->def[k]);
        walk_declare(g, &pu, 1);
        for (int k = 0; k < k0; k++)
            if (exported[k] && uses_has(&pu, r->sym[k]))
                fprintf(f, "    const double %s = mg_s[%d];\n", walk_id(r->sym[k], &g->nm), at[k]);
        Cse *cs = cse_new(&ex_langs[LANG_C], walk_id, &g->nm, walk_local, g);
        for (int k = k0; k < k1; k++)
            cse_use(cs, r->def[k]);
        for (int k = k0; k < k1; k++) {
            if (r->note[k])
                rec_note(g, r->note[k]);
            const char *id = walk_id(r->sym[k], &g->nm);
            const char *text = cse_def(cs, f, "    ", r->def[k], id);
            walk_decl(g, id, text, NULL);
            if (r->pivot[k])
                c_pivot(g, id);
            if (exported[k])
                fprintf(f, "    mg_s[%d] = %s;\n", at[k], id);
        }
        fprintf(f, "    return 0;\n}\n\n");
        cse_free(cs);
        uses_free(&pu);
    }
    c_fn_begin(g, CG_SOLVE);
    f = g->f;                   /* c_fn_begin's memory stream */
    fprintf(f, "    double mg_s[%d];    /* the steps that later parts and the unknowns read */\n", ns + 1);
    for (int p = 0; p < nparts; p++)
        fprintf(f, "    if (%s_solve_part%d(t, y, c, mg_s) < 0)\n        return -1;\n", P, p + 1);
    Uses ux = {.m = m};
    for (int i = 0; i < n; i++)
        uses_scan(&ux, r->x[i]);
    walk_declare(g, &ux, 1);
    for (int k = 0; k < r->n; k++)
        if (exported[k] && uses_has(&ux, r->sym[k]))
            fprintf(f, "    const double %s = mg_s[%d];\n", walk_id(r->sym[k], &g->nm), at[k]);
    Cse *cs = cse_new(&ex_langs[LANG_C], walk_id, &g->nm, walk_local, g);
    for (int i = 0; i < n; i++)
        cse_use(cs, r->x[i]);
    for (int i = 0; i < n; i++)
        walk_assign(g, walk_elem(g, CG_X, i, 0), cse_expr(cs, f, "    ", r->x[i]), m->imp_line, m->imp_x[i]->name);
    fprintf(f, "    return 0;\n}\n\n");
    c_fn_end(g, CG_SOLVE);      /* the memory stream to the file (walk calls no fn_end after a split) */
    cse_free(cs);
    uses_free(&ux);
    free(at);
    free(exported);
    free(ri.slot);
    return 1;
}

static void c_rec(Walk *w, int n, int phase)
{
    (void)n;
    if (phase == 1)
        fprintf(w->f, "    return 0;\n}\n\n");
}

static void c_pivot(Walk *w, const char *id)
{
    fprintf(w->f, "    if (!(%s > 0)) {\n        mgrt_fail(\"singular mass matrix in ODE equations (%s is not positive)\");\n"
                  "        return -1;\n    }\n", id, id);
}

static const CgEmitter c_emitter = {
    .lang = &ex_langs[LANG_C], .reserved = taken, .pi = "MG_PI", .indent = "    ",
    .array = c_arrays, .open = "[", .close = "]", .base = 0, .flat = 1,
    .local_kw = "const double ", .end = ";", .com_open = "/* ", .com_close = " */",
    .fn_begin = c_fn_begin, .fn_end = c_fn_end, .solve_call = c_solve_call, .solve = c_solve, .store = c_store, .solve_split = emit_solve_split,
    .rec = c_rec, .pivot = c_pivot, .rec_split = emit_rec_split,
    .part = c_part, .max_abs = c_max_abs,
};

/* the Jacobian d dy_i / d y_j of an explicit system, symbolically (for --method bdf) */
static int emit_jac(Walk *g)
{
    const Model *m = g->m;
    int n = m->nstate, nz = g->njac;
    if (!g->jac)
        return 0;
    Uses u = {.m = g->m};
    for (int k = 0; k < nz; k++)
        uses_scan(&u, g->jac[k]);
    c_fn_begin(g, CG_JAC);
    Cse *cs = walk_plan(g, &u, nz, g->jac);
    walk_prologue(g, &u, 1, cs);
    fprintf(g->f, "    for (int i = 0; i < %d; i++)\n        jac[i] = 0.0;\n", n * n);
    for (int k = 0; k < nz; k++) {
        const char *text = cse_expr(cs, g->f, "    ", g->jac[k]);
        walk_assign(g, walk_elem(g, CG_JACM, g->jac_at[k], 0), text, 0, NULL);
    }
    c_fn_end(g, CG_JAC);
    cse_free(cs);
    uses_free(&u);
    return 1;
}

/* The Jacobian of an explicit system, from the script's rates (before hoisting), each
 * entry then hoisted like everything else the functions print. */
/* the C prefix of the embedding API: the program name with other characters as '_' */
static const char *api_prefix(const Model *m)
{
    char *p = arena_strdup(m->name);
    for (char *q = p; *q; q++)
        if (!((*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') || (*q >= '0' && *q <= '9') || *q == '_'))
            *q = '_';
    if (p[0] >= '0' && p[0] <= '9')
        p = arena_printf("m_%s", p);
    return p;
}
void cg_emit_header(FILE *f, const Model *m)
{
    Walk g;
    walk_init(&g, f, m, &c_emitter);
    int np = hoist_count(g.hs);
    walk_free(&g);
    const char *p = api_prefix(m);
    int nc = m->nconst, nd = walk_count_derived(m);
    fprintf(f, "/* %s.h - the C interface of %s.c, generated by mgc from %s (mgc --no-main).\n", m->name, m->name, m->source);
    fprintf(f, " *\n * Link %s.c with libmgrt.a (for mgrt_fail and mgrt_linear_solve; CVODE is not needed).\n", m->name);
    fprintf(f, " * All values are SI.  c[] holds the constants, y[] the states:\n");
    int k = 0;
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < nc; i++)
            if ((m->consts[i].def != NULL) == pass)
                fprintf(f, " *   c[%d] = %s\n", k++, m->consts[i].sym->name);
    if (np)
        fprintf(f, " *   c[%d .. %d] = mg_k1 .. mg_k%d: products and sums of constants (%s_derive computes them)\n",
                nc, nc + np - 1, np, p);
    for (int i = 0; i < m->nstate; i++)
        fprintf(f, " *   y[%d] = %s\n", i, m->states[i].sym->name);
    fprintf(f, " * and the output columns, in the order of the script's Output lists:\n");
    k = 0;
    for (int i = 0; i < m->nlist; i++)
        for (int j = 0; j < m->lists[i].ncol; j++)
            fprintf(f, " *   col[%d] = %s (SI; its table prints %s)\n", k++, m->lists[i].cols[j].header, m->lists[i].cols[j].unit);
    fprintf(f, " */\n#ifndef MGC_%s_H\n#define MGC_%s_H\n\n#include \"mgrt.h\"\n\n", p, p);
    fprintf(f, "enum { %s_NCONST = %d, %s_NSTATE = %d, %s_NCOLS = %d };\n\n", p, nc + np, p, m->nstate, p, walk_count_cols(m));
    fprintf(f, "/* the script's constants and initial values, derived constants and Input values computed;\n"
               " * c has %s_NCONST and y %s_NSTATE elements.  0, or -1 when some value is missing\n"
               " * (NAN in c[] or y[]: set it and call %s_derive) */\n", p, p, p);
    fprintf(f, "int %s_init(double *c, double *y);\n", p);
    fprintf(f, "/* after changing c[0 .. %d]: recompute the derived constants%s and Input values */\n", nc - nd - 1,
            np ? ", the mg_k" : "");
    fprintf(f, "int %s_derive(double *c, double *y);\n", p);
    fprintf(f, "/* dy = f(t, y); 0, or < 0 after mgrt_fail() (a singular matrix) */\n");
    fprintf(f, "int %s_rhs(double t, const double *y, double *dy, const double *c);\n", p);
    fprintf(f, "/* every output column, SI */\n");
    fprintf(f, "int %s_output(double t, const double *y, const double *c, double *col);\n", p);
    fprintf(f, "/* names, units and integration parameters, as mgrt_main uses them */\n");
    fprintf(f, "const mgrt_model *%s_model(void);\n\n#endif\n", p);
}

/* SolveSetInput (language.md 10.7): the function of the walk, for libmgrt's Newton's method,
 * and the places of its unknowns in c and y */
static int emit_setinput(Walk *g, int nset)
{
    if (!walk_setinput(g))
        return 0;
    FILE *f = g->f;
    int n = g->orig->setinput->n;
    fprintf(f, "static const int %s_setinput_slots[] = {", P);
    for (int j = 0; j < n; j++) {
        CgArr arr;
        int k = walk_setinput_slot(g, j, &arr);
        fprintf(f, "%s%d", j ? ", " : "", arr == CG_C ? k : nset + k);
    }
    fprintf(f, "};\nstatic const mgrt_setinput %s_setinput_system = {%d, %s_setinput_slots, %s_setinput};\n\n", P, n, P, P);
    return 1;
}

/* NAME.in (10.4): the unit the script gave each value in, with its factor */
static void emit_record(FILE *f, const Model *m, int nset)
{
    fprintf(f, "/* for NAME.in (--record%s): the units the script gave the values in */\n", m->record ? "; Animate: always" : "");
    fprintf(f, "static const char *const %s_const_units[] = {", P);
    int k = 0;
    for (int i = 0; i < m->nconst; i++)
        if (!m->consts[i].def) {
            fputs(k++ ? ", " : "", f);
            if (m->consts[i].in_unit)
                c_string(f, m->consts[i].in_unit);
            else
                fputs("NULL", f);
        }
    fprintf(f, "%s};\nstatic const double %s_const_factors[] = {", nset ? "" : "NULL", P);
    k = 0;
    for (int i = 0; i < m->nconst; i++)
        if (!m->consts[i].def) {
            fputs(k++ ? ", " : "", f);
            c_double(f, m->consts[i].in_unit ? m->consts[i].in_factor : 1.0);
        }
    fprintf(f, "%s};\nstatic const char *const %s_state_units[] = {", nset ? "" : "1.0", P);
    for (int i = 0; i < m->nstate; i++) {
        fputs(i ? ", " : "", f);
        if (m->states[i].in_unit)
            c_string(f, m->states[i].in_unit);
        else
            fputs("NULL", f);
    }
    fprintf(f, "%s};\nstatic const double %s_state_factors[] = {", m->nstate ? "" : "NULL", P);
    for (int i = 0; i < m->nstate; i++) {
        fputs(i ? ", " : "", f);
        c_double(f, m->states[i].in_unit ? m->states[i].in_factor : 1.0);
    }
    fprintf(f, "%s};\nstatic const char *const %s_param_units[] = {", m->nstate ? "" : "1.0", P);
    for (int i = 0; i < 3; i++) {
        fputs(i ? ", " : "", f);
        if (m->param_unit[i])
            c_string(f, m->param_unit[i]);
        else
            fputs("NULL", f);
    }
    fprintf(f, "};\nstatic const double %s_param_factors[] = {", P);
    for (int i = 0; i < 3; i++) {
        fputs(i ? ", " : "", f);
        c_double(f, m->param_unit[i] ? m->param_factor[i] : 1.0);
    }
    fprintf(f, "};\nstatic const mgrt_record %s_record = {%d, %s_const_units, %s_const_factors, %s_state_units,\n"
               "    %s_state_factors, %s_param_units, %s_param_factors};\n\n", P, m->record, P, P, P, P, P, P);
}

static void scan_model(Uses *all, const Model *m, Hoist *hs)
{
    int np = hs ? hoist_count(hs) : 0;
    for (int i = 0; i < m->nstate; i++)
        uses_scan(all, m->states[i].rate);
    for (int i = 0; i < m->nlist; i++)
        for (int j = 0; j < m->lists[i].ncol; j++)
            uses_scan(all, m->lists[i].cols[j].expr);
    for (int i = 0; i < m->nconst; i++)
        if (m->consts[i].def)
            uses_scan(all, m->consts[i].def);
    for (int i = 0; !m->rec && i < m->nimp * m->nimp; i++)
        uses_scan(all, m->imp_A[i]);
    for (int i = 0; !m->rec && i < m->nimp; i++)
        uses_scan(all, m->imp_b[i]);
    for (int k = 0; m->rec && k < m->rec->n; k++)
        uses_scan(all, m->rec->def[k]);
    for (int i = 0; m->rec && i < m->nimp; i++)
        uses_scan(all, m->rec->x[i]);
    for (int i = 0; i < np; i++)
        uses_scan(all, hoist_value(hs, i));
    for (int i = 0; m->setinput && i < m->setinput->n; i++)
        uses_scan(all, m->setinput->eqs[i]);
}

static void emit_head(FILE *f, const char *name, const char *source, int nrun, const Model *const *runs, int sign)
{
    fprintf(f, "/* %s.c - generated by mgc from %s; do not edit: change %s and run mgc again.\n", name, source, source);
    for (int r = 0; r < nrun; r++) {
        const Model *m = runs[r];
        if (nrun > 1)
            fprintf(f, " *\n * Run %d, %s (state vector y[i], SI units):\n", r + 1, m->name);
        else
            fprintf(f, " *\n * State vector (y[i], SI units):\n");
        for (int i = 0; i < m->nstate; i++)
            fprintf(f, " *   y[%d] = %s\n", i, m->states[i].sym->name);
    }
    fprintf(f, " */\n#include <math.h>\n#include <stddef.h>\n\n#include \"mgrt.h\"\n\n#define MG_PI 3.14159265358979323846\n\n");
    if (sign)
        fprintf(f, "static double mg_sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }\n\n");
}

/* Does the program need mg_sign?  Hoisting (hoist.h) only moves subexpressions between the
 * functions, so the model as eval gave it tells. */
static int uses_sign(const Model *orig)
{
    Uses all = {.m = orig};
    scan_model(&all, orig, NULL);
    int sign = all.sign;
    uses_free(&all);
    return sign;
}

/* One model's functions and tables, ending with its mgrt_model S. */
static void emit_run(FILE *f, const Model *orig, int split_nodes, int *nset_out)
{
    Walk g;
    walk_init(&g, f, orig, &c_emitter);
    g.split_nodes = split_nodes;
    CFns fns = {0};
    g.ctx = &fns;
    const Model *m = g.m;
    int np = hoist_count(g.hs);

    /* constants: settable ones first, then those defined by expressions */
    int nset = 0, nderived = 0;
    for (int i = 0; i < m->nconst; i++)
        nset += m->consts[i].def == NULL;
    nderived = m->nconst - nset;
    fprintf(f, "/* constants (SI units): the script's values, which --set may replace */\n");
    fprintf(f, "static const mgrt_var %s_consts[] = {\n", P);
    for (int i = 0; i < m->nconst; i++) {
        const MConst *c = &m->consts[i];
        if (c->def)
            continue;
        fprintf(f, "    {");
        c_string(f, c->sym->name);
        fprintf(f, ", ");
        if (c->dim)
            c_string(f, c->dim);
        else
            fputs("NULL", f);
        fprintf(f, ", ");
        c_double(f, c->has_value ? c->value : NAN);
        fprintf(f, "},    /* %s:%d */\n", m->source, c->line);
    }
    if (!nset)
        fprintf(f, "    {NULL, NULL, 0.0}\n");
    fprintf(f, "};\n\n");
    int nsigned = 0;
    for (int i = 0; i < m->nconst; i++)
        nsigned += m->consts[i].def == NULL && m->consts[i].sign;
    if (nsigned) {
        fprintf(f, "/* Constant b+ (1: not negative), k- (-1: not positive): --set refuses the wrong sign */\n");
        fprintf(f, "static const signed char %s_const_signs[] = {", P);
        for (int i = 0, k = 0; i < m->nconst; i++)
            if (!m->consts[i].def)
                fprintf(f, "%s%d", k++ ? ", " : "", m->consts[i].sign == '+' ? 1 : m->consts[i].sign == '-' ? -1 : 0);
        fprintf(f, "};\n\n");
    }

    fprintf(f, "/* initial values of the states (SI units) */\n");
    fprintf(f, "static const mgrt_var %s_states[] = {\n", P);
    for (int i = 0; i < m->nstate; i++) {
        const MState *s = &m->states[i];
        fprintf(f, "    {");
        c_string(f, s->sym->name);
        fprintf(f, ", ");
        if (s->dim)
            c_string(f, s->dim);
        else
            fputs("NULL", f);
        fprintf(f, ", ");
        c_double(f, s->has_value ? s->value : NAN);
        fprintf(f, "},\n");
    }
    if (!m->nstate)
        fprintf(f, "    {NULL, NULL, 0.0}\n");
    fprintf(f, "};\n\n");

    emit_record(f, orig, nset);
    walk_derive(&g);
    int has_initial = walk_initial(&g);
    int has_setinput = emit_setinput(&g, nset);
    walk_solve(&g);
    walk_rhs(&g);
    int has_jac = emit_jac(&g);
    walk_output(&g);

    /* the output lists */
    int k = 0;
    for (int i = 0; i < m->nlist; i++) {
        const MList *l = &m->lists[i];
        fprintf(f, "static const char *const %slist%d_names[] = {", LP, i + 1);
        for (int j = 0; j < l->ncol; j++) {
            fputs(j ? ", " : "", f);
            c_string(f, l->cols[j].header);
        }
        fprintf(f, "};\nstatic const char *const %slist%d_units[] = {", LP, i + 1);
        for (int j = 0; j < l->ncol; j++) {
            fputs(j ? ", " : "", f);
            c_string(f, l->cols[j].unit);
        }
        fprintf(f, "};\nstatic const double %slist%d_factors[] = {", LP, i + 1);
        for (int j = 0; j < l->ncol; j++) {
            fputs(j ? ", " : "", f);
            c_double(f, l->cols[j].factor);
        }
        fprintf(f, "};\n");
    }
    fprintf(f, "static const mgrt_list %s_lists[] = {\n", P);
    for (int i = 0; i < m->nlist; i++) {
        fprintf(f, "    {%d, %d, %d, %slist%d_names, %slist%d_units, %slist%d_factors},\n", m->lists[i].ncol, k,
                m->lists[i].plot, LP, i + 1, LP, i + 1, LP, i + 1);
        k += m->lists[i].ncol;
    }
    fprintf(f, "};\n\n");

    fprintf(f, "static const mgrt_model %s = {\n", S);
    fprintf(f, "    .name = ");
    c_string(f, m->name);
    fprintf(f, ",\n    .source = ");
    c_string(f, m->source);
    fprintf(f, ",\n    .nconst = %d,\n    .consts = %s_consts,\n", nset, P);
    if (nsigned)
        fprintf(f, "    .const_signs = %s_const_signs,\n", P);
    fprintf(f, "    .nderived = %d,\n    .derive = %s,\n", nderived + np, nderived + np ? fname("derive") : "NULL");
    fprintf(f, "    .nstate = %d,\n    .states = %s_states,\n", m->nstate, P);
    fprintf(f, "    .rhs = %s_rhs,\n    .jac = %s,\n", P, has_jac ? fname("jac") : "NULL");
    fprintf(f, "    .ncols = %d,\n    .output = %s_output,\n", k, P);
    fprintf(f, "    .nlist = %d,\n    .lists = %s_lists,\n", m->nlist, P);
    fprintf(f, "    .tInitial = ");
    c_double(f, m->tInitial);
    fprintf(f, ",\n    .tFinal = ");
    c_double(f, m->has_tFinal ? m->tFinal : NAN);
    fprintf(f, ",\n    .tStep = ");
    c_double(f, m->tStep);
    fprintf(f, ",\n    .absError = ");
    c_double(f, m->absError);
    fprintf(f, ",\n    .relError = ");
    c_double(f, m->relError);
    fprintf(f, ",\n    .initial = %s", has_initial ? fname("initial") : "NULL");
    if (has_setinput)
        fprintf(f, ",\n    .setinput = &%s_setinput_system", P);
    fprintf(f, ",\n    .record = &%s_record", P);
    fprintf(f, ",\n};\n\n");
    *nset_out = nset;
    walk_free(&g);
}

void cg_emit(FILE *f, const Model *orig, int no_main, int split_nodes)
{
    const Model *m = orig;
    int nset;
    emit_head(f, m->name, m->source, 1, &orig, uses_sign(orig));
    emit_run(f, orig, split_nodes, &nset);
    if (!no_main) {
        fprintf(f, "int main(int argc, char **argv)\n{\n    return mgrt_main(argc, argv, &model);\n}\n");
    } else {
        const char *p = api_prefix(m);
        fprintf(f, "/* the embedding API of %s.h */\n#include \"%s.h\"\n\n", m->name, m->name);
        fprintf(f, "int %s_derive(double *c, double *y)\n{\n", p);
        fprintf(f, "    if (model.derive && model.derive(c) < 0)\n        return -1;\n");
        fprintf(f, "    if (model.initial && model.initial(c, y) < 0)\n        return -1;\n");
        fprintf(f, "    /* again: expression constants may use the Input values just computed */\n");
        fprintf(f, "    if (model.initial && model.derive && model.derive(c) < 0)\n        return -1;\n");
        fprintf(f, "    for (int i = 0; i < %d; i++)\n        if (c[i] != c[i])\n            return -1;\n", nset);
        fprintf(f, "    for (int i = 0; i < %d; i++)\n        if (y[i] != y[i])\n            return -1;\n    return 0;\n}\n\n", m->nstate);
        fprintf(f, "int %s_init(double *c, double *y)\n{\n", p);
        fprintf(f, "    for (int i = 0; i < %d; i++)\n        c[i] = model_consts[i].value;\n", nset);
        fprintf(f, "    for (int i = 0; i < %d; i++)\n        y[i] = model_states[i].value;\n", m->nstate);
        fprintf(f, "    return %s_derive(c, y);\n}\n\n", p);
        fprintf(f, "int %s_rhs(double t, const double *y, double *dy, const double *c)\n{\n    return model_rhs(t, y, dy, c);\n}\n\n", p);
        fprintf(f, "int %s_output(double t, const double *y, const double *c, double *col)\n{\n    return model_output(t, y, c, col);\n}\n\n", p);
        fprintf(f, "const mgrt_model *%s_model(void)\n{\n    return &model;\n}\n", p);
    }
}

/* A program of several runs (10.3): each model with its own prefix run1, run2, ..., and the
 * table of runs that mgrt_main_runs performs in order. */
void cg_emit_runs(FILE *f, const ModelRuns *p, int split_nodes)
{
    int sign = 0, nset;
    for (int r = 0; r < p->nrun; r++)
        sign |= uses_sign(p->runs[r]);
    emit_head(f, p->name, p->source, p->nrun, (const Model *const *)p->runs, sign);
    for (int r = 0; r < p->nrun; r++) {
        const Model *m = p->runs[r];
        /* the names of this run's definitions, as they stood at its ODE statement */
        Ex **saved = xcalloc((size_t)m->nname + 1, sizeof *saved);
        for (int i = 0; i < m->nname; i++) {
            saved[i] = m->names[i].sym->def;
            m->names[i].sym->def = m->names[i].def;
        }
        ex_defs_changed();
        char *pfx = arena_printf("run%d", r + 1);
        P = pfx;
        LP = arena_printf("%s_", pfx);
        S = arena_printf("%s_model", pfx);
        fprintf(f, "/* {==== run %d: ODE() %s (%s:%d) ==== */\n\n", r + 1, m->name, m->source, m->ode_line);
        emit_run(f, m, split_nodes, &nset);
        fprintf(f, "/* }==== */\n\n");
        for (int i = 0; i < m->nname; i++)
            m->names[i].sym->def = saved[i];
        ex_defs_changed();
        free(saved);
    }
    P = S = "model";
    LP = "";
    fprintf(f, "static const mgrt_model *const runs[] = {");
    for (int r = 0; r < p->nrun; r++)
        fprintf(f, "%s&run%d_model", r ? ", " : "", r + 1);
    fprintf(f, "};\n\nint main(int argc, char **argv)\n{\n    return mgrt_main_runs(argc, argv, ");
    c_string(f, p->name);
    fprintf(f, ", %d, runs);\n}\n", p->nrun);
}
