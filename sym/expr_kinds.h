/* sym/expr_kinds.h - X-macro lists of the node kinds and of the built-in
 * functions (language.md section 8).  Expanded for enums, name tables and
 * switch dispatch; compiled with -Wswitch-enum so a missing case is an error. */
EX_KIND(NUM)        /* exact rational or float */
EX_KIND(SYM)        /* a symbol: t, pi, constant, variable derivative, specified, assigned name */
EX_KIND(ADD)        /* coef + sum of coefs[i]*terms[i] */
EX_KIND(MUL)        /* coef * product of bases[i]^exps[i] (numeric exponents) */
EX_KIND(POW)        /* base ^ exp with a non-numeric exponent */
EX_KIND(FN)         /* built-in function of one or more arguments */
