/* main.c - mgc: parse, evaluate (mechanics, equations), emit C, build.
 *
 *   mgc [OPTIONS] FILE        (mgc --help: the options, from the table opts[] below)
 *
 * Each stage consumes only the previous one's data: parser/ gives a Program,
 * eval/ a Model, codegen/ the C text; then the system C compiler links it with
 * libmgrt and CVODE. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ast.h"
#include "codegen.h"
#include "dialect.h"
#include "eval.h"

#define MGC_VERSION "0.1.0"

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = xmalloc(cap);
    for (;;) {
        if (n + 2 >= cap)
            buf = xrealloc(buf, cap *= 2);
        size_t k = fread(buf + n, 1, cap - n - 2, f);
        if (k == 0)
            break;
        n += k;
    }
    int err = ferror(f);
    fclose(f);
    if (err) {
        free(buf);
        return NULL;
    }
    if (n == 0 || buf[n - 1] != '\n')
        buf[n++] = '\n';                    /* the last line need not end with a line break */
    buf[n] = 0;
    *len = n;
    arena_track(buf);
    return buf;
}

/* the directory of this executable, to find libmgrt and mgrt.h */
static char *self_dir(void)
{
    char buf[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0)
        return arena_strdup(".");
    buf[n] = 0;
    char *slash = strrchr(buf, '/');
    if (slash)
        *slash = 0;
    return arena_strdup(buf);
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

/* Run argv; returns its exit status (or -1). */
static int run(char **argv)
{
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        execvp(argv[0], argv);
        fprintf(stderr, "mgc: cannot run '%s': %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    int st;
    if (waitpid(pid, &st, 0) < 0)
        return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int build(const char *name)
{
    char *dir = self_dir();
    char *inc = NULL, *lib = NULL;
    if (exists(arena_printf("%s/build/libmgrt.a", dir)) && exists(arena_printf("%s/runtime/mgrt.h", dir))) {
        inc = arena_printf("-I%s/runtime", dir);             /* a source tree */
        lib = arena_printf("%s/build/libmgrt.a", dir);
    } else if (exists(arena_printf("%s/../lib/libmgrt.a", dir))) {
        inc = arena_printf("-I%s/../include", dir);          /* installed: PREFIX/bin/mgc */
        lib = arena_printf("%s/../lib/libmgrt.a", dir);
    } else {
        fprintf(stderr, "mgc: error: cannot find libmgrt.a (looked in %s/build and %s/../lib)\n", dir, dir);
        return 2;
    }
    const char *cc = getenv("CC");
    if (!cc || !*cc)
        cc = "cc";
    char *tmp = arena_printf("%s.tmp%ld", name, (long)getpid());
    char *src = arena_printf("%s.c", name);
    char *argv[] = {(char *)cc, "-O2", "-std=c11", "-D_DEFAULT_SOURCE", inc, "-o", tmp, src, lib,
                    "-lsundials_cvode", "-lsundials_nvecserial", "-lm", NULL};
    int st = run(argv);
    if (st != 0) {
        unlink(tmp);
        fprintf(stderr, "mgc: error: the C compiler failed on %s (exit status %d)\n", src, st);
        return 2;
    }
    if (rename(tmp, name) != 0) {
        fprintf(stderr, "mgc: error: cannot write '%s': %s\n", name, strerror(errno));
        unlink(tmp);
        return 2;
    }
    return 0;
}

/* ---- the memory budget (language.md 0.12; base.h) ---- */

static const char *partial;         /* the file being written, removed when the budget stops mgc */

/* bytes as MB, or as GB from 1 GB on, rounded up */
static const char *size_text(size_t bytes)
{
    double mb = (double)bytes / 1048576.0;
    if (mb >= 1024) {
        double gb = ceil(mb / 1024 * 10) / 10;
        return gb == floor(gb) ? arena_printf("%.0f GB", gb) : arena_printf("%.1f GB", gb);
    }
    return arena_printf("%.0f MB", ceil(mb));
}

/* The budget is passed (or malloc refused): the statement being evaluated, or the model or the
 * file being written, fails at its line; what was written of a file goes, and mgc stops (the
 * arena is never given back, so what follows would fail too). */
static void over_budget(size_t need, int system)
{
    const char *what;
    Loc loc = diag_current(&what);
    if (!what)
        what = "the statement";
    size_t b = mem_budget();
    if (need <= b)
        need = b + 1;               /* more than the budget, less the margin of base.c */
    diag_mute(0);
    diag_hold(0);
    diag_release(INT_MAX);
    if (system)
        diag_error(loc, "out of memory: %s would need more than %s, more than the system gives (the budget is %s)",
                   what, size_text(need), size_text(b));
    else
        diag_error(loc, "expression too large: %s would need more than %s (the budget is %s)", what, size_text(need),
                   size_text(b));
    diag_flush_deferred();
    eval_flush_transcript();
    if (partial)
        unlink(partial);
    fflush(stdout);
    exit(1);
}

static int write_file(const Model *m, const char *ext, int no_main, int split, const ModelRuns *runs)
{
    char *path = arena_printf("%s.%s", runs ? runs->name : m->name, ext);
    char *tmp = arena_printf("%s.tmp%ld", path, (long)getpid());
    diag_set_what(arena_printf("'%s'", path));
    partial = tmp;
    FILE *f = fopen(tmp, "w");
    if (!f) {
        fprintf(stderr, "mgc: error: cannot write '%s': %s\n", path, strerror(errno));
        return 2;
    }
    if (runs)
        cg_emit_runs_fns[runs->target](f, runs, split);
    else if (ext[0] == 'h')
        cg_emit_header(f, m);
    else
        cg_emitters[m->target](f, m, no_main, split);
    int bad = fclose(f) != 0 || rename(tmp, path) != 0;
    partial = NULL;
    if (bad) {
        fprintf(stderr, "mgc: error: cannot write '%s': %s\n", path, strerror(errno));
        unlink(tmp);
        return 2;
    }
    return 0;
}

/* ---- the command line: one table of the options, which parses them and prints the usage ---- */

/* what the options set */
typedef struct Cli {
    EvalOptions opt;
    int no_build, check_only, no_main, split;
    int dialect;                /* 0: by content; --dialect=motiongenesis 1, autolev 2 */
    const char *file;
} Cli;

/* what an option's handler returns */
enum { OPT_OK, OPT_EXIT,                /* go on; stop with status 0 (--help, --version) */
       OPT_FAIL,                        /* stop with status 2 (it printed why) */
       OPT_UNKNOWN };                   /* not a value it takes: an unknown option */

typedef struct Opt {
    /* as typed: "--echo"; ending in '=', the value follows ("--eom=auto"); "-o": the next
     * argument is the value */
    const char *name;
    int next;                           /* takes the next argument */
    int syn;                            /* its place in the synopsis (1, 2, ...); 0: not there */
    const char *syn_text;               /* as the synopsis writes it */
    const char *label;                  /* its column in the list; NULL: not listed */
    const char *help;                   /* the list's text: lines separated by \n, %d: number */
    int number;
    int (*set)(Cli *c, const char *value);
} Opt;

static int set_echo(Cli *c, const char *v) { (void)v; c->opt.echo = 1; return OPT_OK; }
static int set_no_build(Cli *c, const char *v) { (void)v; c->no_build = 1; return OPT_OK; }
static int set_out(Cli *c, const char *v) { c->opt.out_name = v; return OPT_OK; }

static int set_check(Cli *c, const char *v)
{
    (void)v;
    c->opt.check = 1;
    c->no_build = 1;
    c->check_only = 1;
    return OPT_OK;
}

static int set_no_main(Cli *c, const char *v)
{
    (void)v;
    c->no_main = 1;
    c->no_build = 1;
    return OPT_OK;
}

/* v's place among the n words, or -1 */
static int word_of(const char *v, const char *const *words, int n)
{
    for (int k = 0; k < n; k++)
        if (strcmp(v, words[k]) == 0)
            return k;
    return -1;
}

static int set_units(Cli *c, const char *v)
{
    static const char *const modes[] = {[UNITS_ERROR] = "error", [UNITS_WARN] = "warn", [UNITS_OFF] = "off"};
    int k = word_of(v, modes, (int)(sizeof modes / sizeof *modes));
    if (k < 0)
        return OPT_UNKNOWN;
    c->opt.units = (UnitsMode)k;
    c->opt.units_given = 1;
    return OPT_OK;
}

static int set_dialect(Cli *c, const char *v)
{
    static const char *const dialects[] = {"motiongenesis", "autolev"};
    int k = word_of(v, dialects, 2);
    if (k < 0)
        return OPT_UNKNOWN;
    c->dialect = k + 1;
    return OPT_OK;
}

static int set_eom(Cli *c, const char *v)
{
    static const char *const forms[] = {[EOM_AUTO] = "auto", [EOM_DENSE] = "dense", [EOM_RECURSIVE] = "recursive"};
    c->opt.eom = word_of(v, forms, (int)(sizeof forms / sizeof *forms));
    if (c->opt.eom >= 0)
        return OPT_OK;
    fprintf(stderr, "mgc: error: --eom takes auto, dense or recursive, not '%s'\n", v);
    return OPT_FAIL;
}

static int set_split(Cli *c, const char *v)
{
    char *end;
    long n = strtol(v, &end, 10);
    if (end == v || *end || n < 0 || n > 1000000000) {
        fprintf(stderr, "mgc: error: --split needs a number of nodes (0 or more), not '%s'\n", v);
        return OPT_FAIL;
    }
    c->split = (int)n;
    return OPT_OK;
}

static void usage(FILE *f);

static int show_help(Cli *c, const char *v) { (void)c; (void)v; usage(stdout); return OPT_EXIT; }
static int show_commands(Cli *c, const char *v) { (void)c; (void)v; ev_list_commands(stdout); return OPT_EXIT; }
static int show_version(Cli *c, const char *v) { (void)c; (void)v; printf("mgc %s\n", MGC_VERSION); return OPT_EXIT; }

static const Opt opts[] = {
    {"--echo", 0, 1, "[--echo]", "--echo", "print the transcript of the script's responses", 0, set_echo},
    {"--units=", 0, 3, "[--units=error|warn|off]", "--units=MODE",
     "dimension mismatches are errors (default), warnings, or not checked", 0, set_units},
    {"--no-build", 0, 4, "[--no-build]", "--no-build", "write NAME.c only", 0, set_no_build},
    {"--no-main", 0, 5, "[--no-main]", "--no-main",
     "write NAME.c without main() and NAME.h, its C interface, to embed\n"
     "the model in another program (implies --no-build)", 0, set_no_main},
    {"--split=", 0, 6, "[--split=N]", "--split=N",
     "assemble the coefficient matrix of ODE(eqs, unknowns) in several C\n"
     "functions when its expressions exceed N distinct nodes (default 3000;\n"
     "0: one function), which keeps large models quick to compile", 0, set_split},
    {"--eom=", 0, 7, "[--eom=auto|dense|recursive]", "--eom=FORM",
     "the equations of motion of ODE(Kane, ...) and ODE(Lag, ...) of a tree:\n"
     "recursive (the articulated-body algorithm, O(n) per evaluation),\n"
     "dense (the mass matrix, factored at each evaluation), or auto\n"
     "(default: recursive above %d speeds, where it is the faster)", EOM_AUTO_MIN_SPEEDS, set_eom},
    {"--dialect=", 0, 9, "[--dialect=motiongenesis|autolev]", "--dialect=D",
     "the dialect of FILE; by default the first statement that only one of\n"
     "MotionGenesis and Autolev 4.1 has decides, whatever FILE's extension", 0, set_dialect},
    {"--check", 0, 2, "[--check]", "--check",
     "derive the motion of every Solve and ODE(eqs, unknowns) again (Kane,\n"
     "Gibbs-Appell, Lagrange) and print the largest relative difference; no files", 0, set_check},
    {"-o", 1, 8, "[-o NAME]", "-o NAME",
     "name of the program (instead of the ODE statement's or the file's);\n"
     "-o NAME.m writes the MATLAB/Octave program, -o NAME.py the Python one", 0, set_out},
    {"--commands", 0, 0, NULL, "--commands",
     "list the statements, commands and functions mgc knows: name, kind,\n"
     "tag, receivers, count and kinds of the arguments, usage (tab-separated)", 0, show_commands},
    {"--help", 0, 0, NULL, "--help, --version", NULL, 0, show_help},
    {"-h", 0, 0, NULL, NULL, NULL, 0, show_help},
    {"--version", 0, 0, NULL, NULL, NULL, 0, show_version},
};
enum { NOPTS = sizeof opts / sizeof *opts, SYN_WIDTH = 100, SYN_INDENT = 10, HELP_COL = 18 };

static void usage(FILE *f)
{
    /* the synopsis: the options in their synopsis places, wrapped before SYN_WIDTH columns */
    int col = fprintf(f, "usage: mgc");
    for (int k = 1; k <= NOPTS; k++)
        for (int i = 0; i < NOPTS; i++)
            if (opts[i].syn == k) {
                if (col + 1 + (int)strlen(opts[i].syn_text) > SYN_WIDTH) {
                    fprintf(f, "\n%*s", SYN_INDENT, "");
                    col = SYN_INDENT;
                }
                col += fprintf(f, " %s", opts[i].syn_text);
            }
    fprintf(f, " FILE\n"
               "  Reads a MotionGenesis script FILE (.mg or .txt), writes NAME.c for its ODE\n"
               "  statement and builds ./NAME with CVODE (ODE() NAME.m and NAME.py: the\n"
               "  MATLAB/Octave and Python programs instead, which mgc does not run).\n");
    /* the list: each label, then its text from column HELP_COL */
    for (int i = 0; i < NOPTS; i++) {
        const Opt *o = &opts[i];
        if (!o->label)
            continue;
        if (!o->help) {
            fprintf(f, "  %s\n", o->label);
            continue;
        }
        fprintf(f, "  %-*s", HELP_COL - 2, o->label);
        for (const char *p = o->help; *p; p++)
            if (*p == '\n')
                fprintf(f, "\n%*s", HELP_COL, "");
            else if (p[0] == '%' && p[1] == 'd')
                fprintf(f, "%d", o->number), p++;
            else
                fputc(*p, f);
        fputc('\n', f);
    }
}

/* argv into c; OPT_OK, or how mgc stops (OPT_EXIT: status 0, OPT_FAIL: status 2) */
static int parse_args(Cli *c, int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int rc = OPT_UNKNOWN;
        for (int k = 0; k < NOPTS && rc == OPT_UNKNOWN; k++) {
            const Opt *o = &opts[k];
            size_t n = strlen(o->name);
            if (o->name[n - 1] == '=' ? strncmp(a, o->name, n) == 0 : strcmp(a, o->name) == 0) {
                if (o->next && i + 1 >= argc)
                    break;                  /* -o without its NAME */
                rc = o->set(c, o->next ? argv[++i] : a + (o->name[n - 1] == '=' ? n : strlen(a)));
                break;
            }
        }
        if (rc == OPT_EXIT || rc == OPT_FAIL)
            return rc;
        if (rc == OPT_OK)
            continue;
        if (a[0] == '-' && a[1]) {
            fprintf(stderr, "mgc: error: unknown option '%s'; see mgc --help\n", a);
            return OPT_FAIL;
        }
        if (c->file) {
            fprintf(stderr, "mgc: error: more than one input file ('%s' and '%s')\n", c->file, a);
            return OPT_FAIL;
        }
        c->file = a;
    }
    return OPT_OK;
}

/* the program of one run: NAME.c (and NAME.h for --no-main) built into ./NAME, or NAME.m, NAME.py */
static int write_model(const Cli *c, const Model *m)
{
    int status = write_file(m, cg_ext[m->target], c->no_main, c->split, NULL);
    if (!status && c->no_main)
        status = write_file(m, "h", 1, c->split, NULL);
    if (!status && !c->no_build && !m->c_only && m->target == LANG_C) {
        status = build(m->name);
        if (status)                     /* no .c file and no program after an error */
            unlink(arena_printf("%s.c", m->name));
    }
    return status;
}

/* the script c->file: parse, evaluate, write the program and build it; the exit status */
static int compile(Cli *c)
{
    const char *file = c->file;
    EvalOptions *opt = &c->opt;
    size_t len;
    char *text = read_file(file, &len);
    if (!text) {
        fprintf(stderr, "mgc: error: cannot read '%s': %s\n", file, strerror(errno));
        return 2;
    }
    /* the dialect by content, not by the extension (language.md 12) */
    Loc at = {1, 1, 0, 0};
    if (c->dialect == 2 || (c->dialect == 0 && dialect_autolev(text, len, &at))) {
        diag_init(file, text, len);
        diag_error(at, "the Autolev dialect is not supported by this version of mgc");
        return 1;
    }
    const char *slash = strrchr(file, '/');
    char *base = arena_strdup(slash ? slash + 1 : file);
    char *dot = strrchr(base, '.');
    if (dot && dot != base)
        *dot = 0;
    opt->path = file;
    opt->base = base;

    diag_init(file, text, len);
    diag_set_current(loc_none, "reading the script");
    Program *prog = parse_file(file, text, len);
    EvalResult r = eval_program(prog, opt);
    int status = 0;
    if (r.errors)
        status = 1;
    else if (r.runs && !c->check_only) {
        /* several ODE statements (language.md 10.3): one program named after the file */
        const ModelRuns *p = r.runs;
        if (c->no_main) {
            fprintf(stderr, "mgc: error: %s: a script with several ODE statements (or a NAME with a directory) "
                            "builds one C program; --no-main is not supported for it\n", file);
            status = 2;
        }
        if (!status)
            status = write_file(NULL, cg_ext[p->target], 0, c->split, p);
        if (!status && !c->no_build && !p->c_only && p->target == LANG_C) {
            status = build(p->name);
            if (status)
                unlink(arena_printf("%s.c", p->name));
        }
    } else if (r.model && !c->check_only) {
        status = write_model(c, r.model);
    }
    /* `ODE() bmi` then `ODE() bmi.m`: the same run written beside the program (10.3) */
    for (int i = 0; i < r.ntwins && !status && !c->check_only; i++)
        status = write_model(c, r.twins[i]);
    return status;
}

static int mgc_main(int argc, char **argv)
{
    Cli c = {.split = CG_SPLIT_DEFAULT};
    int rc = parse_args(&c, argc, argv);
    if (rc != OPT_OK)
        return rc == OPT_EXIT ? 0 : 2;
    if (!c.file) {
        usage(stderr);
        return 2;
    }
    const char *lim = getenv("MGC_MEMORY_LIMIT");
    if (!mem_budget_init(lim, over_budget)) {
        fprintf(stderr, "mgc: error: MGC_MEMORY_LIMIT must be a number of MB, 1 or more, not '%s'\n", lim);
        return 2;
    }
    if (c.opt.out_name && strchr(c.opt.out_name, '/')) {
        fprintf(stderr, "mgc: error: -o takes a program name, not a path\n");
        return 2;
    }
    int status = compile(&c);
    ex_subst_defs_free();
    arena_free_all();
    return status;
}

/* mgc runs on a thread with a large stack: the parser, eval, sym and codegen recurse over
 * expressions, and language.md 0.12's 10000 levels of nesting take about 10 MB of stack
 * in eval alone (40 MB under ASan), more than the usual 8 MB. The pages are only
 * committed when used. Without the thread (it cannot be created), mgc runs on its own. */
enum { MGC_STACK = 512 << 20 };

typedef struct MainArgs { int argc; char **argv; int status; } MainArgs;

static void *main_thread(void *p)
{
    MainArgs *m = p;
    m->status = mgc_main(m->argc, m->argv);
    return NULL;
}

int main(int argc, char **argv)
{
    MainArgs m = {argc, argv, 0};
    pthread_attr_t attr;
    pthread_t th;
    if (pthread_attr_init(&attr) == 0) {
        int ok = pthread_attr_setstacksize(&attr, MGC_STACK) == 0 &&
                 pthread_create(&th, &attr, main_thread, &m) == 0;
        pthread_attr_destroy(&attr);
        if (ok && pthread_join(th, NULL) == 0)
            return m.status;
    }
    return mgc_main(argc, argv);
}
