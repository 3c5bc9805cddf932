/* codegen/targets.c - the emitter of each target language (codegen.h). */
#include "codegen.h"

const CgEmitFn cg_emitters[LANG_COUNT] = {
    [LANG_C] = cg_emit,
    [LANG_M] = cg_emit_m,
    [LANG_PY] = cg_emit_py,
};

const char *const cg_ext[LANG_COUNT] = {
    [LANG_C] = "c",
    [LANG_M] = "m",
    [LANG_PY] = "py",
};

const CgEmitRunsFn cg_emit_runs_fns[LANG_COUNT] = {
    [LANG_C] = cg_emit_runs,
    [LANG_M] = cg_emit_m_runs,
    [LANG_PY] = cg_emit_py_runs,
};
