/* tests/gen/mggen.c - writes MotionGenesis scripts for testing mgc (issue 26), the way Csmith
 * and YARPGen write C programs to test C compilers.
 *
 *   mggen -c COMMANDS [-k KINDS] [-g GRAMMAR] [-s SEED] [-i FIRST] [-n COUNT]
 *         [-m valid|break|mix] [-o DIR]
 *
 * COMMANDS is the output of `mgc --commands` (name, method or function, receivers, argument
 * count, and, where the table gives them, the arguments' kinds and the tag); KINDS
 * (tests/gen/kinds.txt) gives what the table does not say yet: it is read in read_table() only,
 * the one place that knows both formats.  GRAMMAR is parser/grammar.y's productions as
 * tests/gen/grammar.awk writes them: the break mode derives random statements from them.
 *
 * Script I of seed S is a function of (S, I) alone: `mggen -s S -i I -n 1` writes it again.
 * It is DIR/gS_I.mg, whose first line says how it was made:
 *   % mggen seed=S index=I mode=valid units=1
 *   % mggen seed=S index=I mode=break units=1 break=wrong-kind line=23
 *
 * A script is a small valid model (a Newtonian frame, rigid bodies, particles, frames, points,
 * constants with units, variables), then statements that use it (assignments of every type,
 * every command and function of the table with arguments of the kinds it takes, Echo, long
 * argument lists, matrices up to 100 x 100, ranges up to 10000 names, expressions nested up to
 * 10000 levels), then its equations of motion (Kane's, Lagrange's, or written out), Input,
 * Output and ODE.  The valid mode keeps the model valid, dimensions included, so that most
 * scripts compile and their programs run; the break mode breaks one thing at one line (a
 * wrong kind or count of arguments, a name, a statement from the grammar, a limit passed, a
 * line deleted, moved or cut, ...), and says which in its first line.
 */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

/* {==== utilities ==== */
static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) {
        fputs("mggen: out of memory\n", stderr);
        exit(2);
    }
    return p;
}

static void *xrealloc(void *p, size_t n)
{
    p = realloc(p, n ? n : 1);
    if (!p) {
        fputs("mggen: out of memory\n", stderr);
        exit(2);
    }
    return p;
}

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    return memcpy(xmalloc(n), s, n);
}

/* grow *v (of *cap elements of size sz) to hold n */
static void grow(void **v, int *cap, int n, size_t sz)
{
    if (n <= *cap)
        return;
    int c = *cap ? *cap : 16;
    while (c < n)
        c *= 2;
    *v = xrealloc(*v, (size_t)c * sz);
    *cap = c;
}
#define PUSH(v, n, cap, x) (grow((void **)&(v), &(cap), (n) + 1, sizeof *(v)), (v)[(n)++] = (x))

typedef struct Buf { char *s; size_t n, cap; } Buf;

static void bputn(Buf *b, const char *s, size_t n)
{
    if (b->n + n + 1 > b->cap) {
        size_t c = b->cap ? b->cap : 64;
        while (c < b->n + n + 1)
            c *= 2;
        b->s = xrealloc(b->s, c);
        b->cap = c;
    }
    memcpy(b->s + b->n, s, n);
    b->n += n;
    b->s[b->n] = 0;
}
static void bputs(Buf *b, const char *s) { bputn(b, s, strlen(s)); }
static void bputc(Buf *b, char c) { bputn(b, &c, 1); }
/* the text that FMT and AP make, in new memory */
static char *vsprintf_new(const char *fmt, va_list ap)
{
    va_list aq;
    va_copy(aq, ap);
    int n = vsnprintf(NULL, 0, fmt, aq);
    va_end(aq);
    char *t = xmalloc((size_t)n + 1);
    vsnprintf(t, (size_t)n + 1, fmt, ap);
    return t;
}
static void bprintf(Buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void bprintf(Buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *t = vsprintf_new(fmt, ap);
    va_end(ap);
    bputs(b, t);
    free(t);
}
/* the text, and an empty buffer */
static char *btake(Buf *b)
{
    char *s = b->s ? b->s : xstrdup("");
    b->s = NULL;
    b->n = b->cap = 0;
    return s;
}
static char *sprintf_new(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static char *sprintf_new(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *t = vsprintf_new(fmt, ap);
    va_end(ap);
    return t;
}
/* }==== */

/* {==== random numbers: xoshiro256**, seeded by splitmix64 of (seed, index) ==== */
static uint64_t rs[4];

static uint64_t splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static void rseed(uint64_t seed, uint64_t index)
{
    uint64_t x = seed * 0x100000001B3ull ^ (index + 0x632BE59BD9B4E019ull);
    for (int i = 0; i < 4; i++)
        rs[i] = splitmix(&x);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
static uint64_t rnext(void)
{
    uint64_t r = rotl(rs[1] * 5, 7) * 9, t = rs[1] << 17;
    rs[2] ^= rs[0];
    rs[3] ^= rs[1];
    rs[1] ^= rs[2];
    rs[0] ^= rs[3];
    rs[2] ^= t;
    rs[3] = rotl(rs[3], 45);
    return r;
}
static int rnd(int n) { return n <= 1 ? 0 : (int)(rnext() % (uint64_t)n); }
static int rin(int lo, int hi) { return lo + rnd(hi - lo + 1); }
static int chance(int pct) { return rnd(100) < pct; }
/* a count with a heavy tail, 1 .. max: mostly a few, sometimes many, now and then max */
static int rsize(int max)
{
    int r = rnd(100), n;
    if (r < 60)
        n = rin(1, 4);
    else if (r < 85)
        n = rin(5, 20);
    else if (r < 95)
        n = rin(21, 100);
    else if (r < 98)
        n = rin(101, max > 101 ? max : 101);
    else
        n = max;
    return n > max ? max : n < 1 ? 1 : n;
}
/* one of n weights: the index */
static int pick_weighted(const int *w, int n)
{
    int total = 0;
    for (int i = 0; i < n; i++)
        total += w[i];
    int r = rnd(total);
    for (int i = 0; i < n; i++) {
        if (r < w[i])
            return i;
        r -= w[i];
    }
    return n - 1;
}
/* }==== */

/* {==== the command table: `mgc --commands` and tests/gen/kinds.txt ==== */
enum Kd {
    KD_SCALAR, KD_ANGLE, KD_VECTOR, KD_DYADIC, KD_MATRIX, KD_SQUARE, KD_ARRAY, KD_EXPR, KD_VALUE,
    KD_FRAME, KD_BODY, KD_POINT, KD_PARTICLE, KD_OBJECT, KD_MASSOBJ,
    KD_VAR, KD_SPEED, KD_COORD, KD_UNKNOWN, KD_NAME,
    KD_NAMEVALUE, KD_RANGE, KD_UNIT, KD_WORD, KD_SEQUENCE, KD_INTEGER, KD_EQS, KD_MASS, KD_INERTIA, KD_FILE,
    KD_N
};
/* the words of docs/commands.md ("ARGS"), then the generator's own finer ones */
static const struct { const char *word; int kd; } kd_words[] = {
    {"scalar", KD_SCALAR}, {"vector", KD_VECTOR}, {"dyadic", KD_DYADIC}, {"matrix", KD_MATRIX}, {"array", KD_ARRAY},
    {"frame", KD_FRAME}, {"body", KD_BODY}, {"particle", KD_PARTICLE}, {"point", KD_POINT}, {"object", KD_OBJECT},
    {"equations", KD_EQS}, {"variable", KD_VAR}, {"speed", KD_SPEED}, {"name", KD_NAME}, {"sequence", KD_SEQUENCE},
    {"word", KD_WORD}, {"range", KD_RANGE}, {"file", KD_FILE}, {"any", KD_EXPR},
    {"angle", KD_ANGLE}, {"square", KD_SQUARE}, {"expr", KD_EXPR}, {"value", KD_VALUE}, {"massobject", KD_MASSOBJ},
    {"coord", KD_COORD}, {"unknown", KD_UNKNOWN}, {"namevalue", KD_NAMEVALUE}, {"unit", KD_UNIT},
    {"integer", KD_INTEGER}, {"eqs", KD_EQS}, {"mass", KD_MASS}, {"inertia", KD_INERTIA}};

/* The kind a word of an ARGS column names (an unknown word: any expression). */
static int kd_of_word(const char *w)
{
    for (size_t k = 0; k < sizeof kd_words / sizeof kd_words[0]; k++)
        if (strcasecmp(w, kd_words[k].word) == 0)
            return kd_words[k].kd;
    return KD_EXPR;
}

enum Form { F_METHOD, F_FUNC, F_STMT, F_KEYWORD };
enum Tag { T_CORE, T_LATER, T_IGNORED, T_SETTING, T_PENDING };
enum Recv { RV_FRAME = 1, RV_BODY = 2, RV_POINT = 4, RV_PARTICLE = 8, RV_SYSTEM = 16 };

/* An argument of ARGS (docs/commands.md): alternatives K|K, each maybe `name=K`, `K+unit` or
 * `K...`; the whole maybe optional, [K]. */
typedef struct Alt { int kd, nv, unit, rep; } Alt;
typedef struct Arg { int nalt, opt; Alt alt[8]; } Arg;
typedef struct Cmd {
    char *name;
    int form, tag;
    unsigned recv;
    int lo, hi;                 /* hi INT_MAX: n; lo -1: any */
    int nargs;                  /* the items of ARGS */
    Arg *args;
    int has_args;               /* ARGS was given */
    int from_table;             /* a row of `mgc --commands` */
} Cmd;

static Cmd *cmds;
static int ncmd, capcmd;

static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    size_t n = strlen(s);
    while (n && isspace((unsigned char)s[n - 1]))
        s[--n] = 0;
    return s;
}

/* ARGS: "frame, vector|point, [frame]", "scalar+unit|name=scalar+unit", "-" */
static void parse_args(Cmd *c, const char *text)
{
    char *t = xstrdup(text);
    int cap = 0;
    c->nargs = 0;
    c->args = NULL;
    c->has_args = 1;
    char *s = trim(t);
    if (!*s || !strcmp(s, "-")) {
        free(t);
        return;
    }
    /* items: split at commas outside brackets */
    int depth = 0;
    char *item = s;
    for (char *p = s;; p++) {
        if (*p == '[')
            depth++;
        else if (*p == ']')
            depth--;
        if (*p && (*p != ',' || depth > 0))
            continue;
        int end = !*p;
        *p = 0;
        char *it = trim(item);
        Arg a = {0, 0, {{0, 0, 0, 0}}};
        size_t n = strlen(it);
        if (n >= 2 && it[0] == '[' && it[n - 1] == ']') {
            a.opt = 1;
            it[n - 1] = 0;
            it = trim(it + 1);
        }
        for (char *alt = it; alt && a.nalt < 8;) {
            char *bar = strchr(alt, '|');
            if (bar)
                *bar = 0;
            char *w = trim(alt);
            Alt x = {KD_EXPR, 0, 0, 0};
            size_t m = strlen(w);
            if (m >= 3 && !strcmp(w + m - 3, "...")) {
                x.rep = 1;
                w[m - 3] = 0;
                m -= 3;
            }
            if (m >= 5 && !strcmp(w + m - 5, "+unit")) {
                x.unit = 1;
                w[m - 5] = 0;
            }
            if (!strncmp(w, "name=", 5)) {
                x.nv = 1;
                w += 5;
            }
            x.kd = kd_of_word(trim(w));
            if (x.nv)
                x.kd = KD_NAMEVALUE;
            a.alt[a.nalt++] = x;
            alt = bar ? bar + 1 : NULL;
        }
        if (a.nalt)
            PUSH(c->args, c->nargs, cap, a);
        if (end)
            break;
        item = p + 1;
    }
    free(t);
}

static int form_of(const char *w, int *tag)
{
    if (!strcasecmp(w, "method")) return F_METHOD;
    if (!strcasecmp(w, "statement")) return F_STMT;
    if (!strcasecmp(w, "keyword")) return F_KEYWORD;
    if (!strcasecmp(w, "function") || !strcasecmp(w, "math")) return F_FUNC;
    if (!strcasecmp(w, "setting")) {
        *tag = T_SETTING;
        return F_FUNC;
    }
    return -1;
}

static int tag_of(const char *w)
{
    if (strcasecmp(w, "CORE") == 0) return T_CORE;
    if (strcasecmp(w, "LATER") == 0) return T_LATER;
    if (strncasecmp(w, "ignored", 7) == 0) return T_IGNORED;
    if (strcasecmp(w, "PENDING") == 0) return T_PENDING;
    return -1;
}

static unsigned recv_of(const char *w)
{
    unsigned r = 0;
    char low[512];
    size_t n = strlen(w);
    if (n >= sizeof low)
        n = sizeof low - 1;
    for (size_t i = 0; i < n; i++)
        low[i] = (char)tolower((unsigned char)w[i]);
    low[n] = 0;
    if (strstr(low, "frame")) r |= RV_FRAME;
    if (strstr(low, "body") || strstr(low, "bodies")) r |= RV_BODY;
    if (strstr(low, "point")) r |= RV_POINT;
    if (strstr(low, "particle")) r |= RV_PARTICLE;
    if (strstr(low, "system")) r |= RV_SYSTEM;
    return r;
}

/* "2..2", "3..n", "any", "0..1" */
static void count_of(const char *w, int *lo, int *hi)
{
    if (!strcasecmp(w, "any") || !*w || !strcmp(w, "-")) {
        *lo = -1;
        *hi = INT_MAX;
        return;
    }
    const char *dots = strstr(w, "..");
    *lo = atoi(w);
    if (!dots)
        *hi = *lo;
    else
        *hi = (dots[2] == 'n' || dots[2] == 'N') ? INT_MAX : atoi(dots + 2);
}

/* One row, tab-separated: NAME KIND TAG RECEIVERS COUNT ARGS USAGE (docs/commands.md), or the
 * older NAME KIND RECEIVERS COUNT (no tag, no kinds: a row of the table is CORE). */
static int read_row(char *line, Cmd *c)
{
    char *col[16];
    int n = 0;
    line[strcspn(line, "\r\n")] = 0;
    for (char *p = line; n < 16;) {
        col[n++] = p;
        char *tab = strchr(p, '\t');
        if (!tab)
            break;
        *tab = 0;
        p = tab + 1;
    }
    if (n < 4)
        return 0;
    memset(c, 0, sizeof *c);
    char *name = trim(col[0]);
    if (!*name || name[0] == '#')
        return 0;
    int tag = -1;
    c->form = form_of(trim(col[1]), &tag);
    if (c->form < 0)
        return 0;               /* a predefined name, or a kind this reader does not know */
    c->name = xstrdup(name);
    int t = tag_of(trim(col[2]));
    if (t >= 0 && n >= 6) {
        /* NAME KIND TAG RECEIVERS COUNT ARGS [USAGE] */
        c->tag = tag >= 0 ? tag : t;
        c->recv = recv_of(col[3]);
        count_of(trim(col[4]), &c->lo, &c->hi);
        if (c->form != F_KEYWORD)
            parse_args(c, col[5]);
    } else {
        c->tag = tag >= 0 ? tag : T_CORE;
        c->recv = recv_of(col[2]);
        count_of(trim(col[3]), &c->lo, &c->hi);
    }
    return 1;
}

static Cmd *find_cmd(const char *name, int form)
{
    for (int i = 0; i < ncmd; i++)
        if (strcasecmp(cmds[i].name, name) == 0 && (form < 0 || cmds[i].form == form))
            return &cmds[i];
    return NULL;
}

/* a CORE row of `mgc --commands` (what mgc implements, beyond the valid mode's defaults) */
static int table_has(const char *name, int form)
{
    Cmd *c = find_cmd(name, form);
    return c && c->from_table && c->tag == T_CORE;
}

/* PATH open for reading, or mggen's message and exit 2 */
static FILE *open_input(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "mggen: cannot read '%s': %s\n", path, strerror(errno));
        exit(2);
    }
    return f;
}

