/* runtime/mgrt.c - mgrt_main: the steps of one run of a generated program, in order.
 *
 * Options (mgrt_opts.c), --help, the check for missing values and bad integration
 * parameters, the derived constants, the output files (mgrt_out.c), the integration
 * (mgrt_cvode.c) and the plots. Also mgrt_fail() and the failure report of 10.5.
 * mgrt_main returns its exit status and leaves no state behind.
 */
#include "mgrt_int.h"
#include "lm.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* mgrt_fail() and its state are in mgrt_fail.c, so that embedded models need no CVODE. */

static void *xcalloc(size_t n, size_t size);

void mgrt_errorf(const mgrt_run *r, const char *fmt, ...)
{
    va_list ap;
    fflush(stdout);
    fprintf(stderr, "%s: error: ", r->name);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

/* The two lines of 10.5: `NAME: error at t = ...: reason` and `NAME: state: x = ..., ...`. */
void mgrt_report_failure(mgrt_run *r, double t, const double *y, const char *reason)
{
    const mgrt_model *m = r->model;
    mgrt_out_flush(r);          /* every row before the failure is in its file first */
    fflush(stdout);
    fprintf(stderr, "%s: error at t = %E: %s\n", r->name, t, reason);
    fprintf(stderr, "%s: state:", r->name);
    for (int i = 0; i < m->nstate; i++)
        fprintf(stderr, "%s %s = %E", i ? "," : "", m->states[i].name, y[i]);
    fputc('\n', stderr);
}

/* {==== stopping on a signal ==== */
volatile sig_atomic_t mgrt_stop_signal;

static const int stop_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGXCPU};
#define NSTOP ((int)(sizeof stop_signals / sizeof stop_signals[0]))

static void on_stop_signal(int sig)
{
    if (mgrt_stop_signal) {     /* a second one: die of it now */
        signal(sig, SIG_DFL);
        raise(sig);
        return;
    }
    mgrt_stop_signal = sig;
}

const char *mgrt_stop_reason(void)
{
    switch (mgrt_stop_signal) {
    case SIGINT: return "stopped by SIGINT (interrupt)";
    case SIGTERM: return "stopped by SIGTERM";
    case SIGHUP: return "stopped by SIGHUP";
    case SIGXCPU: return "stopped by SIGXCPU (CPU time limit)";
    default: return "stopped by a signal";
    }
}

/* While the files are open a stop signal ends the run at the next right-hand side or
 * print time, as a failure: the rows so far are written, the two lines of 10.5 say where
 * it stopped, and the process then dies of the signal as it would have.
 * SIGPIPE is ignored meanwhile: a closed standard output (`./orbit | head -3`) only ends
 * the screen rows (10.5, mgrt_screen_check), the run goes on and writes its files. */
static void catch_stop_signals(struct sigaction *old, struct sigaction *old_pipe)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    mgrt_stop_signal = 0;
    for (int i = 0; i < NSTOP; i++) {
        sigaction(stop_signals[i], NULL, &old[i]);
        if (old[i].sa_handler != SIG_IGN)       /* nohup and friends keep theirs */
            sigaction(stop_signals[i], &sa, NULL);
    }
    sa.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &sa, old_pipe);
}

static void restore_stop_signals(const struct sigaction *old, const struct sigaction *old_pipe)
{
    for (int i = 0; i < NSTOP; i++)
        sigaction(stop_signals[i], &old[i], NULL);
    sigaction(SIGPIPE, old_pipe, NULL);
    int sig = mgrt_stop_signal;
    mgrt_stop_signal = 0;
    if (sig) {
        fflush(NULL);
        signal(sig, SIG_DFL);
        raise(sig);
    }
}
/* }==== */

/* {==== --help ==== */
static int name_width(const mgrt_var *v, int n, int w)
{
    for (int i = 0; i < n; i++) {
        int len = (int)strlen(v[i].name);
        if (len > w) w = len;
    }
    return w;
}

static void help_value(int w, const char *name, double value, const char *dim)
{
    if (isnan(value))
        printf("  %-*s  no value: give it with --set %s=VALUE", w, name, name);
    else
        printf("  %-*s = %.15g", w, name, value);
    if (dim == NULL)
        printf("  (unknown unit)\n");
    else if (strcmp(dim, "noUnits") == 0)
        printf("  (noUnits)\n");
    else
        printf("  %s\n", dim);
}

