/* tests/fuzz/fuzz_mgc.c - libFuzzer harness over the whole of mgc's front end and code
 * generator, in memory: diag_init, parse_file, eval_program (echo off), and cg_emit to
 * /dev/null when a model comes back without errors; arena_free_all after every input.
 *
 * Built by `make fuzz` (clang -fsanitize=fuzzer,address,undefined) and run in a scratch
 * directory, since `Save NAME.all` writes files. Diagnostics go to /dev/null: stderr is
 * swapped for the run of each input (sanitizer and libFuzzer reports do not use the
 * FILE stderr, so they still reach fd 2).
 *
 * sym/ keeps its intern table, derivative memo and a few flags, and mech/ its cache of
 * rotation matrices, in file-scope statics that point into the arena; arena_free_all leaves
 * them dangling, so a second compilation in the same process would use freed memory.
 * fuzz_reset_sym() (tests/fuzz/sym_reset_*.c and mech_reset_vec.c, which compile those
 * sources with a reset function added; the Makefile links them instead of the modules'
 * own objects) puts them back to their initial values before every input.
 *
 * `fuzz_mgc FILE...` (without libFuzzer flags) also works as a replay of saved inputs:
 * libFuzzer runs each file once and exits 0 if none crashed.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ast.h"
#include "codegen.h"
#include "eval.h"

void fuzz_reset_sym(void);

static FILE *devnull;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 1 << 16)
        return 0;
    if (!devnull && !(devnull = fopen("/dev/null", "w")))
        abort();
    FILE *saved_err = stderr, *saved_out = stdout;
    stderr = devnull;
    stdout = devnull;

    fuzz_reset_sym();
    /* as main.c's read_file: the last line need not end with a line break */
    char *text = arena_track(xmalloc(size + 2));
    memcpy(text, data, size);
    size_t len = size;
    if (len == 0 || text[len - 1] != '\n')
        text[len++] = '\n';
    text[len] = 0;

    EvalOptions opt = {0};
    opt.path = "fuzz.mg";
    opt.base = "fuzz";
    diag_init("fuzz.mg", text, len);
    Program *prog = parse_file("fuzz.mg", text, len);
    EvalResult r = eval_program(prog, &opt);
    if (!r.errors && r.model)
        cg_emit(devnull, r.model, 0, CG_SPLIT_DEFAULT);
    fflush(devnull);
    arena_free_all();

    stderr = saved_err;
    stdout = saved_out;
    return 0;
}