/* The table: every row of COMMANDS.  When COMMANDS gives no kinds (mgc before its table had
 * them), KINDS gives them: for each row of COMMANDS without ARGS, those of the KINDS row of the
 * same name and kind; and the KINDS rows COMMANDS does not have are added, the keywords,
 * statements and math functions with their tag (the older table did not list them), the
 * others as PENDING (break mode only: the older mgc may not know them). */
static void read_table(const char *commands, const char *kinds)
{
    FILE *f = open_input(commands);
    char line[8192];
    int with_args = 0;
    while (fgets(line, sizeof line, f)) {
        Cmd c;
        if (read_row(line, &c)) {
            c.from_table = 1;
            with_args |= c.has_args;
            PUSH(cmds, ncmd, capcmd, c);
        }
    }
    fclose(f);
    if (kinds && !with_args) {
        f = open_input(kinds);
        int nold = ncmd;
        while (fgets(line, sizeof line, f)) {
            Cmd k;
            if (line[0] == '#' || !read_row(line, &k))
                continue;
            Cmd *t = NULL;
            for (int i = 0; i < nold && !t; i++)
                if (!strcasecmp(cmds[i].name, k.name) && cmds[i].form == k.form)
                    t = &cmds[i];
            if (t) {
                if (!t->has_args) {
                    t->nargs = k.nargs;
                    t->args = k.args;
                    t->has_args = k.has_args;
                }
                continue;
            }
            /* the older table listed no keywords, statements and math functions; any other row it
             * lacks is one the older mgc may not know */
            if (k.form != F_KEYWORD && k.form != F_STMT && !(k.form == F_FUNC && islower((unsigned char)k.name[0])))
                k.tag = T_PENDING;
            if (k.tag == T_SETTING)
                k.tag = T_PENDING;
            PUSH(cmds, ncmd, capcmd, k);
        }
        fclose(f);
    }
    for (int i = 0; i < ncmd; i++) {
        Cmd *c = &cmds[i];
        if (!c->has_args && c->form != F_KEYWORD) {
            /* no kinds anywhere: expressions, as many as the count allows */
            Arg a = {1, 0, {{KD_EXPR, 0, 0, c->hi > (c->lo > 0 ? c->lo : 1)}}};
            int cap = 0;
            for (int j = 0; j < (c->lo > 0 ? c->lo : 1); j++)
                PUSH(c->args, c->nargs, cap, a);
        }
    }
}
/* }==== */

/* {==== the grammar: parser/grammar.y's productions (tests/gen/grammar.awk) ==== */
typedef struct GAlt { int n; char **sym; } GAlt;
typedef struct Rule { char *name; int nalt; GAlt *alt; int height; } Rule;
static Rule *rules;
static int nrule, caprule;

static Rule *find_rule(const char *name)
{
    for (int i = 0; i < nrule; i++)
        if (strcmp(rules[i].name, name) == 0)
            return &rules[i];
    return NULL;
}

static int sym_height(const char *s);
static int alt_height(const GAlt *a)
{
    int h = 0;
    for (int i = 0; i < a->n; i++) {
        int x = sym_height(a->sym[i]);
        if (x == INT_MAX)
            return INT_MAX;
        if (x > h)
            h = x;
    }
    return h + 1;
}
static int sym_height(const char *s)
{
    if (strcmp(s, "error") == 0)
        return INT_MAX;
    Rule *r = find_rule(s);
    return r ? r->height : 0;
}

static void read_grammar(const char *path)
{
    FILE *f = open_input(path);
    char line[4096];
    int capalt = 0;
    while (fgets(line, sizeof line, f)) {
        char *l = trim(line);
        if (strncmp(l, "rule ", 5) == 0) {
            Rule r = {xstrdup(l + 5), 0, NULL, INT_MAX};
            PUSH(rules, nrule, caprule, r);
            capalt = 0;
        } else if (strncmp(l, "alt", 3) == 0 && nrule > 0) {
            Rule *r = &rules[nrule - 1];
            GAlt a = {0, NULL};
            int cap = 0;
            for (char *w = strtok(l + 3, " "); w; w = strtok(NULL, " "))
                PUSH(a.sym, a.n, cap, xstrdup(w));
            PUSH(r->alt, r->nalt, capalt, a);
        }
    }
    fclose(f);
    /* the height of each rule: its shortest derivation's depth (a fixed point) */
    for (int changed = 1; changed;) {
        changed = 0;
        for (int i = 0; i < nrule; i++)
            for (int j = 0; j < rules[i].nalt; j++) {
                int h = alt_height(&rules[i].alt[j]);
                if (h < rules[i].height) {
                    rules[i].height = h;
                    changed = 1;
                }
            }
    }
}
/* }==== */

/* {==== the model being written: quantities and objects ==== */
typedef struct Dim { int m, l, t; } Dim;
static const Dim D0 = {0, 0, 0}, DM = {1, 0, 0}, DL = {0, 1, 0}, DT = {0, 0, 1};
static Dim dim(int m, int l, int t) { return (Dim){m, l, t}; }
static Dim dmul(Dim a, Dim b) { return (Dim){a.m + b.m, a.l + b.l, a.t + b.t}; }
static Dim ddiv(Dim a, Dim b) { return (Dim){a.m - b.m, a.l - b.l, a.t - b.t}; }
static int deq(Dim a, Dim b) { return a.m == b.m && a.l == b.l && a.t == b.t; }
static int dzero(Dim a) { return !a.m && !a.l && !a.t; }
static Dim dpowt(Dim a, int k) { return (Dim){a.m, a.l, a.t - k}; }      /* a / T^k */
#define DFORCE dim(1, 1, -2)
#define DTORQUE dim(1, 2, -2)
#define DACC dim(0, 1, -2)
#define DVEL dim(0, 1, -1)
#define DINERTIA dim(1, 2, 0)
#define DSTIFF dim(1, 0, -2)
#define DDAMP dim(1, 0, -1)
#define DENERGY dim(1, 2, -2)

enum QCls { Q_CONST, Q_VAR, Q_SPEC, Q_NAME };
enum Ty { TY_S, TY_V, TY_D, TY_M, TY_A };
typedef struct Qty {
    char *name;
    int cls, ty;
    Dim dim;
    int order;                  /* Q_VAR: declared order */
    int defined;                /* Q_VAR: the lowest defined derivative, -1 when none */
    int rows, cols;             /* TY_M, TY_A */
    int usable;                 /* may appear in expressions (its dimension is known here) */
    int dof;                    /* Q_VAR: a coordinate of the kinematics */
    int output;                 /* a candidate Output column */
} Qty;

enum OCls { O_NEWT, O_FRAME, O_BODY, O_PARTICLE, O_POINT };
typedef struct Obj {
    char *name;
    int cls;
    int oriented;               /* frames: orientation in N known */
    int velknown;               /* points: velocity in N known (and position from No) */
    int massset;
    int frame;                  /* points: the frame it is fixed in (index), or -1 */
    int inertia;                /* bodies: inertia set */
} Obj;

typedef struct Line { char *text; int role; } Line;
enum Role { R_HEAD, R_PRELUDE, R_MIDDLE, R_TAIL };

typedef struct Gen {
    Qty *q;
    int nq, capq;
    Obj *o;
    int no, capo;
    Line *ln;
    int nln, capln;
    int units;                  /* the script has units (dimensions are checked) */
    int counter;                /* for fresh names */
    int speeds_set;
    int mode;                   /* 0 valid, 1 break */
    int role;                   /* of the lines being added */
    int lm;                     /* what a leaf may be (LM_*) */
} Gen;
static Gen G;

static char *fresh(const char *prefix)
{
    return sprintf_new("%s%d", prefix, ++G.counter);
}

/* a line of the script, in the current role; add_line_own keeps TEXT (new memory) */
static void add_line_own(char *text)
{
    Line l = {text, G.role};
    PUSH(G.ln, G.nln, G.capln, l);
}
static void add_line(const char *text) { add_line_own(xstrdup(text)); }
/* the buffer's text as a line, and an empty buffer */
static void add_buf(Buf *b) { add_line_own(btake(b)); }
static void add_linef(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void add_linef(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *t = vsprintf_new(fmt, ap);
    va_end(ap);
    add_line_own(t);
}

static Qty *add_q(const char *name, int cls, int ty, Dim d)
{
    Qty q = {xstrdup(name), cls, ty, d, 0, -1, 0, 0, 1, 0, 0};
    PUSH(G.q, G.nq, G.capq, q);
    return &G.q[G.nq - 1];
}
/* a scalar NAME of dimension D that the Output statement may list */
static void add_output_q(const char *name, Dim d) { add_q(name, Q_NAME, TY_S, d)->output = 1; }

static int add_o(const char *name, int cls, int frame)
{
    Obj o = {xstrdup(name), cls, cls == O_NEWT, 0, 0, frame, 0};
    PUSH(G.o, G.no, G.capo, o);
    return G.no - 1;
}

static Qty *find_q(const char *name)
{
    for (int i = 0; i < G.nq; i++)
        if (strcasecmp(G.q[i].name, name) == 0)
            return &G.q[i];
    return NULL;
}

static int find_obj(const char *name)
{
    for (int i = 0; i < G.no; i++)
        if (strcasecmp(G.o[i].name, name) == 0)
            return i;
    return -1;
}

static int is_frame(const Obj *o) { return o->cls == O_NEWT || o->cls == O_FRAME || o->cls == O_BODY; }
static int is_point(const Obj *o) { return o->cls == O_POINT || o->cls == O_PARTICLE; }

/* a random object that passes test, or -1 */
static int pick_obj(int (*test)(const Obj *))
{
    int n = 0;
    for (int i = 0; i < G.no; i++)
        n += test(&G.o[i]);
    if (!n)
        return -1;
    int k = rnd(n);
    for (int i = 0; i < G.no; i++)
        if (test(&G.o[i]) && k-- == 0)
            return i;
    return -1;
}
static int t_oframe(const Obj *o) { return is_frame(o) && o->oriented; }
static int t_kpoint(const Obj *o) { return is_point(o) && o->velknown; }
static int t_massive(const Obj *o) { return (o->cls == O_BODY || o->cls == O_PARTICLE) && o->massset && (o->cls != O_BODY || o->oriented); }
static int t_body(const Obj *o) { return o->cls == O_BODY && o->massset && o->oriented; }
static int t_particle(const Obj *o) { return o->cls == O_PARTICLE && o->massset && o->velknown; }

static const char *oframe(void) { int i = pick_obj(t_oframe); return G.o[i < 0 ? 0 : i].name; }
static const char *kpoint(void)
{
    int i = pick_obj(t_kpoint);
    return i < 0 ? "No" : G.o[i].name;
}
/* }==== */

/* {==== numbers and units ==== */
static const char *num_pos(void)
{
    static const char *const v[] = {"2", "0.5", "1.5", "3", "0.25", "1.2", "2.5", "0.75", "4", ".5", "1.", "1.0E-1", "2.0e0", "7"};
    return v[rnd((int)(sizeof v / sizeof v[0]))];
}
static const char *num_any(void)
{
    static const char *const v[] = {"0", "1", "2", "-1", "0.5", "-0.25", "3", "1.0E-3", "10", "1E2", "0.1", "-2"};
    return v[rnd((int)(sizeof v / sizeof v[0]))];
}

/* a unit of dimension d in SI base units: kg^a*m^b/s^c; "noUnits" for none */
static void unit_si(Buf *b, Dim d)
{
    if (dzero(d)) {
        bputs(b, chance(50) ? "noUnits" : "rad");
        return;
    }
    const char *nm[3] = {"kg", "m", "s"};
    int e[3] = {d.m, d.l, d.t}, first = 1;
    for (int i = 0; i < 3; i++)
        if (e[i] > 0) {
            bprintf(b, "%s%s", first ? "" : "*", nm[i]);
            if (e[i] > 1)
                bprintf(b, "^%d", e[i]);
            first = 0;
        }
    if (first)
        bputs(b, "1");
    for (int i = 0; i < 3; i++)
        if (e[i] < 0) {
            bprintf(b, "/%s", nm[i]);
            if (e[i] < -1)
                bprintf(b, "^%d", -e[i]);
        }
}

/* a unit of dimension d, sometimes a named or scaled one */
static void unit_of(Buf *b, Dim d)
{
    static const struct { Dim d; const char *u; } named[] = {
        {{0, 1, 0}, "cm"}, {{0, 1, 0}, "ft"}, {{0, 1, 0}, "km"}, {{1, 0, 0}, "g"}, {{1, 0, 0}, "lbm"},
        {{0, 0, 1}, "ms"}, {{0, 0, 1}, "min"}, {{0, 0, 1}, "hours"}, {{1, 1, -2}, "N"}, {{1, 1, -2}, "lbf"},
        {{1, 2, -2}, "N*m"}, {{1, 2, -2}, "J"}, {{1, 0, -2}, "N/m"}, {{1, 0, -1}, "N*s/m"}, {{0, 1, -1}, "km/hour"},
        {{0, 1, -2}, "m/s^2"}, {{0, 0, -1}, "rad/s"}, {{0, 0, -1}, "rpm"}, {{0, 0, -1}, "Hz"}, {{0, 0, 0}, "deg"},
        {{0, 0, 0}, "degrees"}, {{1, 2, 0}, "kg*m^2"}, {{1, 2, 0}, "g*cm^2"}, {{1, 2, -3}, "W"}, {{0, 0, -2}, "rad/s^2"}};
    if (chance(40)) {
        int n = 0;
        for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
            n += deq(named[i].d, d);
        if (n) {
            int k = rnd(n);
            for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
                if (deq(named[i].d, d) && k-- == 0) {
                    bputs(b, named[i].u);
                    return;
                }
        }
    }
    unit_si(b, d);
}

/* " 2 kg" (a value with a unit when the script has units) */
static void value_unit(Buf *b, Dim d, const char *num)
{
    bputs(b, num);
    if (G.units) {
        bputc(b, ' ');
        unit_of(b, d);
    }
}
/* }==== */

/* {==== expressions ==== */
/* What a leaf may be (G.lm): everything; constants, coordinates and t (positions, and angles,
 * of objects that join the dynamics: their velocities then hold only first derivatives);
 * those and every derivative below a variable's declared order (the right sides of equations
 * of motion: no highest derivative, no assigned name); constants alone (EvaluateToNumber). */
enum { LM_ALL, LM_POS, LM_TAIL, LM_CONST };

static void gen_scalar(Buf *b, Dim d, int depth);
static void gen_vector(Buf *b, Dim d, int depth);
static void gen_dyadic(Buf *b, Dim d, int depth);

/* dimensions for new quantities */
static Dim rand_dim(void)
{
    static const Dim common[] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, -1},
                                 {0, 1, -2}, {1, 1, -2}, {1, 2, -2}, {0, 0, -1}, {1, 2, 0}, {0, 2, 0}, {1, -1, 3}};
    return common[rnd((int)(sizeof common / sizeof common[0]))];
}
static int deven(Dim d) { return !(d.m & 1) && !(d.l & 1) && !(d.t & 1); }
static Dim dhalf(Dim d) { return (Dim){d.m / 2, d.l / 2, d.t / 2}; }

/* the highest derivative of a quantity that a leaf may be in the current mode, or -1 */
static int leaf_top(const Qty *q)
{
    if (q->ty != TY_S || !q->usable)
        return -1;
    switch (G.lm) {
    case LM_CONST: return q->cls == Q_CONST ? 0 : -1;
    case LM_POS: return q->cls == Q_CONST || (q->cls == Q_VAR && q->dof) ? 0 : -1;
    case LM_TAIL:
        if (q->cls == Q_CONST)
            return 0;
        return q->cls == Q_VAR && q->order > 0 ? q->order - 1 : -1;
    default:
        return q->cls == Q_VAR ? q->order : 0;
    }
}