static void print_help(const mgrt_run *r)
{
    const mgrt_model *m = r->model;
    int w = name_width(m->consts, m->nconst, 8);
    w = name_width(m->states, m->nstate, w);

    printf("usage: %s [options]\n", r->name);
    printf("Integrates the equations of motion of %s with CVODE and writes %s.1",
           m->source ? m->source : r->name, r->name);
    for (int k = 1; k < m->nlist; k++)
        printf(", %s.%d", r->name, k + 1);
    printf(".\n\noptions:\n");
    printf("  -q, --quiet              print nothing on standard output\n");
    printf("  --no-plot                do not run gnuplot on the plot scripts NAME.k.plt\n");
    printf("  --set NAME=VALUE [unit]  give a constant, an initial value (x, x') or an integration\n");
    printf("                           parameter a value (SI without a unit); may be repeated\n");
    printf("  --out DIR                write every file into DIR, created if missing\n");
    printf("  --csv                    also write NAME.k.csv for each output list\n");
    printf("  --method adams|bdf       CVODE's method: adams (default, non-stiff) or bdf (stiff)\n");
    printf("  --stats                  print CVODE's counters on standard error at the end\n");
    printf("  --flush                  write each row to the files at once (default: every 0.1 s,\n"
           "                           and always before a failure is reported)\n");
    printf("  --svg                    plots are NAME.k.svg instead of NAME.k.png\n");
    printf("  --max-rows N             the most rows a run may write to each file (default %.0f)\n",
           MGRT_MAX_ROWS);
    printf("  --help                   print this summary and exit\n");

    printf("\nconstants (SI):\n");
    if (m->nconst == 0)
        printf("  (none)\n");
    for (int i = 0; i < m->nconst; i++)
        help_value(w, m->consts[i].name, r->c[i], m->consts[i].dim);
    printf("\ninitial values (SI):\n");
    if (m->nstate == 0)
        printf("  (none)\n");
    for (int i = 0; i < m->nstate; i++)
        help_value(w, m->states[i].name, r->y0[i], m->states[i].dim);

    printf("\nintegration parameters (SI):\n");
    help_value(w, "tInitial", r->tInitial, "s");
    help_value(w, "tFinal", r->tFinal, "s");
    if (isnan(r->tStep))
        printf("  %-*s = (tFinal - tInitial)/100  s\n", w, "tStep");
    else
        help_value(w, "tStep", r->tStep, "s");
    help_value(w, "absError", r->absError, "noUnits");
    help_value(w, "relError", r->relError, "noUnits");
}
/* }==== */

/* `NAME: error: no value for k (unknown unit), phi' (1/s); give each with --set ...`.
 * Returns 1 when something is missing. */
static int report_missing(const mgrt_run *r)
{
    const mgrt_model *m = r->model;
    int count = 0;
    for (int pass = 0; pass < 2; pass++) {
        int printed = 0;
        for (int i = 0; i < m->nconst + m->nstate + 1; i++) {
            const char *name, *dim;
            double v;
            if (i < m->nconst) {
                name = m->consts[i].name; dim = m->consts[i].dim; v = r->c[i];
            } else if (i < m->nconst + m->nstate) {
                const mgrt_var *s = &m->states[i - m->nconst];
                name = s->name; dim = s->dim; v = r->y0[i - m->nconst];
            } else {
                name = "tFinal"; dim = "s"; v = r->tFinal;
            }
            if (!isnan(v))
                continue;
            if (pass == 0) {
                count++;
                continue;
            }
            fprintf(stderr, "%s%s (%s)", printed++ ? ", " : "", name, dim ? dim : "unknown unit");
        }
        if (count == 0)
            return 0;
        if (pass == 0) {
            fflush(stdout);
            fprintf(stderr, "%s: error: no value for ", r->name);
        }
    }
    fprintf(stderr, "; give each with --set NAME=VALUE [unit]\n");
    return 1;
}

