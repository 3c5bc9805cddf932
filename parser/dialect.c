/* parser/dialect.c - which dialect a script is written in (language.md 12): the first statement
 * that only one of MotionGenesis and Autolev 4.1 has decides, whatever the file's extension. */
#include "dialect.h"

#include <ctype.h>
#include <string.h>

#include "ast.h"
#include "commands.h"

static int id_start(char c) { return isalpha((unsigned char)c) || c == '_'; }
static int id_char(char c) { return isalnum((unsigned char)c) || c == '_'; }

/* The statement [b, e) of line `line` starting at column col: 1 Autolev only, -1 MotionGenesis
 * only, 0 either; *at the deciding word */
static int statement(const char *src, int b, int e, int line, int col, Loc *at)
{
    int p = b;
    while (p < e && (src[p] == ' ' || src[p] == '\t'))
        p++;
    if (p >= e || !id_start(src[p]))
        return 0;
    char word[64];
    int q = p;
    while (q < e && id_char(src[q]))
        q++;
    int n = q - p < (int)sizeof word ? q - p : (int)sizeof word - 1;
    memcpy(word, src + p, (size_t)n);
    word[n] = 0;
    int r = q;
    while (r < e && (src[r] == ' ' || src[r] == '\t'))
        r++;
    *at = (Loc){line, col + (p - b), p, q};
    /* `FRAMES A, B`: a word statement (not `Frames = 3`, not a call) */
    if (autolev_form(word, AL_WORD) && r < e && (id_start(src[r]) || src[r] == '{'))
        return 1;
    Keyword k = kw_lookup(word);
    if (k == KW_NEWTONIANFRAME || k == KW_RIGIDFRAME || k == KW_RIGIDFRAMES || k == KW_RIGIDBODY || k == KW_RIGIDBODIES)
        return -1;
    /* a call anywhere: an Autolev one (`SIMPROT(`, `KANE()`), or a MotionGenesis X.Cmd( */
    for (int i = b; i < e; i++) {
        if (!id_start(src[i]) || (i > b && (id_char(src[i - 1]) || src[i - 1] == '.')))
            continue;
        int j = i;
        while (j < e && id_char(src[j]))
            j++;
        int k2 = j;
        while (k2 < e && (src[k2] == ' ' || src[k2] == '\t'))
            k2++;
        if (k2 < e && src[k2] == '(') {
            n = j - i < (int)sizeof word ? j - i : (int)sizeof word - 1;
            memcpy(word, src + i, (size_t)n);
            word[n] = 0;
            if (autolev_form(word, AL_CALL)) {
                *at = (Loc){line, col + (i - b), i, j};
                return 1;
            }
        } else if (j + 1 < e && src[j] == '.' && id_start(src[j + 1])) {
            int m = j + 1;
            while (m < e && id_char(src[m]))
                m++;
            while (m < e && (src[m] == ' ' || src[m] == '\t'))
                m++;
            if (m < e && src[m] == '(')
                return -1;
        }
        i = j - 1;
    }
    return 0;
}

int dialect_autolev(const char *src, size_t len, Loc *at)
{
    int line = 1, b = 0, col = 1;
    for (int p = 0;; p++) {
        char c = (size_t)p < len ? src[p] : '\n';
        if (c == '%' || c == ';' || c == '\n' || c == '\r') {
            int d = statement(src, b, p, line, col, at);
            if (d)
                return d > 0;
            if (c == '%')
                while ((size_t)p < len && src[p] != '\n')
                    p++;
            if ((size_t)p >= len)
                return 0;
            if (src[p] == '\n' || (src[p] == '\r' && !((size_t)p + 1 < len && src[p + 1] == '\n'))) {
                line++;
                col = 1;
            } else {
                col += p + 1 - b;
            }
            b = p + 1;
            if (c == '\r' && (size_t)p + 1 < len && src[p + 1] == '\n') {
                p++;
                b = p + 1;
                line++;
                col = 1;
            }
        }
    }
}