/* a scalar leaf of dimension d, when there is one: a quantity or a derivative of a variable */
static int scalar_leaf(Buf *b, Dim d)
{
    int n = 0;
    for (int i = 0; i < G.nq; i++) {
        int top = leaf_top(&G.q[i]);
        for (int k = 0; k <= top; k++)
            n += deq(dpowt(G.q[i].dim, k), d);
    }
    if (!n)
        return 0;
    int pick = rnd(n);
    for (int i = 0; i < G.nq; i++) {
        Qty *q = &G.q[i];
        int top = leaf_top(q);
        for (int k = 0; k <= top; k++)
            if (deq(dpowt(q->dim, k), d) && pick-- == 0) {
                bputs(b, q->name);
                for (int j = 0; j < k; j++)
                    bputc(b, '\'');
                return 1;
            }
    }
    return 0;
}

/* m0^a*L0^b*T0^c: a positive expression of any dimension */
static void base_product(Buf *b, Dim d)
{
    const char *nm[3] = {"m0", "L0", "T0"};
    int e[3] = {d.m, d.l, d.t}, first = 1;
    for (int i = 0; i < 3; i++)
        if (e[i]) {
            bprintf(b, "%s%s", first ? "" : "*", nm[i]);
            if (e[i] != 1)
                bprintf(b, e[i] < 0 ? "^(%d)" : "^%d", e[i]);
            first = 0;
        }
    if (first)
        bputs(b, num_pos());
}

static void leaf(Buf *b, Dim d)
{
    if (dzero(d) && chance(25)) {
        static const char *const k[] = {"pi", "2", "0.5", "3", "1.5", "t/T0", "0.1"};
        const char *s = k[rnd(7)];
        bputs(b, G.lm == LM_CONST && !strcmp(s, "t/T0") ? "1" : s);
        return;
    }
    if (G.lm != LM_CONST && deq(d, DT) && chance(20)) {
        bputs(b, "t");
        return;
    }
    if (chance(85) && scalar_leaf(b, d))
        return;
    if (!dzero(d) && chance(60))
        bprintf(b, "%s*", num_pos());
    base_product(b, d);
}

/* Does text hold a + or - outside parentheses and brackets (after its first character)? */
static int has_top_sum(const char *t)
{
    int depth = 0;
    for (const char *p = t; *p; p++) {
        if (*p == '(' || *p == '[')
            depth++;
        else if (*p == ')' || *p == ']')
            depth--;
        else if (depth == 0 && p > t && (*p == '+' || *p == '-') && p[-1] == ' ')
            return 1;
    }
    return 0;
}

/* an operand of *, / or ^: in parentheses when it is a sum */
static void operand(Buf *b, void (*gen)(Buf *, Dim, int), Dim d, int depth)
{
    Buf t = {0};
    gen(&t, d, depth);
    if (t.s && (has_top_sum(t.s) || t.s[0] == '-'))
        bprintf(b, "(%s)", t.s);
    else
        bputs(b, t.s ? t.s : "1");
    free(t.s);
}

/* a positive scalar of dimension d (a denominator, the argument of sqrt and log) */
static void gen_pos(Buf *b, Dim d, int depth)
{
    int r = rnd(4);
    if (r == 0 || depth <= 0) {
        bputc(b, '(');
        base_product(b, d);
        bputc(b, ')');
    } else if (r == 1) {
        bputc(b, '(');
        base_product(b, d);
        bputs(b, " + abs(");
        gen_scalar(b, d, depth - 1);
        bputs(b, "))");
    } else if (r == 2 && deven(d)) {
        bputc(b, '(');
        base_product(b, d);
        bputs(b, " + (");
        gen_scalar(b, dhalf(d), depth - 1);
        bputs(b, ")^2)");
    } else {
        bprintf(b, "(%s*", num_pos());
        base_product(b, d);
        bputc(b, ')');
    }
}

static const char *unitvec(void)
{
    static char buf[256];
    snprintf(buf, sizeof buf, "%s%c>", oframe(), "xyz"[rnd(3)]);
    return buf;
}

/* a vector leaf of dimension d */
static void vector_leaf(Buf *b, Dim d)
{
    int r = rnd(10);
    if (r < 3 && dzero(d)) {
        bputs(b, unitvec());
        return;
    }
    if (r < 5 && G.lm == LM_ALL) {
        /* an assigned vector of dimension d */
        int n = 0;
        for (int i = 0; i < G.nq; i++)
            n += G.q[i].ty == TY_V && G.q[i].usable && deq(G.q[i].dim, d);
        if (n) {
            int k = rnd(n);
            for (int i = 0; i < G.nq; i++)
                if (G.q[i].ty == TY_V && G.q[i].usable && deq(G.q[i].dim, d) && k-- == 0) {
                    bprintf(b, "%s>", G.q[i].name);
                    return;
                }
        }
    }
    if (r < 8 && G.lm != LM_CONST) {
        /* kinematics: position, velocity, acceleration, angular velocity and acceleration */
        int p = pick_obj(t_kpoint), f = pick_obj(t_oframe);
        if (deq(d, DL) && p > 1) {
            if (chance(50))
                bprintf(b, "%s.GetPosition(No)", G.o[p].name);
            else
                bprintf(b, "p_No_%s>", G.o[p].name);
            return;
        }
        if (deq(d, DVEL) && p > 1 && G.lm != LM_POS) {
            if (chance(50))
                bprintf(b, "%s.GetVelocity(N)", G.o[p].name);
            else
                bprintf(b, "v_%s_N>", G.o[p].name);
            return;
        }
        if (deq(d, DACC) && p > 1 && G.lm == LM_ALL) {
            bprintf(b, "%s.GetAcceleration(N)", G.o[p].name);
            return;
        }
        if (deq(d, dim(0, 0, -1)) && f > 0 && G.lm != LM_POS) {
            if (chance(50))
                bprintf(b, "%s.GetAngularVelocity(N)", G.o[f].name);
            else
                bprintf(b, "w_%s_N>", G.o[f].name);
            return;
        }
        if (deq(d, dim(0, 0, -2)) && f > 0 && G.lm == LM_ALL) {
            bprintf(b, "%s.GetAngularAcceleration(N)", G.o[f].name);
            return;
        }
        if (deq(d, dim(1, 1, -1)) && chance(50) && G.lm != LM_POS) {
            bputs(b, "System.GetLinearMomentum()");
            return;
        }
        if (deq(d, dim(1, 2, -1)) && chance(50) && G.lm != LM_POS) {
            bprintf(b, "System.GetAngularMomentum(%s)", kpoint());
            return;
        }
    }
    if (r == 9 && chance(30)) {
        bputs(b, "0>");
        return;
    }
    /* s*Nx> with s of dimension d */
    operand(b, gen_scalar, d, 0);
    bprintf(b, "*%s", unitvec());
}

void gen_vector(Buf *b, Dim d, int depth)
{
    if (depth <= 0 || chance(30)) {
        vector_leaf(b, d);
        return;
    }
    Dim e = rand_dim();
    switch (rnd(11)) {
    case 0: case 1:
        gen_vector(b, d, depth - 1);
        bputs(b, chance(50) ? " + " : " - ");
        operand(b, gen_vector, d, depth - 1);
        return;
    case 2: case 3:
        operand(b, gen_scalar, ddiv(d, e), depth - 1);
        bputc(b, '*');
        operand(b, gen_vector, e, depth - 1);
        return;
    case 4:
        bputs(b, "Cross(");
        gen_vector(b, e, depth - 1);
        bputs(b, ", ");
        gen_vector(b, ddiv(d, e), depth - 1);
        bputc(b, ')');
        return;
    case 5:
        bputs(b, "Express(");
        gen_vector(b, d, depth - 1);
        bprintf(b, ", %s)", oframe());
        return;
    case 6:
        operand(b, gen_vector, dmul(d, e), depth - 1);
        bputs(b, "/");
        gen_pos(b, e, 0);
        return;
    case 7:
        if (G.lm == LM_ALL) {
            bputs(b, "Dt(");
            gen_vector(b, dmul(d, DT), depth - 1);
            bprintf(b, ", %s)", oframe());
            return;
        }
        /* fall through */
    case 8:
        bputs(b, "Dot(");
        gen_dyadic(b, ddiv(d, e), depth - 1);
        bputs(b, ", ");
        gen_vector(b, e, depth - 1);
        bputc(b, ')');
        return;
    case 9:
        bputs(b, "-");
        operand(b, gen_vector, d, depth - 1);
        return;
    default:
        bputs(b, "Explicit(");
        gen_vector(b, d, depth - 1);
        bputc(b, ')');
        return;
    }
}

void gen_dyadic(Buf *b, Dim d, int depth)
{
    int r = rnd(depth <= 0 ? 3 : 6);
    if (r == 0 && dzero(d)) {
        bputs(b, chance(50) ? "1>>" : "0>>");
        return;
    }
    if (r <= 1) {
        bputs(b, unitvec());
        bputc(b, '*');
        bputs(b, unitvec());
        if (!dzero(d)) {
            bputs(b, "*");
            operand(b, gen_scalar, d, 0);
        }
        return;
    }
    if (r == 2) {
        int bi = pick_obj(t_body);
        if (bi >= 0 && deq(d, DINERTIA)) {
            bprintf(b, "I_%s_%scm>>", G.o[bi].name, G.o[bi].name);
            return;
        }
        operand(b, gen_scalar, d, 0);
        bputs(b, "*1>>");
        return;
    }
    if (r == 3) {
        gen_dyadic(b, d, depth - 1);
        bputs(b, " + ");
        operand(b, gen_dyadic, d, depth - 1);
        return;
    }
    if (r == 4) {
        Dim e = rand_dim();
        operand(b, gen_vector, e, depth - 1);
        bputc(b, '*');
        operand(b, gen_vector, ddiv(d, e), 0);
        return;
    }
    bputs(b, "Express(");
    gen_dyadic(b, d, depth - 1);
    bprintf(b, ", %s)", oframe());
}

/* a variable usable in the current mode, for D(expr, x) and Evaluate(expr, x = v); NULL if none */
static Qty *pick_var(void)
{
    int n = 0;
    for (int i = 0; i < G.nq; i++)
        n += G.q[i].cls == Q_VAR && leaf_top(&G.q[i]) >= 0;
    if (!n)
        return NULL;
    int k = rnd(n);
    for (int i = 0; i < G.nq; i++)
        if (G.q[i].cls == Q_VAR && leaf_top(&G.q[i]) >= 0 && k-- == 0)
            return &G.q[i];
    return NULL;
}

/* a scalar of dimension d */
void gen_scalar(Buf *b, Dim d, int depth)
{
    if (depth <= 0 || chance(25)) {
        leaf(b, d);
        return;
    }
    Dim e = rand_dim();
    int r = rnd(26);
    switch (r) {
    case 0: case 1: case 2:
        gen_scalar(b, d, depth - 1);
        bputs(b, chance(50) ? " + " : " - ");
        operand(b, gen_scalar, d, depth - 1);
        return;
    case 3: case 4: case 5:
        operand(b, gen_scalar, e, depth - 1);
        bputc(b, '*');
        operand(b, gen_scalar, ddiv(d, e), depth - 1);
        return;
    case 6: case 7:
        operand(b, gen_scalar, dmul(d, e), depth - 1);
        bputs(b, "/");
        gen_pos(b, e, depth - 1);
        return;
    case 8:
        bputs(b, "-");
        operand(b, gen_scalar, d, depth - 1);
        return;
    case 9:
        if (deven(d)) {
            operand(b, gen_scalar, dhalf(d), depth - 1);
            bputs(b, "^2");
            return;
        }
        /* fall through */
    case 10:
        bputs(b, "sqrt(");
        gen_pos(b, dmul(d, d), depth - 1);
        bputc(b, ')');
        return;
    case 11: case 12:
        if (dzero(d)) {
            static const char *const f[] = {"sin", "cos", "atan", "tanh", "sinh", "cosh", "exp", "sinDegrees",
                                            "cosDegrees", "atanDegrees", "floor", "ceil", "round", "int", "sign", "log"};
            const char *fn = f[rnd(16)];
            bprintf(b, "%s(", fn);
            if (!strcmp(fn, "exp") || !strcmp(fn, "sinh") || !strcmp(fn, "cosh")) {
                bputs(b, "sin(");
                gen_scalar(b, D0, depth - 1);
                bputc(b, ')');
            } else if (!strcmp(fn, "log"))
                gen_pos(b, D0, depth - 1);
            else
                gen_scalar(b, D0, depth - 1);
            bputc(b, ')');
            return;
        }
        /* fall through */
    case 13: {
        int k = rnd(4);
        if (k == 3 && deven(d)) {
            bputs(b, "Squared(");
            gen_scalar(b, dhalf(d), depth - 1);
            bputc(b, ')');
            return;
        }
        if (k == 3)
            k = 0;
        bprintf(b, "%s(", (const char *[]){"abs", "min", "max"}[k]);
        int n = k == 0 ? 1 : rin(2, 4);
        for (int i = 0; i < n; i++) {
            if (i)
                bputs(b, ", ");
            gen_scalar(b, d, depth - 1);
        }
        bputc(b, ')');
        return;
    }
    case 14:
        if (dzero(d)) {
            bputs(b, chance(50) ? "atan2(" : "atan2Degrees(");
            gen_scalar(b, e, depth - 1);
            bputs(b, ", ");
            gen_scalar(b, e, depth - 1);
            bputc(b, ')');
            return;
        }
        /* fall through */
    case 15:
        if (G.lm == LM_CONST)
            break;
        bputs(b, "Dot(");
        gen_vector(b, e, depth - 1);
        bputs(b, ", ");
        gen_vector(b, ddiv(d, e), depth - 1);
        bputc(b, ')');
        return;
    case 16:
        if (G.lm == LM_CONST)
            break;
        if (deven(d) && chance(50)) {
            bputs(b, "GetMagnitudeSquared(");
            gen_vector(b, dhalf(d), depth - 1);
        } else {
            bputs(b, "GetMagnitude(");
            gen_vector(b, d, depth - 1);
        }
        bputc(b, ')');
        return;
    case 17: {
        /* D(expr, x) with x a variable or one of its derivatives */
        Qty *q = pick_var();
        if (!q)
            break;
        int marks = rnd(leaf_top(q) + 1);
        bputs(b, "D(");
        gen_scalar(b, dmul(d, dpowt(q->dim, marks)), depth - 1);
        bprintf(b, ", %s", q->name);
        for (int j = 0; j < marks; j++)
            bputc(b, '\'');
        bputc(b, ')');
        return;
    }
    case 18:
        if (G.lm != LM_ALL)
            break;
        bputs(b, "Dt(");
        gen_scalar(b, dmul(d, DT), depth - 1);
        bputc(b, ')');
        return;
    case 19: {
        static const char *const f[] = {"Explicit", "Expand", "Factor", "Evaluate", "FactorQuadratic"};
        int k = rnd(5);
        bprintf(b, "%s(", f[k]);
        gen_scalar(b, d, depth - 1);
        Qty *q = pick_var();
        if (k == 3 && q) {
            /* Evaluate(expr, x = value) */
            bprintf(b, ", %s = ", q->name);
            gen_scalar(b, q->dim, 0);
        }
        if ((k == 4 || k == 2) && q)
            bprintf(b, ", %s", q->name);
        bputc(b, ')');
        return;
    }
    case 20: {
        /* getters of scalars */
        int m = pick_obj(t_massive), p = pick_obj(t_kpoint), f = pick_obj(t_oframe);
        if (deq(d, DM)) {
            bprintf(b, "%s.GetMass()", m >= 0 && chance(70) ? G.o[m].name : "System");
            return;
        }
        if (G.lm == LM_CONST)
            break;
        if (deq(d, DENERGY) && G.lm != LM_POS) {
            bprintf(b, "%s.GetKineticEnergy()", m >= 0 && chance(50) ? G.o[m].name : "System");
            return;
        }
        if (deq(d, DL) && p > 1) {
            bprintf(b, "%s.GetDistance(%s)", G.o[p].name, kpoint());
            return;
        }
        if (deq(d, dim(0, 2, 0)) && p > 1) {
            bprintf(b, "%s.GetDistanceSquared(%s)", G.o[p].name, kpoint());
            return;
        }
        if (deq(d, DVEL) && p > 1 && G.lm != LM_POS) {
            bprintf(b, "%s.GetSpeed(N)", G.o[p].name);
            return;
        }
        if (deq(d, dim(0, 0, -1)) && f > 0 && G.lm != LM_POS) {
            bprintf(b, "%s.GetAngularSpeed(N)", G.o[f].name);
            return;
        }
        if (deq(d, dim(1, 2, -3)) && G.lm == LM_ALL) {
            bprintf(b, "%s.GetPower()", m >= 0 ? G.o[m].name : "System");
            return;
        }
        break;
    }
    case 21: {
        /* an element of a matrix or an array */
        if (G.lm != LM_ALL)
            break;
        int n = 0;
        for (int i = 0; i < G.nq; i++)
            n += (G.q[i].ty == TY_M || G.q[i].ty == TY_A) && G.q[i].usable && deq(G.q[i].dim, d);
        if (!n)
            break;
        int k = rnd(n);
        for (int i = 0; i < G.nq; i++)
            if ((G.q[i].ty == TY_M || G.q[i].ty == TY_A) && G.q[i].usable && deq(G.q[i].dim, d) && k-- == 0) {
                Qty *q = &G.q[i];
                if (q->ty == TY_A)
                    bprintf(b, "%s[%d]", q->name, rin(1, q->rows));
                else
                    bprintf(b, "%s[%d,%d]", q->name, rin(1, q->rows), rin(1, q->cols));
                return;
            }
        break;
    }
    case 22:
        bputc(b, '(');
        gen_scalar(b, d, depth - 1);
        bputc(b, ')');
        return;
    case 23:
        if (dzero(d)) {
            operand(b, gen_scalar, D0, depth - 1);
            bputs(b, chance(50) ? "^2" : "^3");
            return;
        }
        break;
    case 24:
        if (dzero(d) && G.lm != LM_CONST) {
            bprintf(b, "Dot(%s, ", unitvec());
            bprintf(b, "%s)", unitvec());
            return;
        }
        break;
    default:
        break;
    }
    leaf(b, d);
}