/* Defaults of 10.1 for what the model left NAN, then its requirements. 0 or 2. */
static int check_parameters(mgrt_run *r)
{
    if (isnan(r->tInitial)) r->tInitial = 0.0;
    if (isnan(r->absError)) r->absError = 1.0E-8;
    if (isnan(r->relError)) r->relError = 1.0E-8;
    if (!(r->tFinal > r->tInitial)) {
        mgrt_errorf(r, "tFinal (%g s) must be greater than tInitial (%g s)", r->tFinal, r->tInitial);
        return 2;
    }
    if (isnan(r->tStep))
        r->tStep = (r->tFinal - r->tInitial) / 100.0;
    if (!(r->tStep > 0)) {
        mgrt_errorf(r, "tStep (%g s) must be greater than 0", r->tStep);
        return 2;
    }
    /* 10.5: a run never fills the disk by accident. The rows of the print times of 10.4:
     * tInitial, every t_i = tInitial + i*tStep below tFinal - 1E-7*tStep, and tFinal. */
    double rows = ceil((r->tFinal - r->tInitial) / r->tStep - 1E-7) + 1;
    if (!(rows <= r->max_rows)) {
        mgrt_errorf(r, "tFinal and tStep give %E rows; the limit is %.0f (raise it with --max-rows N)",
                    rows, r->max_rows);
        return 2;
    }
    if (!(r->absError > 0)) {
        mgrt_errorf(r, "absError (%g) must be greater than 0", r->absError);
        return 2;
    }
    if (!(r->relError >= 0)) {
        mgrt_errorf(r, "relError (%g) must not be negative", r->relError);
        return 2;
    }
    return 0;
}

/* Input values computed at start (EvaluateToNumber). 0, or 1 after reporting. */
static int initial_values(mgrt_run *r)
{
    const mgrt_model *m = r->model;
    if (m->initial == NULL)
        return 0;
    mgrt_reset_fail();
    int rc = m->initial(r->c, r->y0);
    if (rc >= 0)
        return 0;
    mgrt_report_failure(r, r->tInitial, r->y0,
                        mgrt_fail_pending() ? mgrt_fail_text() : "the Input values could not be computed");
    return 1;
}

/* c[nconst ..] from the settable constants: 0, or 1 after reporting the failure. */
static int derive_only(mgrt_run *r)
{
    const mgrt_model *m = r->model;
    if (m->derive == NULL)
        return 0;
    mgrt_reset_fail();
    if (m->derive(r->c) >= 0)
        return 0;
    mgrt_report_failure(r, r->tInitial, r->y0,
                        mgrt_fail_pending() ? mgrt_fail_text() : "the derived constants could not be computed");
    return 1;
}

/* {==== SolveSetInput (language.md 10.7) ==== */
static double *set_slot(mgrt_run *r, int slot)
{
    return slot < r->model->nconst ? &r->c[slot] : &r->y0[slot - r->model->nconst];
}

static const char *slot_name(const mgrt_run *r, int slot)
{
    const mgrt_model *m = r->model;
    return slot < m->nconst ? m->consts[slot].name : m->states[slot - m->nconst].name;
}

/* The equations at x, for numeric/lm.c: the unknowns written into c and y0, the derived
 * constants computed again (the unknowns may be constants), then the model's function. */
typedef struct SetInputEval {
    mgrt_run *r;
    const mgrt_setinput *si;
} SetInputEval;

static int set_input_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    const SetInputEval *e = ctx;
    for (int j = 0; j < e->si->n; j++)
        *set_slot(e->r, e->si->slots[j]) = x[j];
    mgrt_reset_fail();
    if (e->r->model->derive && e->r->model->derive(e->r->c) < 0)
        return -1;
    return e->si->eval(e->r->c, e->r->y0, f, J, mag);
}

/* The damped least-squares solve of 10.7 (numeric/lm.h), from the values after --set and the
 * Inputs.  0, or 1 after the error (nothing has been written). */
static int solve_set_input(mgrt_run *r)
{
    const mgrt_setinput *si = r->model->setinput;
    if (si == NULL || si->n == 0)
        return 0;
    int n = si->n, rc = 1, solve = 0;
    double *x = xcalloc((size_t)(2 * n), sizeof *x), *given = x + n;
    /* an ended solve (10.7): its unknowns start where the last run that solved it started,
     * and the re-set ones (and --set's) keep the value given */
    unsigned char *keep = xcalloc((size_t)n, 1);
    for (int j = 0; j < n; j++) {
        given[j] = x[j] = *set_slot(r, si->slots[j]);
        const mgrt_model *m = r->model;
        int replay = m->setinput_guess && !isnan(m->setinput_guess[j]);
        if (replay && !r->was_set[si->slots[j]])
            x[j] = m->setinput_guess[j];
        keep[j] = (m->setinput_keep && m->setinput_keep[j]) || (replay && r->was_set[si->slots[j]]);
        solve |= !keep[j];
    }
    if (!solve) {
        free(keep);
        free(x);
        return 0;
    }
    SetInputEval e = {r, si};
    MgnumLmResult res;
    int status = mgnum_lm_solve(n, n, x, set_input_eval, &e, &res);
    for (int j = 0; j < n; j++)
        *set_slot(r, si->slots[j]) = keep[j] && status == MGNUM_LM_CONVERGED ? given[j] : x[j];
    switch (status) {
    case MGNUM_LM_CONVERGED:
        rc = derive_only(r);
        break;
    case MGNUM_LM_EVAL_FAILED:
        mgrt_errorf(r, "SolveSetInput: %s", mgrt_fail_pending() ? mgrt_fail_text() : "the equations could not be evaluated");
        break;
    case MGNUM_LM_NO_MEMORY:
        mgrt_errorf(r, "SolveSetInput: out of memory");
        break;
    default:
        fflush(stdout);
        fprintf(stderr, "%s: error: SolveSetInput did not converge: residual %.1E after %d iteration%s (",
                r->name, res.residual, res.iterations, res.iterations == 1 ? "" : "s");
        for (int j = 0; j < n; j++)
            fprintf(stderr, "%s%s = %g", j ? ", " : "", slot_name(r, si->slots[j]), x[j]);
        fprintf(stderr, ")%s\n", status == MGNUM_LM_ZERO_JACOBIAN ? "; the Jacobian is zero there" : "");
        break;
    }
    free(keep);
    free(x);
    return rc;
}
/* }==== */

