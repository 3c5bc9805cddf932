/* main.c - mgc: parse, evaluate (mechanics, equations), emit C, build.
 *
 *   mgc [--echo] [--units=error|warn|off] [--no-build] [-o NAME] FILE
 *
 * Each stage consumes only the previous one's data: parser/ gives a Program,
 * eval/ a Model, codegen/ the C text; then the system C compiler links it with
 * libmgrt and CVODE. */
#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ast.h"
#include "codegen.h"
#include "eval.h"

#define MGC_VERSION "0.1.0"

static void usage(FILE *f)
{
    fprintf(f, "usage: mgc [--echo] [--check] [--units=error|warn|off] [--no-build] [--no-main] [--split=N]\n"
          "           [--eom=auto|dense|recursive] [-o NAME] FILE\n"
          "  Reads a MotionGenesis script FILE (.mg or .txt), writes NAME.c for its ODE\n"
          "  statement and builds ./NAME with CVODE (ODE() NAME.m and NAME.py: the\n"
          "  MATLAB/Octave and Python programs instead, which mgc does not run).\n"
          "  --echo          print the transcript of the script's responses\n"
          "  --units=MODE    dimension mismatches are errors (default), warnings, or not checked\n"
          "  --no-build      write NAME.c only\n"
          "  --no-main       write NAME.c without main() and NAME.h, its C interface, to embed\n"
          "                  the model in another program (implies --no-build)\n"
          "  --split=N       assemble the coefficient matrix of ODE(eqs, unknowns) in several C\n"
          "                  functions when its expressions exceed N distinct nodes (default 3000;\n"
          "                  0: one function), which keeps large models quick to compile\n"
          "  --eom=FORM      the equations of motion of ODE(Kane, ...) and ODE(Lag, ...) of a tree:\n"
          "                  recursive (the articulated-body algorithm, O(n) per evaluation),\n"
          "                  dense (the mass matrix, factored at each evaluation), or auto\n"
          "                  (default: recursive above %d speeds, where it is the faster)\n"
          "  --check         derive the motion of every Solve and ODE(eqs, unknowns) again (Kane,\n"
          "                  Gibbs-Appell, Lagrange) and print the largest relative difference; no files\n"
          "  -o NAME         name of the program (instead of the ODE statement's or the file's);\n"
          "                  -o NAME.m writes the MATLAB/Octave program, -o NAME.py the Python one\n"
          "  --commands      list the statements, commands and functions mgc knows: name, kind,\n"
          "                  tag, receivers, count and kinds of the arguments, usage (tab-separated)\n"
          "  --help, --version\n", EOM_AUTO_MIN_SPEEDS);
}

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

static int write_file(const Model *m, const char *ext, int no_main, int split, const ModelRuns *runs)
{
    char *path = arena_printf("%s.%s", runs ? runs->name : m->name, ext);
    char *tmp = arena_printf("%s.tmp%ld", path, (long)getpid());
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
    if (fclose(f) != 0 || rename(tmp, path) != 0) {
        fprintf(stderr, "mgc: error: cannot write '%s': %s\n", path, strerror(errno));
        unlink(tmp);
        return 2;
    }
    return 0;
}

