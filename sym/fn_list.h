/* sym/fn_list.h - built-in functions kept as nodes:
 *   FN(id, name, C name, MATLAB/Octave name, Python name, arity)
 * (arity -1: two or more).  sqrt, Squared and the *Degrees functions are
 * rewritten into these and powers when they are built.  A target's column is
 * what its printer writes (sym/print.c, ExLang); the Python names are those
 * the generated NAME.py imports from math or defines (mg_sign, mg_round). */
FN(SIN, "sin", "sin", "sin", "sin", 1)
FN(COS, "cos", "cos", "cos", "cos", 1)
FN(TAN, "tan", "tan", "tan", "tan", 1)
FN(ASIN, "asin", "asin", "asin", "asin", 1)
FN(ACOS, "acos", "acos", "acos", "acos", 1)
FN(ATAN, "atan", "atan", "atan", "atan", 1)
FN(ATAN2, "atan2", "atan2", "atan2", "atan2", 2)
FN(SINH, "sinh", "sinh", "sinh", "sinh", 1)
FN(COSH, "cosh", "cosh", "cosh", "cosh", 1)
FN(TANH, "tanh", "tanh", "tanh", "tanh", 1)
FN(EXP, "exp", "exp", "exp", "exp", 1)
FN(LOG, "log", "log", "log", "log", 1)
FN(LOG10, "log10", "log10", "log10", "log10", 1)
FN(ABS, "abs", "fabs", "abs", "fabs", 1)
FN(SIGN, "sign", "mg_sign", "sign", "mg_sign", 1)
FN(MIN, "min", "fmin", "min", "min", -1)
FN(MAX, "max", "fmax", "max", "max", -1)
FN(FLOOR, "floor", "floor", "floor", "floor", 1)
FN(CEIL, "ceil", "ceil", "ceil", "ceil", 1)
FN(ROUND, "round", "round", "round", "mg_round", 1)
FN(INT, "int", "trunc", "fix", "trunc", 1)