static char *scalar_text(Dim d, int depth)
{
    Buf b = {0};
    gen_scalar(&b, d, depth);
    return btake(&b);
}
/* }==== */

/* {==== arguments of the kinds of the table ==== */
static int lookup_qvar(int want_order_min)
{
    int n = 0;
    for (int i = 0; i < G.nq; i++)
        n += G.q[i].cls == Q_VAR && G.q[i].order >= want_order_min;
    if (!n)
        return -1;
    int k = rnd(n);
    for (int i = 0; i < G.nq; i++)
        if (G.q[i].cls == Q_VAR && G.q[i].order >= want_order_min && k-- == 0)
            return i;
    return -1;
}

static void gen_matrix_literal(Buf *b, int rows, int cols, Dim d, int depth)
{
    bputc(b, '[');
    for (int i = 0; i < rows; i++) {
        if (i)
            bputs(b, "; ");
        for (int j = 0; j < cols; j++) {
            if (j)
                bputs(b, ", ");
            if (rows * cols > 400)
                bputs(b, num_any());    /* big matrices of numbers, so that they stay cheap */
            else
                gen_scalar(b, d, depth);
        }
    }
    bputc(b, ']');
}

/* the dimension of the scalar arguments of the call being written (min, max and atan2 need
 * one dimension for all) */
static Dim arg_dim;

/* an argument of kind k, valid where the table says the kind */
static void gen_arg(Buf *b, int k, int depth)
{
    Dim d = rand_dim();
    switch (k) {
    case KD_SCALAR: case KD_EQS:
        gen_scalar(b, arg_dim, depth);
        return;
    case KD_ANGLE:
        gen_scalar(b, D0, depth);
        return;
    case KD_VECTOR:
        gen_vector(b, d, depth);
        return;
    case KD_DYADIC:
        gen_dyadic(b, d, depth);
        return;
    case KD_MATRIX: case KD_SQUARE: {
        int r = rin(1, 4), c = k == KD_SQUARE ? r : rin(1, 4);
        if (chance(30)) {
            bprintf(b, "%s_N", oframe());
            if (!strcmp(b->s + b->n - 3, "N_N")) {
                b->n -= 3;
                b->s[b->n] = 0;
                gen_matrix_literal(b, r, c, D0, 0);
            }
            return;
        }
        gen_matrix_literal(b, r, c, D0, depth > 0 ? 1 : 0);
        return;
    }
    case KD_ARRAY:
        gen_matrix_literal(b, rin(1, 4), 1, d, depth > 0 ? 1 : 0);
        return;
    case KD_VALUE:
        if (chance(70))
            gen_scalar(b, d, depth);
        else
            gen_vector(b, d, depth);
        return;
    case KD_EXPR:
        switch (rnd(4)) {
        case 0: gen_vector(b, d, depth); return;
        case 1: gen_dyadic(b, d, depth); return;
        default: gen_scalar(b, d, depth); return;
        }
    case KD_FRAME:
        bputs(b, oframe());
        return;
    case KD_BODY: {
        int i = pick_obj(t_body);
        bputs(b, i >= 0 ? G.o[i].name : oframe());
        return;
    }
    case KD_POINT:
        bputs(b, kpoint());
        return;
    case KD_PARTICLE: {
        int i = pick_obj(t_particle);
        bputs(b, i >= 0 ? G.o[i].name : kpoint());
        return;
    }
    case KD_OBJECT: {
        int i = chance(50) ? pick_obj(t_oframe) : pick_obj(t_kpoint);
        bputs(b, G.o[i < 0 ? 0 : i].name);
        return;
    }
    case KD_MASSOBJ: {
        int i = pick_obj(t_massive);
        bputs(b, i >= 0 ? G.o[i].name : kpoint());
        return;
    }
    case KD_VAR: case KD_COORD: case KD_SPEED: case KD_UNKNOWN: {
        int i = lookup_qvar(k == KD_COORD ? 2 : k == KD_SPEED ? 1 : 0);
        if (i < 0) {
            bputs(b, "t");
            return;
        }
        bputs(b, G.q[i].name);
        int marks = k == KD_SPEED ? 1 : k == KD_VAR && G.q[i].order ? rnd(G.q[i].order + 1) : 0;
        for (int j = 0; j < marks; j++)
            bputc(b, '\'');
        return;
    }
    case KD_NAMEVALUE: {
        int i = lookup_qvar(0);
        if (i < 0) {
            bputs(b, "t = 0");
            return;
        }
        bprintf(b, "%s = ", G.q[i].name);
        gen_scalar(b, G.q[i].dim, 0);
        return;
    }
    case KD_RANGE:
        bprintf(b, "%d:%d", rin(0, 1), rin(1, 3));
        return;
    case KD_NAME: {
        int i = lookup_qvar(0);
        bputs(b, i < 0 ? "x" : G.q[i].name);
        return;
    }
    case KD_FILE:
        bputs(b, chance(80) ? "gen_out.all" : "gen_out.html");
        return;
    case KD_UNIT:
        value_unit(b, d, num_pos());
        return;
    case KD_WORD:
        bputs(b, chance(50) ? "ON" : "OFF");
        return;
    case KD_SEQUENCE: {
        static const char *const s[] = {"BodyXYZ", "BodyZXZ", "SpaceXYZ", "BodyZYX", "SpaceZYX", "BodyYZX", "BodyXZY"};
        bputs(b, s[rnd(7)]);
        return;
    }
    case KD_INTEGER:
        bprintf(b, "%d", rin(1, 4));
        return;
    case KD_MASS:
        if (chance(50)) {
            char *m = fresh("mm");
            bprintf(b, "%s = ", m);
            value_unit(b, DM, num_pos());
            free(m);
        } else
            base_product(b, DM);
        return;
    case KD_INERTIA:
        if (chance(40)) {
            char *m = fresh("II");
            bprintf(b, "%s = ", m);
            value_unit(b, DINERTIA, num_pos());
            free(m);
        } else {
            bprintf(b, "%s*", num_pos());
            base_product(b, DINERTIA);
        }
        return;
    default:
        gen_scalar(b, d, depth);
        return;
    }
}
/* }==== */

/* {==== the grammar's random statements (break mode) ==== */
static const char *cmd_name_of_form(int form)
{
    for (int tries = 0; tries < 100; tries++) {
        Cmd *c = &cmds[rnd(ncmd)];
        if (form < 0 || c->form == form)
            return c->name;
    }
    return "sin";
}

static void terminal(Buf *b, const char *t, const char *next)
{
    if (t[0] == '\'') {
        bputc(b, t[1]);
        if (t[1] == ',')
            bputc(b, ' ');
        return;
    }
    if (!strcmp(t, "NUM")) bputs(b, chance(80) ? num_any() + (num_any()[0] == '-') : "1E400");
    else if (!strcmp(t, "NAME")) {
        if (next && !strcmp(next, "'('"))
            bputs(b, cmd_name_of_form(-1));
        else if (chance(50) && G.nq)
            bputs(b, G.q[rnd(G.nq)].name);
        else if (chance(60) && G.no)
            bputs(b, G.o[rnd(G.no)].name);
        else {
            static const char *const w[] = {"m", "kg", "s", "ON", "OFF", "BodyXYZ", "undeclared", "t", "pi", "x"};
            bputs(b, w[rnd(10)]);
        }
    } else if (!strcmp(t, "VNAME")) bprintf(b, "%s%c>", G.o[rnd(G.no)].name, "xyz"[rnd(3)]);
    else if (!strcmp(t, "DNAME")) bputs(b, "I_B1_B1cm>>");
    else if (!strcmp(t, "KEYWORD")) {
        for (int tries = 0; tries < 100; tries++) {
            Cmd *c = &cmds[rnd(ncmd)];
            if (c->form == F_STMT && strcasecmp(c->name, "ODE") && strcasecmp(c->name, "Save") && strcasecmp(c->name, "Quit")) {
                bputs(b, c->name);
                break;
            }
        }
        bputc(b, ' ');
    } else if (!strcmp(t, "KODE")) bputs(b, "ODE");
    else if (!strcmp(t, "KSAVE")) bputs(b, "Save ");
    else if (!strcmp(t, "KQUIT")) bputs(b, "Quit");
    else if (!strcmp(t, "QUOTES")) bputs(b, rnd(3) == 0 ? "''" : "'");
    else if (!strcmp(t, "CASSIGN")) { static const char *const c[] = {" += ", " -= ", " *= ", " /= "}; bputs(b, c[rnd(4)]); }
    else if (!strcmp(t, "ZEROVEC")) bputs(b, "0>");
    else if (!strcmp(t, "ZERODYAD")) bputs(b, "0>>");
    else if (!strcmp(t, "UNITDYAD")) bputs(b, "1>>");
    else if (!strcmp(t, "SEMI") || !strcmp(t, "ROWSEP")) bputs(b, "; ");
    else if (!strcmp(t, "ASSIGN2")) bputs(b, " := ");
    else if (!strcmp(t, "DOT")) bputc(b, '.');
    else if (!strcmp(t, "LEXERR")) bputc(b, "$#?@\\\""[rnd(6)]);
    else if (!strcmp(t, "EOL")) ;
    else bputs(b, t);
}

/* a random derivation of sym, depth levels at most before the shortest alternatives */
static void derive(Buf *b, const char *sym, int depth, const char *next)
{
    Rule *r = find_rule(sym);
    if (!r) {
        terminal(b, sym, next);
        return;
    }
    int cand[64], nc = 0;
    for (int i = 0; i < r->nalt && nc < 64; i++) {
        int h = alt_height(&r->alt[i]);
        if (h == INT_MAX)
            continue;
        if (depth > 0 || h <= r->height)
            cand[nc++] = i;
    }
    if (!nc)
        return;
    GAlt *a = &r->alt[cand[rnd(nc)]];
    for (int i = 0; i < a->n; i++) {
        if (i && (a->sym[i][0] == '\'' ? strchr("+-*/=", a->sym[i][1]) != NULL : 0))
            bputc(b, ' ');
        derive(b, a->sym[i], depth - 1, i + 1 < a->n ? a->sym[i + 1] : NULL);
        if (a->sym[i][0] == '\'' && strchr("+-*/=", a->sym[i][1]) && i + 1 < a->n)
            bputc(b, ' ');
        else if (!find_rule(a->sym[i]) && i + 1 < a->n && a->sym[i][0] != '\'' && strcmp(a->sym[i], "DOT") &&
                 a->sym[i + 1][0] != '\'' && strcmp(a->sym[i + 1], "QUOTES") && strcmp(a->sym[i + 1], "DOT"))
            bputc(b, ' ');
    }
}

static char *grammar_stmt(void)
{
    if (!nrule)
        return xstrdup("x = 1 +");
    Buf b = {0};
    derive(&b, find_rule("stmt") ? "stmt" : rules[0].name, rin(2, 7), NULL);
    return btake(&b);
}
/* }==== */

/* {==== the model: the prelude ==== */
static int nbody, npart, nframe;