static int mgc_main(int argc, char **argv)
{
    EvalOptions opt = {0};
    int no_build = 0, check_only = 0, no_main = 0, split = CG_SPLIT_DEFAULT;
    const char *file = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--echo") == 0)
            opt.echo = 1;
        else if (strcmp(a, "--check") == 0) {
            opt.check = 1;
            no_build = 1;
            check_only = 1;
        }
        else if (strcmp(a, "--no-build") == 0)
            no_build = 1;
        else if (strncmp(a, "--eom=", 6) == 0) {
            if (strcmp(a + 6, "auto") == 0)
                opt.eom = EOM_AUTO;
            else if (strcmp(a + 6, "dense") == 0)
                opt.eom = EOM_DENSE;
            else if (strcmp(a + 6, "recursive") == 0)
                opt.eom = EOM_RECURSIVE;
            else {
                fprintf(stderr, "mgc: error: --eom takes auto, dense or recursive, not '%s'\n", a + 6);
                return 2;
            }
        }
        else if (strcmp(a, "--no-main") == 0) {
            no_main = 1;
            no_build = 1;
        }
        else if (strncmp(a, "--split=", 8) == 0) {
            char *end;
            long v = strtol(a + 8, &end, 10);
            if (end == a + 8 || *end || v < 0 || v > 1000000000) {
                fprintf(stderr, "mgc: error: --split needs a number of nodes (0 or more), not '%s'\n", a + 8);
                return 2;
            }
            split = (int)v;
        }
        else if (strcmp(a, "--units=error") == 0)
            opt.units = UNITS_ERROR;
        else if (strcmp(a, "--units=warn") == 0)
            opt.units = UNITS_WARN;
        else if (strcmp(a, "--units=off") == 0)
            opt.units = UNITS_OFF;
        else if (strcmp(a, "-o") == 0 && i + 1 < argc)
            opt.out_name = argv[++i];
        else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--commands") == 0) {
            ev_list_commands(stdout);
            return 0;
        } else if (strcmp(a, "--version") == 0) {
            printf("mgc %s\n", MGC_VERSION);
            return 0;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "mgc: error: unknown option '%s'; see mgc --help\n", a);
            return 2;
        } else if (file) {
            fprintf(stderr, "mgc: error: more than one input file ('%s' and '%s')\n", file, a);
            return 2;
        } else
            file = a;
    }
    if (!file) {
        usage(stderr);
        return 2;
    }
    if (opt.out_name) {
        for (const char *p = opt.out_name; *p; p++)
            if (*p == '/' ) {
                fprintf(stderr, "mgc: error: -o takes a program name, not a path\n");
                return 2;
            }
    }
    size_t n = strlen(file);
    if (n > 3 && strcmp(file + n - 3, ".al") == 0) {
        fprintf(stderr, "%s: error: the Autolev dialect is not supported by this version of mgc\n", file);
        return 1;
    }
    size_t len;
    char *text = read_file(file, &len);
    if (!text) {
        fprintf(stderr, "mgc: error: cannot read '%s': %s\n", file, strerror(errno));
        return 2;
    }
    const char *slash = strrchr(file, '/');
    char *base = arena_strdup(slash ? slash + 1 : file);
    char *dot = strrchr(base, '.');
    if (dot && dot != base)
        *dot = 0;
    opt.path = file;
    opt.base = base;

    diag_init(file, text, len);
    Program *prog = parse_file(file, text, len);
    EvalResult r = eval_program(prog, &opt);
    int status = 0;
    if (r.errors)
        status = 1;
    else if (r.runs && !check_only) {
        /* several ODE statements (language.md 10.3): one program named after the file */
        const ModelRuns *p = r.runs;
        if (no_main) {
            fprintf(stderr, "mgc: error: %s: a script with several ODE statements (or a NAME with a directory) "
                            "builds one C program; --no-main is not supported for it\n", file);
            status = 2;
        }
        if (!status)
            status = write_file(NULL, cg_ext[p->target], 0, split, p);
        if (!status && !no_build && !p->c_only && p->target == LANG_C) {
            status = build(p->name);
            if (status)
                unlink(arena_printf("%s.c", p->name));
        }
    } else if (r.model && !check_only) {
        status = write_file(r.model, cg_ext[r.model->target], no_main, split, NULL);
        if (!status && no_main)
            status = write_file(r.model, "h", 1, split, NULL);
        if (!status && !no_build && !r.model->c_only && r.model->target == LANG_C) {
            status = build(r.model->name);
            if (status)                     /* no .c file and no program after an error */
                unlink(arena_printf("%s.c", r.model->name));
        }
    }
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