/* The values a run starts from: derived constants, SolveSetInput, the Input values computed
 * at start, and the derived constants again (expression constants may use those).
 * 0, or 1 after reporting the failure. */
static int start_values(mgrt_run *r)
{
    if (derive_only(r) != 0 || solve_set_input(r) != 0)
        return 1;
    if (r->model->initial == NULL)
        return 0;
    if (initial_values(r) != 0)
        return 1;
    return derive_only(r);
}

static void *xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size);
    if (p == NULL) {
        fprintf(stderr, "mgrt: out of memory\n");
        abort();
    }
    return p;
}

static void run_init(mgrt_run *r, const mgrt_model *m)
{
    memset(r, 0, sizeof *r);
    r->model = m;
    r->name = m->name ? m->name : "mgrt";
    r->method = MGRT_ADAMS;
    r->max_rows = MGRT_MAX_ROWS;
    r->c = xcalloc((size_t)(m->nconst + m->nderived), sizeof *r->c);
    r->y0 = xcalloc((size_t)m->nstate, sizeof *r->y0);
    r->was_set = xcalloc((size_t)(m->nconst + m->nstate), 1);
    r->fail_y = xcalloc((size_t)m->nstate, sizeof *r->fail_y);
    r->cols = xcalloc((size_t)m->ncols, sizeof *r->cols);
    r->tab = xcalloc((size_t)m->nlist, sizeof *r->tab);
    r->csvf = xcalloc((size_t)m->nlist, sizeof *r->csvf);
    r->bufs = xcalloc((size_t)(2 * m->nlist), sizeof *r->bufs);
    r->tabpath = xcalloc((size_t)m->nlist, sizeof *r->tabpath);
    for (int i = 0; i < m->nconst; i++)
        r->c[i] = m->consts[i].value;
    for (int i = m->nconst; i < m->nconst + m->nderived; i++)
        r->c[i] = NAN;
    for (int i = 0; i < m->nstate; i++)
        r->y0[i] = m->states[i].value;
    r->tInitial = m->tInitial;
    r->tFinal = m->tFinal;
    r->tStep = m->tStep;
    r->absError = m->absError;
    r->relError = m->relError;
}

static void run_free(mgrt_run *r)
{
    for (int k = 0; k < r->model->nlist; k++)
        free(r->tabpath[k]);
    free(r->tabpath);
    free(r->tab);
    for (int k = 0; k < 2 * r->model->nlist; k++)
        free(r->bufs[k]);
    free(r->bufs);
    free(r->csvf);
    free(r->cols);
    free(r->fail_y);
    free(r->y0);
    free(r->was_set);
    free(r->c);
}

/* Integrate one run and write its files: 0, 1 (failure reported) or 2 (I/O error). */
static int perform(mgrt_run *r)
{
    int rc = start_values(r);
    if (rc == 0) {
        struct sigaction old[NSTOP], old_pipe;
        catch_stop_signals(old, &old_pipe);
        rc = mgrt_out_open(r);
        if (rc == 0 && (r->record || (r->model->record && r->model->record->always)))
            rc = mgrt_out_record(r);
        if (rc != 0) {
            mgrt_out_discard(r);    /* a file could not be created: nothing is written */
        } else {
            rc = mgrt_integrate(r);
            int crc = mgrt_out_close(r);
            if (rc == 0)
                rc = crc;
        }
        fflush(stdout);
        mgrt_screen_check(r);   /* the last screen rows, while SIGPIPE is still ignored */
        restore_stop_signals(old, &old_pipe);
        if (rc == 0)
            mgrt_out_plots(r);
    }
    fflush(stdout);
    return rc;
}