static void prelude(void)
{
    G.role = R_PRELUDE;
    Buf b = {0};
    add_o("N", O_NEWT, -1);
    add_o("No", O_POINT, 0);
    G.o[1].velknown = 1;
    add_line(chance(80) ? "NewtonianFrame N" : "Newtonian N");

    nbody = rin(0, 3);
    npart = rin(nbody ? 0 : 1, 3);
    nframe = rin(0, 2);
    if (nbody) {
        bputs(&b, nbody > 1 && chance(30) ? "RigidBodies " : "RigidBody ");
        for (int i = 1; i <= nbody; i++) {
            char *nm = sprintf_new("B%d", i);
            bprintf(&b, "%s%s", i > 1 ? ", " : "", nm);
            int f = add_o(nm, O_BODY, -1);
            char *o = sprintf_new("B%do", i), *cm = sprintf_new("B%dcm", i);
            add_o(o, O_POINT, f);
            add_o(cm, O_POINT, f);
            free(nm); free(o); free(cm);
        }
        add_buf(&b);
    }
    if (npart) {
        bputs(&b, "Particle ");
        for (int i = 1; i <= npart; i++) {
            char *nm = sprintf_new("Q%d", i);
            bprintf(&b, "%s%s", i > 1 ? ", " : "", nm);
            add_o(nm, O_PARTICLE, -1);
            free(nm);
        }
        add_buf(&b);
    }
    if (nframe) {
        bputs(&b, "RigidFrame ");
        for (int i = 1; i <= nframe; i++) {
            char *nm = sprintf_new("A%d", i);
            bprintf(&b, "%s%s", i > 1 ? ", " : "", nm);
            int f = add_o(nm, O_FRAME, -1);
            char *o = sprintf_new("A%do", i);
            add_o(o, O_POINT, f);
            free(nm); free(o);
        }
        add_buf(&b);
    }
    /* points fixed in N */
    if (chance(50)) {
        int p = add_o("P1", O_POINT, 0);
        G.o[p].velknown = 1;
        add_line(chance(50) ? "Point P1(N)" : "Points P1( N )");
    }

    /* constants: the base ones (any dimension is a product of them), then named ones */
    if (G.units)
        add_line("Constant m0 = 1 kg, L0 = 1 m, T0 = 1 s");
    else
        add_line("Constant m0 = 1, L0 = 1, T0 = 1");
    if (find_obj("P1") >= 0)
        add_line("P1.Translate(No, L0*Nx> - 0.5*L0*Ny>)");
    add_q("m0", Q_CONST, TY_S, DM);
    add_q("L0", Q_CONST, TY_S, DL);
    add_q("T0", Q_CONST, TY_S, DT);
    static const struct { const char *name; Dim d; const char *val; } cs[] = {
        {"g", {0, 1, -2}, "9.81"}, {"Len", {0, 1, 0}, "0.5"}, {"k", {1, 0, -2}, "10"}, {"bd", {1, 0, -1}, "0.3"},
        {"ratio", {0, 0, 0}, "2"}, {"w0", {0, 0, -1}, "3"}, {"F0", {1, 1, -2}, "1.5"}, {"Tq", {1, 2, -2}, "0.2"},
        {"th0", {0, 0, 0}, "0.3"}, {"v0", {0, 1, -1}, "0.7"}};
    bputs(&b, "Constant ");
    int nc = 0;
    for (size_t i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        if (!chance(70))
            continue;
        bprintf(&b, "%s%s = ", nc++ ? ", " : "", cs[i].name);
        value_unit(&b, cs[i].d, cs[i].val);
        add_q(cs[i].name, Q_CONST, TY_S, cs[i].d);
    }
    if (nc)
        add_buf(&b);
    if (!find_q("g")) {
        if (G.units)
            add_line("Constant g = 9.8 m/s^2");
        else
            add_line("Constant g = 9.8");
        add_q("g", Q_CONST, TY_S, DACC);
    }
    if (chance(30)) {
        /* an expression constant */
        add_line(G.units ? "Constant wn = sqrt(g/L0)" : "Constant wn = sqrt(g/L0)");
        add_q("wn", Q_CONST, TY_S, dim(0, 0, -1));
    }

    /* variables: one coordinate per body and particle, and some of order 1 */
    bputs(&b, "Variable ");
    int nv = 0;
    for (int i = 1; i <= nbody; i++) {
        char *nm = sprintf_new("qB%d", i);
        bprintf(&b, "%s%s''", nv++ ? ", " : "", nm);
        Qty *q = add_q(nm, Q_VAR, TY_S, D0);
        q->order = 2;
        q->dof = 1;
        q->output = 1;
        free(nm);
    }
    for (int i = 1; i <= npart; i++) {
        char *nm = sprintf_new("xQ%d", i);
        bprintf(&b, "%s%s''", nv++ ? ", " : "", nm);
        Qty *q = add_q(nm, Q_VAR, TY_S, DL);
        q->order = 2;
        q->dof = 1;
        q->output = 1;
        free(nm);
    }
    int nextra = rin(0, 2);
    for (int i = 1; i <= nextra; i++) {
        char *nm = sprintf_new("y%d", i);
        bprintf(&b, "%s%s'", nv++ ? ", " : "", nm);
        Qty *q = add_q(nm, Q_VAR, TY_S, D0);
        q->order = 1;
        q->output = 1;
        free(nm);
    }
    add_buf(&b);
    if (chance(30)) {
        add_line("Specified Fs");
        if (!G.units)
            add_line("Fs = 0.5*sin(3*t)");
        else if (find_q("F0") && find_q("w0"))
            add_line("Fs = F0*sin(w0*t)");
        else
            add_line("Fs = m0*L0/T0^2*sin(t/T0)");
        add_q("Fs", Q_SPEC, TY_S, DFORCE);
    }

    /* masses and inertias */
    for (int i = 0; i < G.no; i++) {
        Obj *o = &G.o[i];
        if (o->cls == O_PARTICLE) {
            char *m = sprintf_new("m%s", o->name);
            bprintf(&b, "%s.SetMass(%s = ", o->name, m);
            value_unit(&b, DM, num_pos());
            bputc(&b, ')');
            add_buf(&b);
            add_q(m, Q_CONST, TY_S, DM);
            o->massset = 1;
            free(m);
        } else if (o->cls == O_BODY) {
            char *m = sprintf_new("m%s", o->name), *ii = sprintf_new("I%s", o->name);
            int form = rnd(4);
            if (form == 0) {
                bprintf(&b, "%s.SetMassInertia(%s = ", o->name, m);
                value_unit(&b, DM, num_pos());
                bprintf(&b, ", %s = ", ii);
                value_unit(&b, DINERTIA, "0.1");
                bprintf(&b, ", 2*%s, 3*%s)", ii, ii);
            } else {
                bprintf(&b, "%s.SetMass(%s = ", o->name, m);
                value_unit(&b, DM, num_pos());
                bputc(&b, ')');
                add_buf(&b);
                if (form == 1) {
                    bprintf(&b, "%s.SetInertia(%scm, %s = ", o->name, o->name, ii);
                    value_unit(&b, DINERTIA, "0.2");
                    bprintf(&b, ", %s, 1.5*%s)", ii, ii);
                } else if (form == 2) {
                    bprintf(&b, "%s.SetInertia(%scm, %s = ", o->name, o->name, ii);
                    value_unit(&b, DINERTIA, "0.3");
                    bprintf(&b, ", 2*%s, 2.5*%s, 0.01*%s, 0, -0.02*%s)", ii, ii, ii, ii);
                } else {
                    bprintf(&b, "%s.SetInertia(%scm, %s*(%sx>*%sx> + 2*%sy>*%sy> + 3*%sz>*%sz>))", o->name, o->name, "m0*L0^2",
                            o->name, o->name, o->name, o->name, o->name, o->name);
                }
            }
            add_buf(&b);
            add_q(m, Q_CONST, TY_S, DM);
            if (form != 3)
                add_q(ii, Q_CONST, TY_S, DINERTIA);
            o->massset = 1;
            o->inertia = 1;
            free(m);
            free(ii);
        }
    }

    /* orientation: massless frames by constant angles or by time, bodies by their coordinate */
    for (int i = 0; i < G.no; i++) {
        Obj *o = &G.o[i];
        if (o->cls != O_FRAME)
            continue;
        int parent = pick_obj(t_oframe);
        const char *ax = (const char *[]){"X", "Y", "Z"}[rnd(3)];
        if (chance(50))
            add_linef("%s.Rotate%s(%s, %s)", o->name, ax, G.o[parent].name, find_q("th0") ? "th0" : "0.3");
        else
            add_linef("%s.Rotate%s(%s, %s)", o->name, ax, G.o[parent].name, "0.2*t/T0");
        o->oriented = 1;
    }
    int prevbody = -1;
    for (int i = 0; i < G.no; i++) {
        Obj *o = &G.o[i];
        if (o->cls != O_BODY)
            continue;
        int parent = prevbody >= 0 && chance(60) ? prevbody : pick_obj(t_oframe);
        char *q = sprintf_new("q%s", o->name);
        const char *ax = (const char *[]){"X", "Y", "Z"}[rnd(3)];
        switch (rnd(5)) {
        case 0: add_linef("%s.RotatePositive%s(%s, %s)", o->name, ax, G.o[parent].name, q); break;
        case 1: add_linef("%s.RotateNegative%s(%s, %s)", o->name, ax, G.o[parent].name, q); break;
        case 2: add_linef("%s.Rotate(%s, Body%s, %s)", o->name, G.o[parent].name, ax, q); break;
        default: add_linef("%s.Rotate%s(%s, %s)", o->name, ax, G.o[parent].name, q); break;
        }
        o->oriented = 1;
        /* the mass centre: from the previous body's, or from No */
        const char *from = prevbody >= 0 ? G.o[prevbody + 2].name : kpoint();
        add_linef("%scm.Translate(%s, %s*%sx>)", o->name, from, find_q("Len") ? "Len" : "L0", o->name);
        G.o[i + 2].velknown = 1;            /* Bcm */
        if (chance(50)) {
            if (chance(50))
                add_linef("%so.Translate(%scm, 0>)", o->name, o->name);
            else
                add_linef("%so.Translate(%scm, -0.1*L0*%sx>)", o->name, o->name, o->name);
            G.o[i + 1].velknown = 1;        /* Bo */
        }
        prevbody = i;
        free(q);
    }
    for (int i = 0; i < G.no; i++) {
        Obj *o = &G.o[i];
        if (o->cls != O_PARTICLE)
            continue;
        const char *from = kpoint();
        const char *f = oframe();
        char *x = sprintf_new("x%s", o->name);
        add_linef("%s.Translate(%s, %s*%sx> + %s*%sy>)", o->name, from, x, f, find_q("Len") ? "Len" : "L0", oframe());
        o->velknown = 1;
        free(x);
    }

    /* the initial values, in units */
    bputs(&b, "Input ");
    int ni = 0;
    for (int i = 0; i < G.nq; i++) {
        Qty *q = &G.q[i];
        if (q->cls != Q_VAR)
            continue;
        for (int k = 0; k < q->order; k++) {
            bprintf(&b, "%s%s", ni++ ? ", " : "", q->name);
            for (int j = 0; j < k; j++)
                bputc(&b, '\'');
            bputs(&b, " = ");
            if (dzero(q->dim) && k == 0 && G.units && chance(50))
                bprintf(&b, "%d deg", rin(-30, 30));
            else
                value_unit(&b, dpowt(q->dim, k), k == 0 ? "0.1" : chance(50) ? "0" : "0.2");
        }
    }
    add_buf(&b);
}
/* }==== */

/* {==== the middle: statements that use the model ==== */
static void st_assign_scalar(void)
{
    Dim d = rand_dim();
    char *nm = fresh("s");
    char *e = scalar_text(d, rin(0, 4));
    add_linef("%s %s %s", nm, chance(90) ? "=" : ":=", e);
    add_output_q(nm, d);
    free(nm);
    free(e);
}

/* vN> = a vector (and at times a component of it as an Output candidate), or dyN>> = a dyadic */
static void st_assign_tensor(int ty)
{
    Dim d = rand_dim();
    Buf b = {0};
    char *nm = fresh(ty == TY_V ? "v" : "dy");
    bprintf(&b, "%s%s = ", nm, ty == TY_V ? ">" : ">>");
    if (ty == TY_V)
        gen_vector(&b, d, rin(0, 3));
    else
        gen_dyadic(&b, d, rin(0, 2));
    add_buf(&b);
    add_q(nm, Q_NAME, ty, d);
    if (ty == TY_V && chance(50)) {
        char *s = fresh("s");
        add_linef("%s = Dot(%s>, %s%c>)", s, nm, oframe(), "xyz"[rnd(3)]);
        add_output_q(s, d);
        free(s);
    }
    free(nm);
}

static void st_expr(void)
{
    Buf b = {0};
    Dim d = rand_dim();
    switch (rnd(3)) {
    case 0: gen_vector(&b, d, rin(0, 3)); break;
    default: gen_scalar(&b, d, rin(0, 3)); break;
    }
    add_buf(&b);
}

static void st_echo(void)
{
    Buf b = {0};
    int n = rsize(1000);
    bputs(&b, "Echo(");
    for (int i = 0; i < n; i++) {
        if (i)
            bputs(&b, ", ");
        gen_arg(&b, (int[]){KD_SCALAR, KD_VECTOR, KD_DYADIC, KD_MATRIX, KD_ARRAY}[rnd(5)], n > 50 ? 0 : rin(0, 2));
    }
    bputc(&b, ')');
    add_buf(&b);
}

/* max(a1, ..., an): n from 2 to 1000, with 64, 65 and 1000 now and then */
static void st_minmax(void)
{
    static const int special[] = {2, 63, 64, 65, 66, 128, 1000};
    int n = chance(30) ? special[rnd(7)] : rsize(1000);
    if (n < 2)
        n = 2;
    Dim d = rand_dim();
    Buf b = {0};
    char *nm = fresh("s");
    bprintf(&b, "%s = %s(", nm, chance(50) ? "max" : "min");
    for (int i = 0; i < n; i++) {
        if (i)
            bputs(&b, ", ");
        gen_scalar(&b, d, n > 30 ? 0 : 1);
    }
    bputc(&b, ')');
    add_buf(&b);
    add_output_q(nm, d);
    free(nm);
}

/* a matrix literal up to 100 x 100, and uses of it */
static void st_matrix(void)
{
    int big = chance(10);
    int r = big ? rin(1, 100) : rin(1, 4), c = big ? rin(1, 100) : rin(1, 4);
    if (chance(3))
        r = c = 100;
    Dim d = chance(50) ? rand_dim() : D0;
    Buf b = {0};
    char *nm = fresh("M");
    bprintf(&b, "%s = ", nm);
    gen_matrix_literal(&b, r, c, d, 1);
    add_buf(&b);
    Qty *q = add_q(nm, Q_NAME, c == 1 ? TY_A : TY_M, d);
    q->rows = r;
    q->cols = c;
    if (chance(50)) {
        char *s = fresh("s");
        if (c == 1)
            add_linef("%s = %s[%d]", s, nm, rin(1, r));
        else
            add_linef("%s = %s[%d,%d]", s, nm, rin(1, r), rin(1, c));
        Qty *e = add_q(s, Q_NAME, TY_S, d);
        e->output = 1;
        free(s);
    }
    if (chance(30) && r == c && r <= 3 && table_has("GetTranspose", F_FUNC)) {
        char *m2 = fresh("M");
        add_linef("%s = %s*%s + 2*%s", m2, nm, nm, nm);
        Qty *e = add_q(m2, Q_NAME, TY_M, dmul(d, d));
        e->rows = e->cols = r;
        e->usable = deq(d, D0);
        free(m2);
    }
    free(nm);
}

/* Constant h{1:n}, n up to 10000 (the limit of language.md 0.12), and a use of two of them */
static void st_range(void)
{
    int n = chance(5) ? 10000 : rsize(10000);
    char *nm = fresh("h");
    char *un = sprintf_new("%s_", nm);
    free(nm);
    nm = un;
    int kind = rnd(3);
    if (kind == 2) {
        add_linef("Specified %s{%d}", nm, n);
        free(nm);
        return;
    }
    int lo = chance(70) ? 1 : rin(1, n);
    add_linef("Constant %s{%d:%d}", nm, lo, n);
    int a = rin(lo, n), c = rin(lo, n);
    char *s = fresh("s");
    add_linef("%s = %s%d*T0 + %s%d*T0", s, nm, a, nm, c);
    Buf b = {0};
    bprintf(&b, "Input %s%d = ", nm, a);
    value_unit(&b, D0, "0.5");
    if (c != a) {
        bprintf(&b, ", %s%d = ", nm, c);
        value_unit(&b, D0, "1.5");
    }
    add_buf(&b);
    add_output_q(s, DT);
    (void)kind;
    free(s);
    free(nm);
}

static void st_constant(void)
{
    Dim d = rand_dim();
    char *nm = fresh("c");
    Buf b = {0};
    int form = rnd(4);
    if (form == 0) {
        bprintf(&b, "Constant %s = ", nm);
        value_unit(&b, d, num_pos());
    } else if (form == 1) {
        /* an expression constant */
        int save = G.lm;
        G.lm = LM_CONST;
        bprintf(&b, "Constant %s = ", nm);
        gen_scalar(&b, d, rin(0, 2));
        G.lm = save;
    } else if (form == 2) {
        bprintf(&b, "Constant %s+ = ", nm);
        value_unit(&b, d, num_pos());
    } else {
        bprintf(&b, "Constant %s", nm);
        add_buf(&b);
        bprintf(&b, "Input %s = ", nm);
        value_unit(&b, d, num_pos());
    }
    add_buf(&b);
    add_q(nm, Q_CONST, TY_S, d);
    free(nm);
}

static void st_setting(void)
{
    int n = 0;
    for (int i = 0; i < ncmd; i++)
        n += cmds[i].tag == T_SETTING || cmds[i].tag == T_IGNORED;
    if (!n)
        return;
    int k = rnd(n);
    for (int i = 0; i < ncmd; i++)
        if ((cmds[i].tag == T_SETTING || cmds[i].tag == T_IGNORED) && k-- == 0) {
            Cmd *c = &cmds[i];
            if (c->tag == T_IGNORED && chance(30) && strcasecmp(c->name, "Help"))
                add_linef("%s %s", c->name, chance(50) ? "Homework3" : "C:\\work\\hw");
            else if (c->tag == T_SETTING)
                add_linef("%s(%s)", c->name, chance(50) ? "ON" : chance(50) ? "OFF" : "100");
            else
                add_linef("%s()", c->name);
            return;
        }
}

