/* units/units.h - the unit table of language.md section 9, and dimensions.
 *
 * A leaf module: it depends on nothing else in mgc, so both the compiler (mgc)
 * and the runtime library (libmgrt, for `--set NAME=VALUE unit`) link it.
 *
 * A dimension is M^a L^b T^c with rational exponents (sqrt halves them).
 * Angles are dimensionless; a unit remembers whether it is an angle unit
 * only so that messages and conversions can say so.
 */
#ifndef MGC_UNITS_H
#define MGC_UNITS_H

#include <stddef.h>

enum { UD_M, UD_L, UD_T, UD_N };       /* mass, length, time */

typedef struct UDim {
    int num[UD_N];                     /* exponent = num[i] / den[i], den[i] > 0, reduced */
    int den[UD_N];
} UDim;

typedef struct UnitValue {
    double factor;                     /* multiply a value in this unit by factor to get SI */
    UDim dim;
    int angle;                         /* 1 if the unit is an angle unit (rad, deg, rev) or a product with one */
} UnitValue;

UDim udim_none(void);                  /* dimensionless */
UDim udim_base(int which);             /* UD_M, UD_L or UD_T to the power 1 */
UDim udim_mul(UDim a, UDim b);
UDim udim_div(UDim a, UDim b);
UDim udim_pow(UDim a, int num, int den);   /* den > 0 */
int  udim_eq(UDim a, UDim b);
int  udim_is_none(UDim a);

/* SI string of language.md 9.6: "kg*m/s^2", "m/kg/s", "1/s", "noUnits",
 * rational exponents as "m^(1/2)". Writes at most n bytes (NUL included); returns buf. */
char *udim_str(UDim d, char *buf, size_t n);

/* Look up one unit name of the table of language.md 9.3, case-insensitively.
 * Returns 1 and fills *out when found. Returns 0 otherwise. */
int unit_lookup(const char *name, UnitValue *out);

/* Entry i of the table (0, 1, ...): its name, SI factor and integer exponents of kg, m
 * and s; NULL past the end (for the unit tables of NAME.py and NAME.m). */
const char *unit_entry(int i, double *factor, int dim[UD_N]);

/* For an unknown name: the message of 9.3, without file position, e.g.
 *   "ambiguous unit 'lb'; write lbm (mass) or lbf (force)"
 *   "unknown unit 'meterz'; did you mean 'meters'?"
 *   "unknown unit 'zzz'"
 * Writes into buf (at most n bytes) and returns buf. */
char *unit_unknown_message(const char *name, char *buf, size_t n);

/* Parse a whole unit expression (grammar of 9.2, blanks allowed anywhere):
 * "N*m^2/kg^2", "1/s", "kg*m^(-2)", "(m/s)^2", "rad/hour".
 * Returns 1 on success. On failure returns 0 and writes a message to err
 * (the unknown-unit message above, or "malformed unit 'm/'" ). */
int unit_parse(const char *text, UnitValue *out, char *err, size_t errlen);

/* Combine parsed values (used by mgc when it evaluates a unit AST). */
UnitValue unit_mul(UnitValue a, UnitValue b);
UnitValue unit_div(UnitValue a, UnitValue b);
UnitValue unit_pow(UnitValue a, int num, int den);

#endif