int mgrt_main(int argc, char **argv, const mgrt_model *model)
{
    mgrt_run r;
    int rc;

    mgrt_reset_fail();
    run_init(&r, model);
    rc = mgrt_opts_parse(&r, argc, argv);
    if (rc == 0 && r.help) {
        print_help(&r);
        fflush(stdout);
        run_free(&r);
        return 0;
    }
    if (rc == 0 && r.only_run && strcmp(r.only_run, r.name) != 0) {
        mgrt_errorf(&r, "--run: there is no run '%s'; the program performs '%s'", r.only_run, r.name);
        rc = 2;
    }
    if (rc == 0 && report_missing(&r))
        rc = 2;
    if (rc == 0)
        rc = check_parameters(&r);
    if (rc == 0)
        rc = mgrt_out_check(&r);
    if (rc == 0)
        rc = perform(&r);
    run_free(&r);
    mgrt_reset_fail();
    return rc;
}

/* A program of several ODE statements (language.md 10.3): every run in order, or the one of
 * --run NAME.  The options apply to every run; a --set must name something of at least one run.
 * Missing values and the parameters of every run are checked before any run writes a file. */
int mgrt_main_runs(int argc, char **argv, const char *program, int nrun, const mgrt_model *const *runs)
{
    mgrt_run *r = xcalloc((size_t)nrun, sizeof *r);
    int rc = 0, only = -1;

    mgrt_reset_fail();
    for (int i = 0; i < nrun; i++) {
        run_init(&r[i], runs[i]);
        r[i].lenient = 1;
        r[i].set_unknown = xcalloc((size_t)argc, 1);
    }
    for (int i = 0; i < nrun && rc == 0; i++) {
        r[i].name = program;        /* a bad option is the program's */
        rc = mgrt_opts_parse(&r[i], argc, argv);
        r[i].name = runs[i]->name ? runs[i]->name : program;
    }
    mgrt_run prog = r[0];
    prog.name = program;            /* messages about the whole program */
    for (int a = 1; a < argc && rc == 0; a++) {
        int all = 1;
        for (int i = 0; i < nrun; i++)
            all &= r[i].set_unknown[a];
        if (all) {
            char buf[256];
            const char *text = strncmp(argv[a], "--set=", 6) == 0 ? argv[a] + 6 : argv[a];
            mgrt_errorf(&prog, "--set: '%s' is not a constant, a state or an integration parameter of %s",
                        mgrt_set_name(text, buf, sizeof buf), program);
            rc = 2;
        }
    }
    if (rc == 0 && r[0].help) {
        printf("%s performs %d runs, one for each ODE statement of %s, in this order:\n", program, nrun,
               runs[0]->source ? runs[0]->source : program);
        for (int i = 0; i < nrun; i++)
            printf("  %s\n", runs[i]->name);
        printf("(--run NAME performs one of them; every other option applies to every run)\n\n");
        for (int i = 0; i < nrun; i++) {
            if (i)
                printf("\n");
            print_help(&r[i]);
        }
        fflush(stdout);
        goto done;
    }
    if (rc == 0 && r[0].only_run) {
        for (int i = 0; i < nrun; i++)
            if (strcmp(r[0].only_run, runs[i]->name) == 0)
                only = i;
        if (only < 0) {
            fflush(stdout);
            fprintf(stderr, "%s: error: --run: there is no run '%s'; the runs are ", program, r[0].only_run);
            for (int i = 0; i < nrun; i++)
                fprintf(stderr, "%s%s", i ? ", " : "", runs[i]->name);
            fputc('\n', stderr);
            rc = 2;
        }
    }
    for (int i = 0; i < nrun && rc == 0; i++)
        if (only < 0 || only == i) {
            if (report_missing(&r[i]))
                rc = 2;
            else
                rc = check_parameters(&r[i]);
            if (rc == 0)
                rc = mgrt_out_check(&r[i]);     /* every run's files, before any run writes */
        }
    for (int i = 0; i < nrun && rc == 0; i++)
        if (only < 0 || only == i)
            rc = perform(&r[i]);
done:
    for (int i = 0; i < nrun; i++) {
        free(r[i].set_unknown);
        run_free(&r[i]);
    }
    free(r);
    mgrt_reset_fail();
    return rc;
}