/* an expression nested d levels deep (up to the limit of 10000, language.md 0.12) */
static void nested(Buf *b, int levels, int form)
{
    static const char *const open[] = {"(", "-(", "sin(", "abs(", "(1 + ", "[", "Explicit(", "max(1, ", "x^"};
    static const char *const close[] = {")", ")", ")", ")", ")", "]", ")", ")", ""};
    (void)close;
    for (int i = 0; i < levels; i++)
        bputs(b, open[form]);
    bputs(b, form == 8 ? "x" : "x");
    for (int i = 0; i < levels; i++)
        bputs(b, close[form]);
}

static void st_deep(int past_limit)
{
    int levels = past_limit ? 10000 + rsize(200) : chance(10) ? 10000 : chance(20) ? 9999 : rsize(10000);
    int form = rnd(9);
    if (!past_limit && (form == 5 || form == 8) && levels > 2000)
        levels = rsize(2000);
    Buf b = {0};
    char *nm = fresh("s");
    char *x = fresh("xd");
    if (G.units)
        add_linef("Constant %s = 0.5 noUnits", x);
    else
        add_linef("Constant %s = 0.5", x);
    add_q(x, Q_CONST, TY_S, D0);
    bprintf(&b, "%s = ", nm);
    size_t at = b.n;
    nested(&b, levels, form);
    /* the innermost x is the constant */
    char *s = btake(&b);
    Buf o = {0};
    for (char *p = s; *p; p++) {
        if (*p == 'x' && (p == s || !isalnum((unsigned char)p[-1])) && !isalnum((unsigned char)p[1]) && p[1] != '>' &&
            (size_t)(p - s) >= at)
            bputs(&o, x);
        else
            bputc(&o, *p);
    }
    add_line(o.s);
    free(btake(&o));
    free(s);
    Qty *q = add_q(nm, Q_NAME, form == 5 ? TY_M : TY_S, D0);
    q->rows = q->cols = 1;
    q->usable = 0;
    q->output = form != 5 && levels < 2000;
    free(nm);
    free(x);
}

/* a point with a known velocity other than the massive object m (its mass centre for a body) */
static const char *other_point(int m)
{
    const char *self = G.o[m].cls == O_BODY ? G.o[m + 2].name : G.o[m].name;
    for (int tries = 0; tries < 10; tries++) {
        const char *p = kpoint();
        if (strcasecmp(p, self))
            return p;
    }
    return strcasecmp(self, "No") ? "No" : G.o[1].name;
}

static void st_force(void)
{
    int m = pick_obj(t_massive);
    if (m < 0)
        return;
    Obj *o = &G.o[m];
    Buf b = {0};
    int save = G.lm;
    G.lm = LM_TAIL;             /* a force of the states and time */
    switch (rnd(5)) {
    case 0:
        bprintf(&b, "%s.AddForce(", o->name);
        if (chance(40) && o->cls == O_PARTICLE)
            bprintf(&b, "%s, ", other_point(m));
        gen_vector(&b, DFORCE, rin(0, 2));
        bputc(&b, ')');
        break;
    case 1:
        if (o->cls == O_BODY) {
            bprintf(&b, "%s.AddTorque(", o->name);
            if (chance(40))
                bprintf(&b, "%s, ", oframe());
            gen_vector(&b, DTORQUE, rin(0, 2));
            bputc(&b, ')');
            break;
        }
        /* fall through */
    case 2:
        bprintf(&b, "%s.AddForceSpring(%s, ", o->cls == O_BODY ? G.o[m + 2].name : o->name, other_point(m));
        gen_pos(&b, DSTIFF, 0);
        if (chance(50)) {
            bputs(&b, ", ");
            gen_pos(&b, DL, 0);
        }
        bputc(&b, ')');
        break;
    case 3:
        bprintf(&b, "%s.AddForceDamper(%s, ", o->cls == O_BODY ? G.o[m + 2].name : o->name, other_point(m));
        gen_pos(&b, DDAMP, 0);
        bputc(&b, ')');
        break;
    default:
        bprintf(&b, "%s.AddForceGravity(", chance(50) ? "System" : o->name);
        gen_vector(&b, DACC, 1);
        bputc(&b, ')');
        break;
    }
    G.lm = save;
    add_buf(&b);
}

static void st_solve(void)
{
    char *z = fresh("z");
    add_linef("Variable %s", z);
    Dim d = rand_dim();
    if (chance(70) || !table_has("Solve", F_STMT)) {
        /* linear: k*z - expr */
        char *e = scalar_text(d, rin(0, 3));
        add_linef("Solve(%s*(%s) - (%s), %s)", "2", z, e, z);
        free(e);
    } else {
        /* numeric, with a guess */
        add_linef("Solve(%s^2 - 2, %s = 1)", z, z);
        d = D0;
    }
    Qty *q = add_q(z, Q_VAR, TY_S, d);
    q->defined = 0;
    q->output = 1;
    q->usable = 0;      /* its dimension comes from the equation only */
    free(z);
}

/* a new frame and an orientation (the commands that orient or set angular velocities); the
 * angles hold constants, coordinates and t only */
static void st_frame(const char *cmd)
{
    char *f = fresh("Rf");
    add_linef("RigidFrame %s", f);
    int o = add_o(f, O_FRAME, -1);
    char *fo = sprintf_new("%so", f);
    add_o(fo, O_POINT, o);
    const char *parent = oframe();
    Buf b = {0};
    static const char *const rot[] = {"RotateX", "RotateY", "RotateZ", "RotateNegativeZ", "RotatePositiveY", "Rotate",
                                      "SetRotationMatrixZ", "SetRotationMatrixX", "SetRotationMatrix"};
    if (!cmd)
        cmd = rot[rnd(9)];
    int save = G.lm;
    G.lm = LM_POS;
    int oriented = 1;
    if (!strcasecmp(cmd, "Rotate") || !strcasecmp(cmd, "SetRotationMatrix")) {
        static const char *const sq[] = {"BodyXYZ", "BodyZXZ", "SpaceXYZ", "BodyZYX", "SpaceZYX", "BodyYX", "BodyZ"};
        int k = rnd(7);
        bprintf(&b, "%s.%s(%s, %s", f, cmd, parent, sq[k]);
        int n = k == 5 ? 2 : k == 6 ? 1 : 3;
        for (int i = 0; i < n; i++) {
            bputs(&b, ", ");
            gen_scalar(&b, D0, 1);
        }
        bputc(&b, ')');
        oriented = !strcasecmp(cmd, "Rotate");
    } else if (!strncasecmp(cmd, "SetAngular", 10)) {
        G.lm = LM_TAIL;
        bprintf(&b, "%s.%s(%s, ", f, cmd, parent);
        gen_vector(&b, strstr(cmd, "Acceleration") && !strstr(cmd, "Velocity") ? dim(0, 0, -2) : dim(0, 0, -1), 1);
        bputc(&b, ')');
        oriented = 0;               /* an angular velocity alone: no orientation */
    } else if (!strncasecmp(cmd, "SetRotationMatrixODE", 20) || !strncasecmp(cmd, "SetEulerParameter", 17)) {
        G.lm = save;
        G.nln--;                    /* the declaration goes too */
        free(G.ln[G.nln].text);
        G.no -= 2;
        free(G.o[G.no].name);
        free(G.o[G.no + 1].name);
        free(f);
        free(fo);
        return;
    } else {
        bprintf(&b, "%s.%s(%s, ", f, cmd, parent);
        gen_scalar(&b, D0, rin(0, 2));
        bputc(&b, ')');
        /* SetRotationMatrix* sets no angular velocity: the frame stays out of kinematics */
        oriented = strncasecmp(cmd, "SetRotationMatrix", 17) != 0;
    }
    G.lm = save;
    add_buf(&b);
    G.o[o].oriented = oriented;
    free(f);
    free(fo);
}

/* a new point and a position or velocity: a point fixed in N or a body, located from a point
 * of that frame by a constant vector of its basis; or a free point, located by a position of
 * constants, coordinates and t */
static void st_point(const char *cmd)
{
    char *p = fresh("Pt");
    int fixed = -1;
    if (chance(40)) {
        fixed = chance(50) ? 0 : pick_obj(t_body);
        if (fixed < 0)
            fixed = 0;
    }
    if (fixed >= 0)
        add_linef("Point %s(%s)", p, G.o[fixed].name);
    else
        add_linef("Point %s%s", p, chance(50) ? "()" : "");
    int o = add_o(p, O_POINT, fixed);
    Buf b = {0};
    if (!cmd)
        cmd = (const char *[]){"Translate", "SetPosition", "SetPositionVelocity", "SetVelocity", "Translate"}[rnd(5)];
    int save = G.lm;
    if (!strncasecmp(cmd, "SetVelocity", 11) || !strcasecmp(cmd, "SetAcceleration")) {
        G.lm = LM_TAIL;
        bprintf(&b, "%s.%s(N, ", p, cmd);
        gen_vector(&b, strcasecmp(cmd, "SetAcceleration") ? DVEL : DACC, 1);
        bputc(&b, ')');
        G.lm = save;
        add_buf(&b);
        free(p);
        return;                     /* a velocity without a position: not a known point */
    }
    if (fixed >= 0) {
        const char *from = fixed == 0 ? "No" : G.o[fixed + 2].name;
        bprintf(&b, "%s.%s(%s, %s*L0*%s%c>)", p, cmd, from, num_pos(), G.o[fixed].name, "xyz"[rnd(3)]);
    } else {
        G.lm = LM_POS;
        bprintf(&b, "%s.%s(%s, ", p, cmd, kpoint());
        gen_vector(&b, DL, rin(0, 2));
        bputc(&b, ')');
        G.lm = save;
    }
    add_buf(&b);
    G.o[o].velknown = strcasecmp(cmd, "SetPosition") != 0;
    free(p);
}

/* a new particle with its mass and position: it joins the dynamics */
static void st_particle(void)
{
    char *p = fresh("Sp");
    add_linef("Particle %s", p);
    Buf b = {0};
    bprintf(&b, "%s.SetMass(", p);
    gen_arg(&b, KD_MASS, 0);
    bputc(&b, ')');
    add_buf(&b);
    int save = G.lm;
    G.lm = LM_POS;
    bprintf(&b, "%s.Translate(%s, ", p, kpoint());
    gen_vector(&b, DL, 1);
    bputc(&b, ')');
    G.lm = save;
    add_buf(&b);
    int o = add_o(p, O_PARTICLE, -1);
    G.o[o].massset = 1;
    G.o[o].velknown = 1;
    free(p);
}

static void st_array(void)
{
    char *nm = fresh("Ar");
    int n = rsize(50);
    Dim d = rand_dim();
    for (int i = 1; i <= n; i++) {
        char *e = scalar_text(d, rin(0, 2));
        add_linef("%s[%d] = %s", nm, i, e);
        free(e);
    }
    Qty *q = add_q(nm, Q_NAME, TY_A, d);
    q->rows = n;
    q->cols = 1;
    if (chance(50)) {
        char *s = fresh("s");
        add_linef("%s = %s[%d]", s, nm, rin(1, n));
        Qty *e = add_q(s, Q_NAME, TY_S, d);
        e->output = 1;
        free(s);
    }
    free(nm);
}

static void st_compound(void)
{
    int n = 0;
    for (int i = 0; i < G.nq; i++)
        n += G.q[i].cls == Q_NAME && G.q[i].ty == TY_S && G.q[i].usable;
    if (!n) {
        st_assign_scalar();
        return;
    }
    int k = rnd(n);
    for (int i = 0; i < G.nq; i++)
        if (G.q[i].cls == Q_NAME && G.q[i].ty == TY_S && G.q[i].usable && k-- == 0) {
            Qty *q = &G.q[i];
            int op = rnd(4);
            char *e = op < 2 ? scalar_text(q->dim, rin(0, 2)) : NULL;
            Buf b = {0};
            if (op >= 2)
                gen_pos(&b, D0, 1);
            add_linef("%s %s %s", q->name, (const char *[]){"+=", "-=", "*=", "/="}[op], e ? e : b.s);
            free(btake(&b));
            free(e);
            return;
        }
}

static void st_speeds(void)
{
    if (G.speeds_set)
        return;
    Buf b = {0};
    bputs(&b, chance(50) ? "SetGeneralizedSpeed(" : "SetGeneralizedSpeeds(");
    int n = 0;
    for (int i = 0; i < G.nq; i++)
        if (G.q[i].dof)
            bprintf(&b, "%s%s'", n++ ? ", " : "", G.q[i].name);
    bputc(&b, ')');
    if (n)
        add_buf(&b);
    G.speeds_set = 1;
}

/* a call of any CORE command or function of the table that changes nothing, with valid
 * arguments of the kinds the table gives; commands that change the model go to the
 * statements above that make new objects for them */
static int effect_of(const char *n)
{
    if (!strncasecmp(n, "Rotate", 6) || !strncasecmp(n, "SetRotationMatrix", 17) || !strncasecmp(n, "SetAngular", 10) ||
        !strncasecmp(n, "SetEulerParameter", 17))
        return 1;
    if (!strcasecmp(n, "Translate") || !strncasecmp(n, "SetPosition", 11) || !strncasecmp(n, "SetVelocity", 11) ||
        !strcasecmp(n, "SetAcceleration"))
        return 2;
    if (!strncasecmp(n, "SetMass", 7) || !strcasecmp(n, "SetInertia"))
        return 3;
    if (!strncasecmp(n, "AddForce", 8) || !strncasecmp(n, "AddTorque", 9))
        return 4;
    if (!strncasecmp(n, "SetGeneralized", 14))
        return 5;
    if (!strncasecmp(n, "Solve", 5) || !strcasecmp(n, "Constrain") || !strncasecmp(n, "SetDt", 5) ||
        !strncasecmp(n, "SetNoDt", 7) || !strcasecmp(n, "Animate"))
        return 6;
    return 0;
}

static const char *receiver_for(unsigned recv)
{
    int cand[5], n = 0;
    if (recv & RV_SYSTEM) cand[n++] = 0;
    if ((recv & RV_BODY) && pick_obj(t_body) >= 0) cand[n++] = 1;
    if ((recv & RV_FRAME) && pick_obj(t_oframe) >= 0) cand[n++] = 2;
    if ((recv & RV_PARTICLE) && pick_obj(t_particle) >= 0) cand[n++] = 3;
    if ((recv & RV_POINT)) cand[n++] = 4;
    if (!n)
        return NULL;
    switch (cand[rnd(n)]) {
    case 0: return "System";
    case 1: return G.o[pick_obj(t_body)].name;
    case 2: return oframe();
    case 3: return G.o[pick_obj(t_particle)].name;
    default: return kpoint();
    }
}

/* the kinds of a valid call's arguments, following ARGS: an optional one half the time, a
 * repeated one 1 to 3 times (now and then up to 1000); K+unit is K + KD_WITH_UNIT */
enum { KD_WITH_UNIT = 100 };
static int plan_call(const Cmd *c, int **out)
{
    int n = 0, cap = 0, *k = NULL;
    for (int i = 0; i < c->nargs; i++) {
        const Arg *a = &c->args[i];
        if (a->opt && chance(50))
            continue;
        const Alt *x = &a->alt[rnd(a->nalt)];
        int times = x->rep ? (chance(5) ? rsize(1000) : rin(1, 3)) : 1;
        for (int j = 0; j < times; j++)
            PUSH(k, n, cap, x->kd + (x->unit ? KD_WITH_UNIT : 0));
    }
    if (c->hi != INT_MAX && n > c->hi)
        n = c->hi;
    while (c->lo > 0 && n < c->lo) {
        int last = n ? k[n - 1] : KD_EXPR;
        PUSH(k, n, cap, last);
    }
    *out = k;
    return n;
}

