/* codegen/targets.c - the emitter of each target language (codegen.h). */
#include "codegen.h"

const CgEmitFn cg_emitters[LANG_COUNT] = {
    [LANG_C] = cg_emit,
};

const char *const cg_ext[LANG_COUNT] = {
    [LANG_C] = "c",
    [LANG_M] = "m",
    [LANG_PY] = "py",
};