/* the arguments of a valid call; what the kinds do not say (dimensions, the frame of a partial
 * velocity, SystemPotential, the names D and Factor take) comes from the command's name */
static void write_call(Buf *b, Cmd *c, const int *kinds, int nargs, int depth)
{
    int save = G.lm;
    arg_dim = rand_dim();
    /* trigonometric, hyperbolic, exponential and logarithmic functions take dimensionless
     * arguments (language.md 8) */
    if (c->form == F_FUNC && islower((unsigned char)c->name[0]) && strncmp(c->name, "atan2", 5) &&
        (strstr(c->name, "sin") || strstr(c->name, "cos") || strstr(c->name, "tan") || strstr(c->name, "exp") ||
         strstr(c->name, "log")))
        arg_dim = D0;
    if (!strncasecmp(c->name, "EvaluateToNumber", 16) || !strncasecmp(c->name, "EvaluateAtInput", 15))
        G.lm = LM_CONST;        /* values at compile time: the constants' (7.7) */
    for (int i = 0; i < nargs; i++) {
        if (i)
            bputs(b, ", ");
        int k = kinds[i], unit = k >= KD_WITH_UNIT;
        if (unit)
            k -= KD_WITH_UNIT;
        if (i == 0 && (!strcasecmp(c->name, "GetPartialVelocity") || !strcasecmp(c->name, "GetPartialAngularVelocity"))) {
            bputs(b, "N");
            continue;
        }
        if (i > 0 && (!strcasecmp(c->name, "D") || !strncasecmp(c->name, "Factor", 6)))
            k = KD_VAR;
        if (!strcasecmp(c->name, "Dot"))
            k = KD_VECTOR;
        if (!strncasecmp(c->name, "Dt", 2) && strlen(c->name) <= 4) {
            /* Dt(scalar), Dt(vector, frame), DtDt likewise */
            if (i == 0 && nargs == 2)
                k = KD_VECTOR;
            else if (i == 0)
                k = KD_SCALAR;
            else
                k = KD_FRAME;
        }
        /* velocities in another frame A need a point of A whose velocity is known: N */
        if (k == KD_FRAME && c->form == F_METHOD && (strstr(c->name, "Velocity") || strstr(c->name, "Acceleration") ||
                                                     strstr(c->name, "Speed"))) {
            bputs(b, "N");
            continue;
        }
        if ((k == KD_NAMEVALUE || i == 0) && !strcasecmp(c->name, "GetDynamicsLagrange")) {
            bputs(b, "SystemPotential = ");
            G.lm = LM_POS;
            gen_scalar(b, DENERGY, 1);
            continue;
        }
        if (k == KD_VECTOR && !strcasecmp(c->name, "GetForceGravityPotentialEnergy")) {
            gen_vector(b, DACC, depth);
            continue;
        }
        if (unit && chance(50) && (k == KD_SCALAR || k == KD_EXPR)) {
            value_unit(b, arg_dim, num_pos());
            continue;
        }
        gen_arg(b, k, depth);
    }
    G.lm = save;
}

/* Does the command give a scalar (so that `r = CALL` is a scalar name)? */
static int scalar_result(const char *n)
{
    static const char *const w[] = {"Mass", "Energy", "Magnitude", "Distance", "Speed", "AngleBetween", "Power"};
    for (size_t i = 0; i < sizeof w / sizeof w[0]; i++)
        if (strstr(n, w[i]))
            return 1;
    return !strcasecmp(n, "Dot") || !strcasecmp(n, "sqrt") || !strcasecmp(n, "Squared");
}

static void st_call(void)
{
    Cmd *c = NULL;
    for (int tries = 0; tries < 50 && !c; tries++) {
        Cmd *t = &cmds[rnd(ncmd)];
        if (t->tag == T_CORE && t->form != F_STMT && t->form != F_KEYWORD)
            c = t;
    }
    if (!c)
        return;
    switch (effect_of(c->name)) {
    case 1: st_frame(c->name); return;
    case 2: st_point(c->name); return;
    case 3: st_particle(); return;
    case 4: st_force(); return;
    case 5: st_speeds(); return;
    case 6: st_solve(); return;
    default: break;
    }
    int *kinds = NULL;
    int nargs = plan_call(c, &kinds);
    Buf b = {0};
    int assign = scalar_result(c->name) && chance(70);
    char *nm = assign ? fresh("r") : NULL;
    if (assign)
        bprintf(&b, "%s = ", nm);
    if (c->form == F_METHOD) {
        const char *r = receiver_for(c->recv);
        if (!r) {
            free(nm);
            free(btake(&b));
            free(kinds);
            return;
        }
        bprintf(&b, "%s.%s(", r, c->name);
    } else
        bprintf(&b, "%s(", c->name);
    write_call(&b, c, kinds, nargs, nargs > 20 ? 0 : rin(0, 2));
    free(kinds);
    bputc(&b, ')');
    add_buf(&b);
    if (assign) {
        /* a scalar of a dimension not tracked: an Output column, not a leaf */
        Qty *q = add_q(nm, Q_NAME, TY_S, D0);
        q->usable = 0;
        q->output = 1;
        free(nm);
    }
}

/* Animate(N, No, points): the points located from No (a frame or body, and Animate without a
 * list, would need the position of its origin) */
static void st_animate(void)
{
    Buf b = {0};
    bprintf(&b, "Animate(N, No");
    int n = rin(1, 3);
    for (int i = 0; i < n; i++) {
        int k = pick_obj(t_kpoint);
        bprintf(&b, ", %s", G.o[k > 1 ? k : 1].name);
    }
    bputc(&b, ')');
    add_buf(&b);
}

/* wrappers: a statement continued on the next line with `&`, two on one line, a comment */
static void wrap_last(void)
{
    if (!G.nln)
        return;
    Line *l = &G.ln[G.nln - 1];
    int r = rnd(10);
    if (r == 0) {
        /* break after a comma or an operator outside a name, with `&` */
        size_t n = strlen(l->text);
        if (n < 10)
            return;
        for (int tries = 0; tries < 20; tries++) {
            size_t at = (size_t)rin(3, (int)n - 2);
            if (l->text[at] == ' ' && strchr(",+-*", l->text[at - 1])) {
                char *t = sprintf_new("%.*s &\n    %s", (int)at, l->text, l->text + at + 1);
                free(l->text);
                l->text = t;
                return;
            }
        }
    } else if (r == 1) {
        char *t = sprintf_new("%s   %% %s", l->text, chance(50) ? "a comment" : "ünïcode comment & ;");
        free(l->text);
        l->text = t;
    } else if (r == 2 && G.nln >= 2 && G.ln[G.nln - 2].role == R_MIDDLE && !strchr(G.ln[G.nln - 2].text, '%') &&
               !strchr(G.ln[G.nln - 2].text, '&')) {
        char *t = sprintf_new("%s%s %s", G.ln[G.nln - 2].text, chance(50) ? ";" : ";  ", l->text);
        free(G.ln[G.nln - 2].text);
        free(l->text);
        G.nln--;
        G.ln[G.nln - 1].text = t;
    } else if (r == 3 && !strchr(l->text, '%')) {
        char *t = sprintf_new("%s;", l->text);
        free(l->text);
        l->text = t;
    }
}

static void middle(int count)
{
    G.role = R_MIDDLE;
    static const int w[] = {30, 10, 3, 5, 4, 25, 3, 4, 2, 3, 2, 1, 3, 2, 4, 4, 1, 2, 2, 1, 1};
    enum { NW = sizeof w / sizeof w[0] };
    for (int i = 0; i < count; i++) {
        switch (pick_weighted(w, NW)) {
        case 0: st_assign_scalar(); break;
        case 1: st_assign_tensor(TY_V); break;
        case 2: st_assign_tensor(TY_D); break;
        case 3: st_expr(); break;
        case 4: st_echo(); break;
        case 5: st_call(); break;
        case 6: st_minmax(); break;
        case 7: st_matrix(); break;
        case 8: st_range(); break;
        case 9: st_constant(); break;
        case 10: st_setting(); break;
        case 11: st_deep(0); break;
        case 12: st_force(); break;
        case 13: st_solve(); break;
        case 14: st_frame(NULL); break;
        case 15: st_point(NULL); break;
        case 16: st_particle(); break;
        case 17: st_array(); break;
        case 18: st_compound(); break;
        case 19: st_speeds(); break;
        default: st_animate(); break;
        }
        wrap_last();
    }
}
/* }==== */

/* {==== the tail: forces, equations of motion, Input, Output, ODE ==== */
static void tail(const char *progname)
{
    G.role = R_TAIL;
    G.lm = LM_TAIL;
    Buf b = {0};
    int nm = 0;
    for (int i = 0; i < G.no; i++)
        nm += G.o[i].massset;
    if (nm && chance(70))
        add_line("System.AddForceGravity(-g*Ny>)");
    /* the equations of the variables of order 1 (not coordinates) */
    for (int i = 0; i < G.nq; i++) {
        Qty *q = &G.q[i];
        if (q->cls != Q_VAR || q->dof || q->order != 1 || q->defined >= 0)
            continue;
        bprintf(&b, "%s' = -%s/T0", q->name, q->name);
        if (chance(70)) {
            bputs(&b, " + 0.01*(");
            gen_scalar(&b, dim(0, 0, -1), rin(0, 2));
            bputs(&b, ")");
        }
        add_buf(&b);
        q->defined = 1;
    }
    int ndof = 0;
    for (int i = 0; i < G.nq; i++)
        ndof += G.q[i].dof;
    int style = rnd(10);
    int odeform = 0;
    if (!nm)
        style = 9;
    if (style < 4 || (style < 7 && G.speeds_set)) {
        add_line(chance(80) ? "Dyn = System.GetDynamicsKane()" : "Dyn = System.GetKaneDynamics()");
        if (chance(30))
            odeform = 1;
        else {
            bputs(&b, "Solve(Dyn");
            for (int i = 0; i < G.nq; i++)
                if (G.q[i].dof)
                    bprintf(&b, ", %s''", G.q[i].name);
            bputc(&b, ')');
            add_buf(&b);
        }
    } else if (style < 7) {
        add_line(chance(70) ? "Dyn = System.GetDynamicsLagrange()" : "Dyn = GetDynamicsLagrange()");
        bputs(&b, "Solve(Dyn");
        for (int i = 0; i < G.nq; i++)
            if (G.q[i].dof)
                bprintf(&b, ", %s''", G.q[i].name);
        bputc(&b, ')');
        add_buf(&b);
    } else {
        /* the equations written out: q'' = -w^2*q + a small term of the middle's quantities */
        for (int i = 0; i < G.nq; i++) {
            Qty *q = &G.q[i];
            if (!q->dof)
                continue;
            bprintf(&b, "%s'' = -%s/T0^2", q->name, q->name);
            if (chance(70)) {
                bputs(&b, " + 0.01*(");
                gen_scalar(&b, dpowt(q->dim, 2), rin(0, 2));
                bputc(&b, ')');
            }
            add_buf(&b);
        }
    }
    /* Output: the coordinates, and quantities of the middle (which the C then computes) */
    int nout = rin(1, 3);
    for (int l = 0; l < nout; l++) {
        bputs(&b, l == 0 || chance(50) ? "Output t" : "OutputPlot t");
        if (G.units && chance(50))
            bputs(&b, chance(50) ? " s" : " sec");
        int ncol = 0;
        for (int i = 0; i < G.nq; i++) {
            Qty *q = &G.q[i];
            if (!q->output || q->ty != TY_S || !chance(q->cls == Q_VAR ? 80 : 40))
                continue;
            bprintf(&b, ", %s", q->name);
            if (q->cls == Q_VAR && q->order >= 1 && chance(30))
                bputc(&b, '\'');
            else if (G.units && q->usable && chance(40) && q->cls == Q_VAR) {
                bputc(&b, ' ');
                unit_of(&b, q->dim);
            }
            if (++ncol > 12)
                break;
        }
        add_buf(&b);
    }
    /* the ODE: written, implicit (tFinal given, every derivative defined) or ODE(eqs, ...) */
    if (odeform) {
        bputs(&b, "ODE(Dyn");
        for (int i = 0; i < G.nq; i++)
            if (G.q[i].dof)
                bprintf(&b, ", %s''", G.q[i].name);
        bprintf(&b, ") %s", progname);
        add_buf(&b);
        return;
    }
    if (chance(20)) {
        add_line(G.units ? "Input tFinal = 0.1 s, tStep = 0.01 s" : "Input tFinal = 0.1, tStep = 0.01");
        return;
    }
    if (chance(20))
        add_line(G.units ? "Input tFinal = 0.2 s, absError = 1.0E-7" : "Input tFinal = 0.2, absError = 1.0E-7");
    add_linef("%s %s", chance(90) || !table_has("Code", F_STMT) ? "ODE()" : "Code ODE()", progname);
    (void)ndof;
}
/* }==== */

/* {==== the break mode: one thing broken at one line ==== */
static const char *break_what;
static int break_line;          /* 1-based line of the file (after the header) */

static char *any_arg_text(int depth)
{
    Buf b = {0};
    int k = rnd(KD_N + 6);
    if (k < KD_N)
        gen_arg(&b, k, depth);
    else {
        static const char *const odd[] = {"", "ON", "x = ", "1:", "[ ]", "System"};
        bputs(&b, odd[k - KD_N]);
    }
    return btake(&b);
}

/* a call of any command of the table (every tag) with arguments of random kinds, 0 to 1000 */
static char *wrong_call(void)
{
    Cmd *c = &cmds[rnd(ncmd)];
    Buf b = {0};
    int n = chance(20) ? 0 : chance(70) ? rin(0, 6) : rsize(1000);
    if (c->form == F_METHOD) {
        const char *r = receiver_for(c->recv | (chance(30) ? RV_POINT | RV_FRAME | RV_SYSTEM : 0));
        bprintf(&b, "%s.%s(", r ? r : "System", c->name);
    } else if (c->form == F_STMT && !strcasecmp(c->name, "ODE")) {
        bputs(&b, "ODE(");
    } else if (c->form == F_STMT && c->lo < 0) {
        /* a declaration or list statement with odd items */
        bprintf(&b, "%s ", c->name);
        for (int i = 0; i < (n ? n : 1); i++) {
            char *a = any_arg_text(0);
            bprintf(&b, "%s%s", i ? ", " : "", a);
            free(a);
        }
        return btake(&b);
    } else
        bprintf(&b, "%s(", c->name);
    for (int i = 0; i < n; i++) {
        char *a = any_arg_text(n > 20 ? 0 : 1);
        bprintf(&b, "%s%s", i ? ", " : "", a);
        free(a);
    }
    bputc(&b, ')');
    if (chance(30)) {
        char *s = btake(&b);
        bprintf(&b, "%s = %s", chance(50) ? "rr" : "Dyn", s);
        free(s);
    }
    return btake(&b);
}

/* a call with valid kinds but one argument too many or too few, or one of a wrong kind */
static char *miscount_call(int wrongkind)
{
    Cmd *c = NULL;
    for (int tries = 0; tries < 50 && !c; tries++) {
        Cmd *t = &cmds[rnd(ncmd)];
        if (t->form != F_STMT)
            c = t;
    }
    if (!c)
        return xstrdup("sin(1, 2)");
    int *kinds = NULL;
    int nargs = plan_call(c, &kinds);
    if (!wrongkind) {
        if (chance(50) && nargs > 0)
            nargs--;
        else {
            int more = rin(1, 3);
            for (int i = 0; i < more; i++) {
                int cap = nargs, last = nargs ? kinds[nargs - 1] : KD_EXPR;
                PUSH(kinds, nargs, cap, last);
            }
        }
    }
    if (wrongkind && nargs) {
        int bad = rnd(nargs), w;
        do
            w = rnd(KD_N);
        while (w == kinds[bad] % KD_WITH_UNIT);
        kinds[bad] = w;
    }
    Buf b = {0};
    if (c->form == F_METHOD) {
        const char *r = receiver_for(c->recv);
        bprintf(&b, "%s.%s(", r ? r : "System", c->name);
    } else
        bprintf(&b, "%s(", c->name);
    write_call(&b, c, kinds, nargs, 1);
    free(kinds);
    bputc(&b, ')');
    return btake(&b);
}

/* a change of one character or token of the text */
static char *char_edit(const char *t)
{
    size_t n = strlen(t);
    if (!n)
        return xstrdup("$");
    size_t at = (size_t)rnd((int)n);
    static const char *const ins[] = {"(", ")", "[", "]", ",", "=", "'", ">", ">>", "&", "$", "1E400", " x ", ";", ":",
                                      "{", "}", "^", "*", "/", "+", "-", ".", "0>", "\t", "\"", "%", ":=", "+=", "\xff"};
    switch (rnd(3)) {
    case 0:
        return sprintf_new("%.*s%s", (int)at, t, t + at + 1);
    case 1:
        return sprintf_new("%.*s%s%s", (int)at, t, ins[rnd(30)], t + at);
    default:
        return sprintf_new("%.*s%s%s", (int)at, t, ins[rnd(30)], t + at + 1);
    }
}

/* a name of the statement misspelt (a letter dropped, doubled or swapped) */
static char *misspell(const char *t)
{
    size_t n = strlen(t);
    for (int tries = 0; tries < 20; tries++) {
        size_t at = (size_t)rnd((int)n);
        if (!isalpha((unsigned char)t[at]))
            continue;
        if (chance(50))
            return sprintf_new("%.*s%s", (int)at, t, t + at + 1);
        return sprintf_new("%.*s%c%s", (int)at + 1, t, t[at], t + at + 1);
    }
    return xstrdup(t);
}

static void insert_line(int at, const char *text)
{
    Line l = {xstrdup(text), R_MIDDLE};
    grow((void **)&G.ln, &G.capln, G.nln + 1, sizeof *G.ln);
    memmove(&G.ln[at + 1], &G.ln[at], (size_t)(G.nln - at) * sizeof *G.ln);
    G.ln[at] = l;
    G.nln++;
}

/* TEXT inserted at line AT as the break WHAT (its name returned); insert_break_own frees TEXT */
static const char *insert_break(int at, const char *text, const char *what)
{
    insert_line(at, text);
    break_line = at;
    return what;
}
/* line AT replaced by TEXT (new memory) as the break WHAT */
static const char *replace_break(int at, char *text, const char *what)
{
    free(G.ln[at].text);
    G.ln[at].text = text;
    break_line = at;
    return what;
}
static const char *insert_break_own(int at, char *text, const char *what)
{
    insert_break(at, text, what);
    free(text);
    return what;
}

/* one break: returns its name; break_line is the line (index into G.ln, 0-based) */
static const char *do_break(void)
{
    int first_mid = -1, last_mid = -1;
    for (int i = 0; i < G.nln; i++)
        if (G.ln[i].role == R_MIDDLE) {
            if (first_mid < 0)
                first_mid = i;
            last_mid = i;
        }
    int any = rin(1, G.nln - 1);
    int mid = first_mid >= 0 ? rin(first_mid, last_mid + 1) : any;
    if (mid >= G.nln)
        mid = G.nln - 1;
    static const int w[] = {14, 8, 8, 6, 8, 5, 3, 3, 6, 4, 4, 3, 4, 4, 3, 3, 3, 2, 2, 3, 2, 4};
    int k = pick_weighted(w, (int)(sizeof w / sizeof w[0]));
    switch (k) {
    case 0:
        return insert_break_own(mid, wrong_call(), "wrong-call");
    case 1:
        return insert_break_own(mid, miscount_call(1), "wrong-kind");
    case 2:
        return insert_break_own(mid, miscount_call(0), "wrong-count");
    case 3:
        return insert_break_own(mid, grammar_stmt(), "grammar");
    case 4:
        return replace_break(any, char_edit(G.ln[any].text), "char-edit");
    case 5:
        return replace_break(any, misspell(G.ln[any].text), "misspelt");
    case 6: {
        /* nesting past the limit */
        G.role = R_MIDDLE;
        int save = G.nln;
        st_deep(1);
        /* move the new lines to mid */
        int added = G.nln - save;
        Line tmp[4];
        for (int i = 0; i < added && i < 4; i++)
            tmp[i] = G.ln[save + i];
        G.nln = save;
        for (int i = added - 1; i >= 0; i--) {
            insert_line(mid, tmp[i].text);
            free(tmp[i].text);
        }
        break_line = mid + added - 1;
        return "deep";
    }
    case 7: {
        /* a range past the limit, or a bad range */
        static const char *const r[] = {"Constant hh{1:10001}", "Variable vv{10001}'", "Constant hh{0:3}", "Constant hh{5:2}",
                                        "Constant hh{1:1E9}", "Constant hh{1:2.5}", "Specified hh{1:100000}", "Constant hh{1:3, 1:2}",
                                        "Variable vv{1:3}''", "Constant hh{1:99999999999999999999}"};
        return insert_break(mid, r[rnd(10)], "range");
    }
    case 8:
        /* a line deleted */
        free(G.ln[any].text);
        memmove(&G.ln[any], &G.ln[any + 1], (size_t)(G.nln - any - 1) * sizeof *G.ln);
        G.nln--;
        break_line = any < G.nln ? any : G.nln - 1;
        return "line-deleted";
    case 9: {
        /* a line duplicated */
        insert_line(any, G.ln[any].text);
        break_line = any + 1;
        return "line-duplicated";
    }
    case 10: {
        /* a line moved before another */
        int to = rin(1, G.nln - 1);
        Line l = G.ln[any];
        memmove(&G.ln[any], &G.ln[any + 1], (size_t)(G.nln - any - 1) * sizeof *G.ln);
        G.nln--;
        if (to > G.nln)
            to = G.nln;
        grow((void **)&G.ln, &G.capln, G.nln + 1, sizeof *G.ln);
        memmove(&G.ln[to + 1], &G.ln[to], (size_t)(G.nln - to) * sizeof *G.ln);
        G.ln[to] = l;
        G.nln++;
        break_line = to < any ? to : any;
        return "line-moved";
    }
    case 11: {
        /* the file cut in the middle of a line */
        size_t n = strlen(G.ln[any].text);
        G.ln[any].text[n / 2] = 0;
        for (int i = any + 1; i < G.nln; i++)
            free(G.ln[i].text);
        G.nln = any + 1;
        break_line = any;
        return "truncated";
    }
    case 12: {
        /* Input of something that is not a state or a constant */
        Buf b = {0};
        int i = rnd(G.nq);
        Qty *q = &G.q[i];
        static const char *const odd[] = {"N", "No", "t", "pi", "Dyn", "tFinal", "absError"};
        if (chance(60))
            bprintf(&b, "Input %s%s = 2", q->name, q->cls == Q_VAR && chance(50) ? (q->order >= 2 ? "''" : "'") : "");
        else
            bprintf(&b, "Input %s = %s", odd[rnd(7)], chance(50) ? "2" : "-1");
        if (chance(30))
            bputs(&b, " kg");
        insert_line(mid, b.s);
        free(btake(&b));
        break_line = mid;
        return "input";
    }
    case 13: {
        /* a derivative mark where it does not belong */
        Buf b = {0};
        Qty *q = &G.q[rnd(G.nq)];
        bprintf(&b, "ss = %s'''''", q->name);
        static const char *const odd[] = {"ss = t'''", "ss = pi'", "ss = Nx>'", "ss = (1 + 2)'", "ss = sin(t)''", "No' = 1"};
        insert_line(mid, chance(60) ? b.s : odd[rnd(6)]);
        free(btake(&b));
        break_line = mid;
        return "marks";
    }
    case 14: {
        /* a name declared again, or a frame oriented twice, or a point translated twice */
        static const char *const r[] = {"RigidBody B1", "Particle Q1", "Constant g = 2", "Variable qB1''", "NewtonianFrame N2",
                                        "Point No", "Constant Nx = 1", "RigidFrame Bcm", "Constant t", "Variable pi"};
        if (chance(50) && nbody)
            return insert_break(mid, chance(50) ? "B1.RotateX(N, 0.5)" : "B1cm.Translate(No, 0>)", "redeclared");
        return insert_break(mid, r[rnd(10)], "redeclared");
    }
    case 15: {
        /* a unit that does not match, or is unknown */
        static const char *const r[] = {"Constant cc = 2 meterz", "Input qB1 = 3 kg", "Constant cc = 2 lb", "Input tFinal = 2 m",
                                        "Constant cc = 2 m/s^2.5", "Constant cc = 2 m^999999", "Constant cc = 2 kg*(m", "Input absError = 1 s",
                                        "Constant cc = sqrt(g) m", "Output t m, g kg"};
        return insert_break(mid, r[rnd(10)], "unit");
    }
    case 16: {
        /* numbers: too large, division by zero, huge exact integers */
        static const char *const r[] = {"ss = 1/0", "ss = 0^-1", "ss = sqrt(-4)", "ss = log(-1)", "ss = 123456789012345678901234567890",
                                        "ss = 2^100000", "ss = 10^400", "ss = 1E308*1E308", "ss = (2^64)^(2^64)", "ss = 1.0E400",
                                        "ss = 0^0", "ss = (-8)^(1/3)", "ss = 1/(1 - 1)", "ss = 1E-400"};
        return insert_break(mid, r[rnd(14)], "numbers");
    }
    case 17:
        return insert_break(mid, chance(50) ? "Quit" : "Save out.txt", "quit-save");
    case 18: {
        /* ragged or odd matrices */
        static const char *const r[] = {"MM = [1, 2; 3]", "MM = []", "MM = [;]", "MM = [1, , 2]", "MM = [Nx>, 1]", "MM = [[1, 2]; [3]]",
                                        "MM = [1, 2; 3, 4]*[1, 2, 3]", "MM = [1; 2][3]", "MM = [1, 2; 3, 4][0, 1]", "MM = [1][1, 1, 1]"};
        return insert_break(mid, r[rnd(10)], "matrix");
    }
    case 19: {
        /* the Output and ODE statements broken */
        static const char *const r[] = {"Output x = 2", "Output", "ODE() ../up", "ODE() /abs", "ODE(Dyn) p", "ODE(1, 2, 3) p",
                                        "ODE() p.f", "ODE() my-prog.m", "Output t, Nx>", "OutputPlot N"};
        return insert_break(mid, r[rnd(10)], "output-ode");
    }
    case 20: {
        /* valid, but large: definitions that square the one before, expanded or differentiated,
         * so that mgc meets its limits of time and memory (language.md 0.12) */
        int n = rin(4, 14), at = mid;
        char *x = fresh("ex");
        char *line = sprintf_new("Variable %s_0'", x);
        insert_line(at++, line);
        free(line);
        for (int i = 1; i <= n; i++) {
            line = chance(50) ? sprintf_new("%s_%d = %s_%d*%s_%d + %s_0", x, i, x, i - 1, x, i - 1, x)
                              : sprintf_new("%s_%d = (%s_%d + %s_0)^2 - %s_%d", x, i, x, i - 1, x, x, i - 1);
            insert_line(at++, line);
            free(line);
        }
        static const char *const use[] = {"Expand(Explicit(%s_%d))", "Dt(Dt(Explicit(%s_%d)))", "D(Explicit(%s_%d), %s_0)",
                                          "Factor(Expand(Explicit(%s_%d)))"};
        int u = rnd(4);
        char *e = sprintf_new(use[u], x, n, x);
        line = sprintf_new("big = %s", e);
        insert_line(at++, line);
        free(line);
        free(e);
        free(x);
        break_line = at - 1;
        return "explode";
    }
    default: {
        /* an undeclared name in place of one */
        char *s = G.ln[any].text;
        size_t n = strlen(s);
        for (int tries = 0; tries < 30; tries++) {
            size_t at = (size_t)rnd((int)n);
            if (isalpha((unsigned char)s[at]) && (at == 0 || !isalnum((unsigned char)s[at - 1]))) {
                size_t e = at;
                while (isalnum((unsigned char)s[e]) || s[e] == '_')
                    e++;
                return replace_break(any, sprintf_new("%.*sundeclared%d%s", (int)at, s, rin(1, 9), s + e), "undeclared");
            }
        }
        break_line = any;
        return "undeclared";
    }
    }
}
/* }==== */

/* {==== one script ==== */
static void reset(void)
{
    for (int i = 0; i < G.nq; i++)
        free(G.q[i].name);
    for (int i = 0; i < G.no; i++)
        free(G.o[i].name);
    for (int i = 0; i < G.nln; i++)
        free(G.ln[i].text);
    free(G.q);
    free(G.o);
    free(G.ln);
    memset(&G, 0, sizeof G);
}

static int write_script(const char *dir, uint64_t seed, uint64_t index, int mode)
{
    reset();
    rseed(seed, index);
    if (mode == 2)
        mode = chance(60) ? 0 : 1;
    G.mode = mode;
    G.units = chance(75);
    char *name = sprintf_new("g%llu_%llu", (unsigned long long)seed, (unsigned long long)index);
    prelude();
    middle(rsize(40));
    tail(name);
    break_what = NULL;
    break_line = -1;
    if (mode == 1)
        break_what = do_break();
    char *path = sprintf_new("%s/%s.mg", dir, name);
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "mggen: cannot write '%s': %s\n", path, strerror(errno));
        free(path);
        free(name);
        return 2;
    }
    /* the line of the break in the file: count the physical lines before it (a statement
     * continued with & takes two) */
    int fline = 2;
    for (int i = 0; i < break_line && i < G.nln; i++)
        for (const char *p = G.ln[i].text; *p; p++)
            fline += *p == '\n';
    fline += break_line;
    fprintf(f, "%% mggen seed=%llu index=%llu mode=%s units=%d", (unsigned long long)seed, (unsigned long long)index,
            mode ? "break" : "valid", G.units);
    if (mode)
        fprintf(f, " break=%s line=%d", break_what, fline);
    fputc('\n', f);
    for (int i = 0; i < G.nln; i++)
        fprintf(f, "%s\n", G.ln[i].text);
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        fprintf(stderr, "mggen: cannot write '%s'\n", path);
        free(path);
        free(name);
        return 2;
    }
    free(path);
    free(name);
    return 0;
}
/* }==== */

static void usage(void)
{
    fputs("usage: mggen -c COMMANDS [-k KINDS] [-g GRAMMAR] [-s SEED] [-i FIRST] [-n COUNT]\n"
          "             [-m valid|break|mix] [-o DIR]\n"
          "  writes COUNT scripts DIR/gSEED_I.mg, I = FIRST .. FIRST+COUNT-1 (see tests/gen/mggen.c)\n",
          stderr);
    exit(2);
}

int main(int argc, char **argv)
{
    const char *commands = NULL, *kinds = NULL, *grammar = NULL, *dir = ".";
    unsigned long long seed = 1, first = 0, count = 1;
    int mode = 2;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (a[0] != '-' || !a[1] || a[2] || i + 1 >= argc)
            usage();
        const char *v = argv[++i];
        switch (a[1]) {
        case 'c': commands = v; break;
        case 'k': kinds = v; break;
        case 'g': grammar = v; break;
        case 'o': dir = v; break;
        case 's': seed = strtoull(v, NULL, 10); break;
        case 'i': first = strtoull(v, NULL, 10); break;
        case 'n': count = strtoull(v, NULL, 10); break;
        case 'm':
            mode = !strcmp(v, "valid") ? 0 : !strcmp(v, "break") ? 1 : !strcmp(v, "mix") ? 2 : -1;
            if (mode < 0)
                usage();
            break;
        default: usage();
        }
    }
    if (!commands)
        usage();
    read_table(commands, kinds);
    if (grammar)
        read_grammar(grammar);
    mkdir(dir, 0777);
    for (unsigned long long k = 0; k < count; k++)
        if (write_script(dir, seed, first + k, mode))
            return 2;
    reset();
    return 0;
}
