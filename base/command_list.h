/* base/command_list.h - THE COMMAND TABLE: every statement keyword, statement command,
 * method, function and math function of the language, and the names mgc accepts and ignores,
 * one row each.  No other file holds a list of these names (tests/e2e/name_lists.sh).
 *
 * An X-macro file: define the row macros you need, then #include "command_list.h"; the ones
 * left undefined expand to nothing, and all are undefined again at the end.  The columns
 * (base/commands.h has the kinds, tags, receivers RV_* and flags CMD_*):
 *
 *   KEYWORD(id, name, args, fn, flags)
 *   STATEMENT(name, lo, hi, args, tag, fn, variant, flags, usage)
 *   METHOD(name, recv, lo, hi, args, tag, fn, variant, flags, usage, what, why)
 *   FUNCTION(name, lo, hi, args, tag, fn, variant, flags, usage)
 *   SCALAR(name, lo, hi, args, tag, fn, variant, flags)
 *   MATH(id, name, arity, args, cname, mname, pyname)
 *   MATH_AS(name, arity, args, fn, variant)
 *   SETTING(name)
 *   PREDEFINED(id, name, flags)
 *   AUTOLEV(name, form)
 *
 *   name     the name, as the messages spell it (names compare without case)
 *   id       KEYWORD: the parser's KW_<id>; MATH: sym's FN_<id>; PREDEFINED: eval's PRE_<id>
 *   recv     the receivers a METHOD accepts (RV_*)
 *   lo, hi   the argument count, checked before the handler (lo < 0: the handler checks it;
 *            CMD_MANY: no limit); the message is `NAME expects USAGE`
 *   arity    MATH: the argument count (-1: two or more)
 *   args     the kinds of the arguments, as `mgc --commands` lists them (docs/commands.md)
 *   tag      CORE, LATER (`'NAME' is not supported by this version of mgc`) or IGNORED
 *   fn       the handler, a token that eval/cmd_table.c binds: cmd_<fn> for METHOD, FUNCTION,
 *            SCALAR and MATH_AS rows, stmt_<fn> for KEYWORD and STATEMENT rows; `none`: none
 *   variant  a choice within a shared handler (which getter, which axis, ...), an expression
 *            in the handlers' constants (ROT_X, GET_MASS, ...: base/commands.h)
 *   flags    CMD_* (base/commands.h)
 *   usage    what the command expects, for `NAME expects USAGE` (NULL: the handler says it)
 *   what     getters of 7.8: what a massless member of System(...) has none of
 *   why      METHOD: the reason after "'P' is a point; " for a receiver it does not accept
 *            (%s: the command)
 *   cname, mname, pyname   MATH: the function's name in C, MATLAB/Octave and Python (sym/print.c)
 *   form     AUTOLEV: a statement of Autolev 4.1 only (language.md 12), which decides the dialect:
 *            AL_WORD a statement that starts with the name, AL_CALL the name before '(' anywhere
 *
 * Rows of one name and kind: the first one is used.  A FUNCTION with CMD_COUNT_SELECTS and a
 * SCALAR of the same name are one function: the FUNCTION takes arguments of any kind, the
 * SCALAR the scalar forms.  The order of the rows is the order of the did-you-mean hints and
 * of the listing.  Include base/commands.h first (the rows may expand inside a declaration). */

#ifndef KEYWORD
#define KEYWORD(id, name, args, fn, flags)
#endif
#ifndef STATEMENT
#define STATEMENT(name, lo, hi, args, tag, fn, variant, flags, usage)
#endif
#ifndef METHOD
#define METHOD(name, recv, lo, hi, args, tag, fn, variant, flags, usage, what, why)
#endif
#ifndef FUNCTION
#define FUNCTION(name, lo, hi, args, tag, fn, variant, flags, usage)
#endif
#ifndef SCALAR
#define SCALAR(name, lo, hi, args, tag, fn, variant, flags)
#endif
#ifndef MATH
#define MATH(id, name, arity, args, cname, mname, pyname)
#endif
#ifndef MATH_AS
#define MATH_AS(name, arity, args, fn, variant)
#endif
#ifndef SETTING
#define SETTING(name)
#endif
#ifndef PREDEFINED
#define PREDEFINED(id, name, flags)
#endif
#ifndef AUTOLEV
#define AUTOLEV(name, form)
#endif

/* ---- statement keywords (language.md 1, 10; recognised at the start of a statement) ---- */
KEYWORD(CONSTANT, "Constant", "name[+|-][=scalar+unit]...", constants, CMD_SIGNS)
KEYWORD(CONSTANTS, "Constants", "name[+|-][=scalar+unit]...", constants, CMD_SIGNS)
KEYWORD(VARIABLE, "Variable", "name'[=scalar]...", variables, 0)
KEYWORD(VARIABLES, "Variables", "name'[=scalar]...", variables, 0)
KEYWORD(SPECIFIED, "Specified", "name'[=scalar]...", specified, 0)
KEYWORD(NEWTONIANFRAME, "NewtonianFrame", "[name]", objects, 0)
KEYWORD(NEWTONIAN, "Newtonian", "[name]", objects, 0)
KEYWORD(RIGIDFRAME, "RigidFrame", "name|name(frame)...", objects, 0)
KEYWORD(RIGIDFRAMES, "RigidFrames", "name|name(frame)...", objects, 0)
KEYWORD(RIGIDBODY, "RigidBody", "name...", objects, 0)
KEYWORD(RIGIDBODIES, "RigidBodies", "name...", objects, 0)
KEYWORD(PARTICLE, "Particle", "name...", objects, 0)
KEYWORD(PARTICLES, "Particles", "name...", objects, 0)
KEYWORD(POINT, "Point", "name|name(frame)...", objects, 0)
KEYWORD(POINTS, "Points", "name|name(frame)...", objects, 0)
KEYWORD(INPUT, "Input", "name=scalar+unit...", inputs, 0)
KEYWORD(OUTPUT, "Output", "scalar+unit...", outputs, 0)
KEYWORD(OUTPUTPLOT, "OutputPlot", "scalar+unit...", output_plots, 0)
KEYWORD(PLOTOUTPUT, "PlotOutput", "scalar+unit...", output_plots, 0)
KEYWORD(SETUNITSYSTEM, "SetUnitSystem", "word, word, word", unit_system, CMD_KW_CALL)
KEYWORD(UNITSYSTEM, "UnitSystem", "word, word, word", unit_system, CMD_KW_CALL)
KEYWORD(ODE, "ODE", "[equations, variable...] [file]", none, 0)
KEYWORD(SAVE, "Save", "file", none, 0)
KEYWORD(QUIT, "Quit", "-", none, 0)
KEYWORD(SETINPUT, "SetInput", "name=scalar+unit...", inputs, 0)
/* `Code ODE() NAME`, the older spelling of the ODE statement (11.2): a keyword when a word
 * follows it (the parser); `Code Algebraic(...)` and `Code Nonlinear(...)`: LATER rows below */
KEYWORD(CODE, "Code", "ODE([equations, variable...]) [file]", code, CMD_KW_WORD)

/* ---- predefined names (0.10): reserved among quantities (CMD_BOTH: among objects too;
 * CMD_OBJECTS: among objects only, 0.3) ---- */
PREDEFINED(SYSTEM, "System", CMD_OBJECTS)
PREDEFINED(NEWTONIAN, "Newtonian", CMD_BOTH)
PREDEFINED(T, "t", 0)
PREDEFINED(PI, "pi", 0)

/* ---- math functions (8), kept as expression nodes; then those written with them ---- */
MATH(SIN, "sin", 1, "scalar", "sin", "sin", "sin")
MATH(COS, "cos", 1, "scalar", "cos", "cos", "cos")
MATH(TAN, "tan", 1, "scalar", "tan", "tan", "tan")
MATH(ASIN, "asin", 1, "scalar", "asin", "asin", "asin")
MATH(ACOS, "acos", 1, "scalar", "acos", "acos", "acos")
MATH(ATAN, "atan", 1, "scalar", "atan", "atan", "atan")
MATH(ATAN2, "atan2", 2, "scalar, scalar", "atan2", "atan2", "atan2")
MATH(SINH, "sinh", 1, "scalar", "sinh", "sinh", "sinh")
MATH(COSH, "cosh", 1, "scalar", "cosh", "cosh", "cosh")
MATH(TANH, "tanh", 1, "scalar", "tanh", "tanh", "tanh")
MATH(EXP, "exp", 1, "scalar", "exp", "exp", "exp")
MATH(LOG, "log", 1, "scalar", "log", "log", "log")
MATH(LOG10, "log10", 1, "scalar", "log10", "log10", "log10")
MATH(ABS, "abs", 1, "scalar", "fabs", "abs", "fabs")
MATH(SIGN, "sign", 1, "scalar", "mg_sign", "sign", "mg_sign")
MATH(MIN, "min", -1, "scalar, scalar...", "fmin", "min", "min")
MATH(MAX, "max", -1, "scalar, scalar...", "fmax", "max", "max")
MATH(FLOOR, "floor", 1, "scalar", "floor", "floor", "floor")
MATH(CEIL, "ceil", 1, "scalar", "ceil", "ceil", "ceil")
MATH(ROUND, "round", 1, "scalar", "round", "round", "mg_round")
MATH(INT, "int", 1, "scalar", "trunc", "fix", "trunc")
MATH_AS("sinDegrees", 1, "scalar", degrees_in, FN_SIN)
MATH_AS("cosDegrees", 1, "scalar", degrees_in, FN_COS)
MATH_AS("tanDegrees", 1, "scalar", degrees_in, FN_TAN)
MATH_AS("asinDegrees", 1, "scalar", degrees_out, FN_ASIN)
MATH_AS("acosDegrees", 1, "scalar", degrees_out, FN_ACOS)
MATH_AS("atanDegrees", 1, "scalar", degrees_out, FN_ATAN)
MATH_AS("atan2Degrees", 2, "scalar, scalar", degrees_out, FN_ATAN2)

/* ---- commands written as statements (7.4, 10.7, 11.2, 9.4) ---- */
STATEMENT("Solve", 2, CMD_MANY, "equations, variable|variable=scalar+unit...", CORE, solve, 0, 0,
          "equations and the unknowns to solve for")
STATEMENT("SolveDt", 2, CMD_MANY, "equations, variable...", CORE, solve, 1, 0, "equations and the unknowns to solve for")
FUNCTION("Solve", 2, CMD_MANY, "equations, variable|variable=scalar+unit...", CORE, solve_value, 0, CMD_NO_N,
         "equations and the unknowns to solve for")
STATEMENT("Echo", 0, CMD_MANY, "scalar|vector|dyadic|matrix|array...", CORE, echo, 0, 0, NULL)
STATEMENT("Constrain", 1, 1, "name[variable...]", CORE, constrain, 0, 0, "Name[unknowns]")
STATEMENT("SetDt", 1, CMD_MANY, "name=scalar...", CORE, setdt, 1, 0, "x = expression for each prescribed variable")
STATEMENT("SetNoDt", 1, CMD_MANY, "name=scalar...", CORE, setdt, 0, 0, "x = expression")
STATEMENT("Animate", 2, CMD_MANY, "frame, point, object...", CORE, animate, 0, 0,
          "a frame, a point and the objects to animate: Animate(N, No, A, B)")
STATEMENT("SolveSetInput", 2, CMD_MANY, "equations, name=scalar+unit...", CORE, setinput, 0, 0,
          "equations and 'name = guess' items")
STATEMENT("SetUnitSystem", -1, 0, "word, word, word", CORE, unit_system_call, 0, 0, NULL)
STATEMENT("UnitSystem", -1, 0, "word, word, word", CORE, unit_system_call, 0, 0, NULL)
STATEMENT("SetDigits", 1, 1, "scalar", CORE, set_digits, 0, 0, "a number of significant digits from 1 to 17")
STATEMENT("Help", 0, CMD_MANY, "any...", IGNORED, ignored, 0, CMD_WORDS, NULL)
STATEMENT("Plot", 0, CMD_MANY, "any...", IGNORED, ignored, 0, CMD_WORDS, NULL)
STATEMENT("SetWorkingDirectory", 0, CMD_MANY, "any...", IGNORED, ignored, 0, CMD_WORDS, NULL)
STATEMENT("Run", 0, CMD_MANY, "any...", IGNORED, ignored, 0, CMD_WORDS, NULL)
/* the forms of `Code` other than `Code ODE()` (11.2) */
STATEMENT("Code Algebraic", -1, 0, "any...", LATER, none, 0, 0, NULL)
STATEMENT("Code Nonlinear", -1, 0, "any...", LATER, none, 0, 0, NULL)

/* ---- the session settings of MotionGenesis (11.2): any arguments, the words ON and OFF
 * included, and the words after the name without parentheses; one warning per name ---- */
SETTING("SetAutoZ")
SETTING("SetAutoZee")
SETTING("SetNoZeeSymbol")
SETTING("SetAutoEpsilon")
SETTING("SetAutoRhs")
SETTING("SetAutoSimplify")
SETTING("SetAutoFactor")
SETTING("SetAutoExpress")
SETTING("SetAutoDifferentiate")
SETTING("SetAutoOverWrite")
SETTING("SetAutoTaylorSeries")
SETTING("SetAutoLinearize")
SETTING("SetLineSpacing")
SETTING("SetLineStepping")
SETTING("SetLineWidth")
SETTING("SetBasisSubscripts")
SETTING("SetBeepSoundOnError")
SETTING("SetPauseOnWarning")
SETTING("SetScreenDisplay")
SETTING("SetScratchDirectory")
SETTING("SetPlotInterface")

/* ---- rotational kinematics (3.2), cmd_kin.c ---- */
METHOD("RotateX", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_X, 0, "a frame and an angle", NULL, NULL)
METHOD("RotateY", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Y, 0, "a frame and an angle", NULL, NULL)
METHOD("RotateZ", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Z, 0, "a frame and an angle", NULL, NULL)
METHOD("RotatePositiveX", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_X, 0, "a frame and an angle", NULL, NULL)
METHOD("RotatePositiveY", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Y, 0, "a frame and an angle", NULL, NULL)
METHOD("RotatePositiveZ", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Z, 0, "a frame and an angle", NULL, NULL)
METHOD("RotateNegativeX", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_X | ROT_NEG, 0, "a frame and an angle", NULL, NULL)
METHOD("RotateNegativeY", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Y | ROT_NEG, 0, "a frame and an angle", NULL, NULL)
METHOD("RotateNegativeZ", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Z | ROT_NEG, 0, "a frame and an angle", NULL, NULL)
METHOD("Rotate", RV_FRAMES, 3, CMD_MANY, "frame, sequence|vector, scalar...", CORE, rotate, ROT_SEQ, 0,
       "a frame, a rotation sequence and its angles (or an axis and an angle)", NULL, NULL)
METHOD("SetRotationMatrixX", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_X | ROT_MATRIX, 0, "a frame and an angle", NULL, NULL)
METHOD("SetRotationMatrixY", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Y | ROT_MATRIX, 0, "a frame and an angle", NULL, NULL)
METHOD("SetRotationMatrixZ", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Z | ROT_MATRIX, 0, "a frame and an angle", NULL, NULL)
METHOD("SetRotationMatrixPositiveX", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_X | ROT_MATRIX, 0, "a frame and an angle",
       NULL, NULL)
METHOD("SetRotationMatrixPositiveY", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Y | ROT_MATRIX, 0, "a frame and an angle",
       NULL, NULL)
METHOD("SetRotationMatrixPositiveZ", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Z | ROT_MATRIX, 0, "a frame and an angle",
       NULL, NULL)
METHOD("SetRotationMatrixNegativeX", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_X | ROT_NEG | ROT_MATRIX, 0,
       "a frame and an angle", NULL, NULL)
METHOD("SetRotationMatrixNegativeY", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Y | ROT_NEG | ROT_MATRIX, 0,
       "a frame and an angle", NULL, NULL)
METHOD("SetRotationMatrixNegativeZ", RV_FRAMES, 2, 2, "frame, scalar", CORE, rotate, ROT_Z | ROT_NEG | ROT_MATRIX, 0,
       "a frame and an angle", NULL, NULL)
METHOD("SetRotationMatrix", RV_FRAMES, 3, CMD_MANY, "frame, sequence|vector, scalar...", CORE, rotate, ROT_SEQ | ROT_MATRIX, 0,
       "a frame, a rotation sequence and its angles (or EulerParameters and e0, e1, e2, e3, or an axis and an angle)", NULL, NULL)
METHOD("SetRotationMatrixODE", RV_FRAMES, 3, CMD_MANY, "frame, sequence, variable...", CORE, rotation_ode, 0, 0,
       "a frame, a rotation sequence and its angles (or EulerParameters and e0, e1, e2, e3)", NULL, NULL)
METHOD("SetEulerParameterODE", RV_FRAMES, 5, 5, "frame, variable, variable, variable, variable", CORE, rotation_ode, ROT_EULER, 0,
       "a frame and the Euler parameters e0, e1, e2, e3", NULL, NULL)
METHOD("SetAngularVelocity", RV_FRAMES, 2, 2, "frame, vector", CORE, angular, KIN_VEL, 0, "a frame and a vector", NULL, NULL)
METHOD("SetAngularAcceleration", RV_FRAMES, 2, 2, "frame, vector", CORE, angular, KIN_ACC, 0, "a frame and a vector", NULL, NULL)
METHOD("SetAngularVelocityAcceleration", RV_FRAMES, 2, 2, "frame, vector", CORE, angular, KIN_VEL | KIN_ACC, 0,
       "a frame and a vector", NULL, NULL)

/* ---- translational kinematics (4.1), cmd_kin.c ---- */
METHOD("Translate", RV_POINTS, 2, 3, "point, vector, [frame]", CORE, translate, TR_TRANSLATE, 0,
       "a point, a position vector and an optional frame", NULL, NULL)
METHOD("SetPosition", RV_POINTS, 2, 2, "point, vector", CORE, translate, TR_SETPOS, 0, "a point and a position vector", NULL, NULL)
METHOD("SetPositionVelocity", RV_POINTS, 2, 3, "point, vector, [frame]", CORE, translate, TR_POSVEL, 0,
       "a point, a position vector and an optional frame", NULL, NULL)
METHOD("SetVelocity", RV_POINTS, 2, 3, "frame, vector|point, [frame]", CORE, set_velocity, KIN_VEL, 0,
       "a frame and a vector (or a point)", NULL, NULL)
METHOD("SetAcceleration", RV_POINTS, 2, 3, "frame, vector|point, [frame]", CORE, set_velocity, KIN_ACC, 0,
       "a frame and a vector (or a point)", NULL, NULL)
METHOD("SetVelocityAcceleration", RV_POINTS, 2, 3, "frame, vector|point, [frame]", CORE, set_velocity, KIN_VEL | KIN_ACC, 0,
       "a frame and a vector (or a point)", NULL, NULL)

/* ---- mass and inertia (2), cmd_mass.c ---- */
METHOD("SetMass", RV_PARTICLE | RV_BODY, 1, 1, "scalar+unit|name=scalar+unit", CORE, set_mass, 0, CMD_NO_N, "one mass", NULL,
       "%s needs a particle or a rigid body")
METHOD("SetInertia", RV_BODY, -1, 0, "[point], [frame], scalar+unit...|dyadic", CORE, set_inertia, 0, CMD_NO_N, NULL, NULL,
       "%s needs a rigid body")
METHOD("SetMassInertia", RV_BODY, -1, 0, "scalar+unit, [point], [frame], scalar+unit...|dyadic", CORE, set_inertia, 1, CMD_NO_N,
       NULL, NULL, "%s needs a rigid body")

/* ---- forces and torques (5), cmd_force.c ---- */
METHOD("AddForce", RV_POINTS | RV_BODY, 1, 2, "[point], vector", CORE, add_force, 0, CMD_OWN_RECV,
       "a force vector, or a point and a force vector", NULL, NULL)
METHOD("AddForceSpring", RV_POINTS | RV_BODY, 2, 3, "point, scalar+unit, [scalar+unit]", CORE, spring_damper, 0, CMD_OWN_RECV,
       "a point, a stiffness and an optional natural length", NULL, NULL)
METHOD("AddForceDamper", RV_POINTS | RV_BODY, 2, 3, "point, scalar+unit, [scalar]", CORE, spring_damper, 1, CMD_OWN_RECV,
       "a point, a damping constant and an optional rate exponent", NULL, NULL)
METHOD("AddForceGravity", RV_MASSES, 1, 1, "vector", CORE, gravity, 0, 0, "a gravitational acceleration vector", NULL,
       "it has no mass, so no gravity force")
METHOD("AddTorque", RV_FRAMES, 1, 2, "[frame], vector", CORE, add_torque, 0, 0, "a torque vector, or a frame and a torque vector",
       NULL, "apply a force to it, or a torque to a frame or body")
METHOD("AddTorqueDamper", RV_FRAMES, 2, 3, "frame, scalar+unit, [scalar]", CORE, torque_damper, 0, 0,
       "a frame, a damping constant and an optional rate exponent", NULL,
       "apply a force damper to it, or a torque damper to a frame or body")

/* ---- getters of frames and points (3.2, 4.1), cmd_get.c ---- */
METHOD("GetAngularVelocity", RV_FRAMES, 1, 1, "frame", CORE, frame_getter, 0, 0, "a frame", NULL, NULL)
METHOD("GetAngularAcceleration", RV_FRAMES, 1, 1, "frame", CORE, frame_getter, 1, 0, "a frame", NULL, NULL)
METHOD("GetAngularSpeed", RV_FRAMES, 1, 1, "frame", CORE, frame_getter, 2, 0, "a frame", NULL, NULL)
METHOD("GetRotationMatrix", RV_FRAMES, 1, 1, "frame", CORE, rotation_matrix, 0, 0, "a frame", NULL, NULL)
METHOD("GetPartialAngularVelocity", RV_FRAMES, 1, 2, "frame, [speed]", CORE, partial_angular, 0, 0, "a frame and a speed", NULL,
       NULL)
METHOD("GetPosition", RV_POINTS, 1, 1, "point", CORE, point_position, 0, 0, "a point", NULL, NULL)
METHOD("GetDistance", RV_POINTS, 1, 1, "point", CORE, point_position, 1, 0, "a point", NULL, NULL)
METHOD("GetDistanceSquared", RV_POINTS, 1, 1, "point", CORE, point_position, 2, 0, "a point", NULL, NULL)
METHOD("GetVelocity", RV_POINTS, 1, 1, "frame", CORE, point_velocity, 0, 0, "a frame", NULL, NULL)
METHOD("GetAcceleration", RV_POINTS, 1, 1, "frame", CORE, point_velocity, 1, 0, "a frame", NULL, NULL)
METHOD("GetSpeed", RV_POINTS, 1, 1, "frame", CORE, point_velocity, 2, 0, "a frame", NULL, NULL)
METHOD("GetPartialVelocity", RV_POINTS, 1, 2, "frame, [speed]", CORE, partial_velocity, 0, 0, "a frame and a speed", NULL, NULL)

/* ---- system and object quantities (7.1, 7.8), cmd_get.c ---- */
METHOD("GetMass", RV_MASSES, 0, 0, "-", CORE, set_getter, GET_MASS, 0, "no arguments", NULL, "it has no mass")
METHOD("GetKineticEnergy", RV_MASSES, 0, 0, "-", CORE, set_getter, GET_KINETIC_ENERGY, 0, "no arguments", "kinetic energy",
       "it has no mass, so no kinetic energy")
METHOD("GetLinearMomentum", RV_MASSES, 0, 0, "-", CORE, set_getter, GET_LINEAR_MOMENTUM, 0, "no arguments", "linear momentum",
       "it has no mass, so no linear momentum")
METHOD("GetTranslationalMomentum", RV_MASSES, 0, 0, "-", CORE, set_getter, GET_LINEAR_MOMENTUM, 0, "no arguments",
       "translational momentum", "it has no mass, so no translational momentum")
METHOD("GetAngularMomentum", RV_MASSES, 1, 1, "point", CORE, set_getter, GET_ANGULAR_MOMENTUM, 0, "a point", "angular momentum",
       "it has no mass, so no angular momentum")
METHOD("GetCmPosition", RV_MASSES, 1, 1, "point", CORE, set_getter, GET_CM_POSITION, 0, "a point", "mass centre",
       "it has no mass, so no mass centre")
METHOD("GetForceGravityPotentialEnergy", RV_MASSES, 2, 2, "vector, point", CORE, set_getter, GET_GRAVITY_POTENTIAL, 0,
       "a gravity vector and a point", "gravity potential energy", "it has no mass, so no gravity potential energy")
METHOD("GetPower", RV_MASSES | RV_POINT, 0, 0, "-", CORE, set_getter, GET_POWER, 0, "no arguments", NULL, "it has no mass")
METHOD("GetDynamics", RV_MASSES | RV_POINT | RV_FRAME, 0, 1, "[point]", CORE, set_getter, GET_DYNAMICS, 0,
       "no arguments, or a point", NULL, "it has no mass")
METHOD("GetStatics", RV_MASSES | RV_POINT | RV_FRAME, 0, 1, "[point]", CORE, set_getter, GET_STATICS, 0,
       "no arguments, or a point", NULL, "it has no mass")
METHOD("GetResultantForce", RV_MASSES | RV_POINT | RV_FRAME, 0, 1, "[point|particle|frame|body]", CORE, set_getter,
       GET_RESULTANT_FORCE, 0, "no arguments, or the object the forces come from", NULL, "it has no mass")
METHOD("GetNetForce", RV_MASSES | RV_POINT | RV_FRAME, 0, 1, "[point|particle|frame|body]", CORE, set_getter,
       GET_RESULTANT_FORCE, 0, "no arguments, or the object the forces come from", NULL, "it has no mass")
METHOD("GetResultantMoment", RV_MASSES | RV_POINT | RV_FRAME, 1, 1, "point", CORE, set_getter, GET_RESULTANT_MOMENT, 0,
       "a point", NULL, "it has no mass")
METHOD("GetMomentOfForces", RV_MASSES | RV_POINT | RV_FRAME, 1, 1, "point", CORE, set_getter, GET_RESULTANT_MOMENT, 0,
       "a point", NULL, "it has no mass")
METHOD("GetResultantTorque", RV_MASSES | RV_FRAME, 0, 1, "[frame]", CORE, set_getter, GET_RESULTANT_TORQUE, 0,
       "no arguments, or the frame the torques come from", NULL, "it takes forces, not torques")
METHOD("GetNetTorque", RV_MASSES | RV_FRAME, 0, 1, "[frame]", CORE, set_getter, GET_RESULTANT_TORQUE, 0,
       "no arguments, or the frame the torques come from", NULL, "it takes forces, not torques")
METHOD("GetForceSpringPotentialEnergy", RV_POINTS | RV_BODY, 2, 3, "point, scalar+unit, [scalar+unit]", CORE, spring_potential,
       0, 0, "a point, a stiffness and an optional natural length", NULL, NULL)

/* ---- equations of motion (1.6, 7.2, 7.3), cmd_dyn.c ---- */
METHOD("GetDynamicsKane", RV_SYSTEM, 0, 0, "-", CORE, kane, 0, CMD_OWN_RECV | CMD_EOM_KANE, "no arguments", NULL, NULL)
METHOD("GetKaneDynamics", RV_SYSTEM, 0, 0, "-", CORE, kane, 0, CMD_OWN_RECV | CMD_EOM_KANE, "no arguments", NULL, NULL)
METHOD("GetDynamicsLagrange", RV_SYSTEM, 0, 1, "[scalar|name=scalar]", CORE, lagrange, 0, CMD_OWN_RECV | CMD_EOM_LAGRANGE,
       "no arguments, or the potential energy (SystemPotential = U)", NULL, NULL)
FUNCTION("GetDynamicsLagrange", 0, 1, "[scalar|name=scalar]", CORE, lagrange, 0, CMD_EOM_LAGRANGE,
         "no arguments, or the potential energy (SystemPotential = U)")
METHOD("GetGeneralizedForce", RV_SYSTEM, 0, 0, "-", CORE, generalized, GEN_FORCE, CMD_OWN_RECV, "no arguments", NULL, NULL)
METHOD("GetGeneralizedEffectiveForce", RV_SYSTEM, 0, 0, "-", CORE, generalized, GEN_EFFECTIVE, CMD_OWN_RECV, "no arguments",
       NULL, NULL)
METHOD("GetStaticsKane", RV_SYSTEM, 0, 0, "-", CORE, generalized, GEN_STATICS, CMD_OWN_RECV, "no arguments", NULL, NULL)
METHOD("GetStaticsLagrange", RV_SYSTEM, 0, 1, "[scalar|name=scalar]", CORE, statics_lagrange, 0, CMD_OWN_RECV,
       "no arguments, or the potential energy (SystemPotential = U)", NULL, NULL)
FUNCTION("GetStaticsLagrange", 0, 1, "[scalar|name=scalar]", CORE, statics_lagrange, 0, 0,
         "no arguments, or the potential energy (SystemPotential = U)")
FUNCTION("SetGeneralizedSpeed", -1, 0, "variable...", CORE, gen_speeds, 0, CMD_NO_N, NULL)
FUNCTION("SetGeneralizedSpeeds", -1, 0, "variable...", CORE, gen_speeds, 0, CMD_NO_N, NULL)
FUNCTION("SetGeneralizedCoordinate", -1, 0, "variable...", CORE, gen_coords, 0, CMD_NO_N, NULL)
FUNCTION("SetGeneralizedCoordinates", -1, 0, "variable...", CORE, gen_coords, 0, CMD_NO_N, NULL)

/* ---- functions of vectors and the symbolic commands (7.5-7.9), cmd_fn.c ---- */
FUNCTION("System", 1, CMD_MANY, "body|particle...", CORE, system, 0, CMD_COUNT_SELECTS, NULL)
FUNCTION("Dot", 2, 2, "vector|dyadic|array|matrix, vector|dyadic|array|matrix", CORE, dot_cross, 0, CMD_NO_N, "2 arguments")
FUNCTION("Cross", 2, 2, "vector|array|matrix, vector|array|matrix", CORE, dot_cross, 1, CMD_NO_N, "2 arguments")
FUNCTION("Express", 2, 2, "vector|dyadic|array|matrix, frame", CORE, express, 0, CMD_NO_N, "a vector or dyadic and a frame")
FUNCTION("GetMagnitude", 1, 1, "vector", CORE, magnitude, 0, CMD_NO_N, "one vector")
FUNCTION("GetMagnitudeSquared", 1, 1, "vector", CORE, magnitude, 1, CMD_NO_N, "one vector")
FUNCTION("GetUnitVector", 1, 1, "vector", CORE, magnitude, 2, CMD_NO_N, "one vector")
FUNCTION("GetAngleBetweenVectors", 2, 2, "vector, vector", CORE, angle_between, 0, CMD_NO_N, "2 vectors")
FUNCTION("GetAngleBetweenUnitVectors", 2, 2, "vector, vector", CORE, angle_between, 1, CMD_NO_N, "2 vectors")
FUNCTION("Dt", 1, CMD_MANY, "scalar|vector|array|matrix, [frame]", CORE, dt_vec, 0, CMD_NO_N | CMD_COUNT_SELECTS, NULL)
FUNCTION("D", 2, 2, "scalar|vector|array|matrix, scalar|array|matrix", CORE, d_vec, 0, CMD_NO_N | CMD_COUNT_SELECTS, NULL)
FUNCTION("Explicit", 1, CMD_MANY, "scalar|vector|array", CORE, explicit_val, 0, CMD_NO_N | CMD_COUNT_SELECTS, NULL)
FUNCTION("Expand", 1, CMD_MANY, "scalar|vector|array|matrix", CORE, each, 0, CMD_NO_N | CMD_COUNT_SELECTS | CMD_REDEFINES, NULL)
FUNCTION("Factor", 1, CMD_MANY, "scalar|vector|array|matrix, [scalar...]", CORE, each, 0,
         CMD_NO_N | CMD_COUNT_SELECTS | CMD_REDEFINES, NULL)
FUNCTION("FactorQuadratic", 1, CMD_MANY, "scalar|vector|array|matrix, [scalar...]", CORE, each, 0,
         CMD_NO_N | CMD_COUNT_SELECTS | CMD_REDEFINES, NULL)
FUNCTION("FactorLinear", 1, CMD_MANY, "scalar|vector|array|matrix, [scalar...]", CORE, each, 0,
         CMD_NO_N | CMD_COUNT_SELECTS | CMD_REDEFINES, NULL)
FUNCTION("GetCoefficient", 2, CMD_MANY, "scalar|array|matrix, scalar...", CORE, coefficient, 0, CMD_NO_N,
         "equations and the names whose coefficients are wanted")
FUNCTION("Evaluate", 1, CMD_MANY, "scalar|vector|array|matrix, [name=scalar...]", CORE, each, 0, CMD_NO_N | CMD_COUNT_SELECTS,
         NULL)
FUNCTION("EvaluateToNumber", 1, CMD_MANY, "scalar|vector|array|matrix, [name=scalar+unit...]", CORE, each, 0,
         CMD_NO_N | CMD_COUNT_SELECTS | CMD_AT_INPUT, NULL)
FUNCTION("EvaluateAtInput", 1, CMD_MANY, "scalar|vector|array|matrix, [name=scalar+unit...]", CORE, each, 0,
         CMD_NO_N | CMD_COUNT_SELECTS | CMD_AT_INPUT, NULL)
SCALAR("Evaluate", 1, CMD_MANY, "scalar, [name=scalar...]", CORE, evaluate, 0, CMD_RAW_ARGS)
SCALAR("sqrt", 1, 1, "scalar", CORE, sqrt, 0, 0)
SCALAR("Squared", 1, 1, "scalar", CORE, sqrt, 1, 0)
SCALAR("Dt", -1, 0, "scalar", CORE, dt, 0, 0)
SCALAR("D", 2, 2, "scalar, scalar", CORE, d, 0, 0)
SCALAR("Explicit", 1, CMD_MANY, "scalar", CORE, explicit, 0, 0)
SCALAR("Expand", 1, 1, "scalar", CORE, expand, 0, 0)
SCALAR("Factor", 1, CMD_MANY, "scalar, [scalar...]", CORE, factor, 0, 0)
SCALAR("FactorQuadratic", 1, CMD_MANY, "scalar, [scalar...]", CORE, factor, 0, 0)
SCALAR("FactorLinear", 1, CMD_MANY, "scalar, [scalar...]", CORE, factor, 0, 0)
SCALAR("EvaluateToNumber", 1, CMD_MANY, "scalar, [name=scalar+unit...]", CORE, to_number, 0, CMD_AT_INPUT | CMD_RAW_ARGS)
SCALAR("EvaluateAtInput", 1, CMD_MANY, "scalar, [name=scalar+unit...]", CORE, to_number, 0, CMD_AT_INPUT | CMD_RAW_ARGS)
SCALAR("Input", 1, 1, "scalar", CORE, input_value, 0, 0)
FUNCTION("DtDt", 1, CMD_MANY, "scalar|vector|array|matrix, [frame]", CORE, dtdt, 0, CMD_NO_N | CMD_COUNT_SELECTS, NULL)

/* ---- matrices (0.9), cmd_matrix.c ---- */
FUNCTION("GetTranspose", 1, 1, "matrix|array|scalar", CORE, transpose, 0, CMD_NO_N, "one matrix")
FUNCTION("GetDeterminant", 1, 1, "matrix|scalar", CORE, det_trace, 0, CMD_NO_N, "one square matrix")
FUNCTION("GetTrace", 1, 1, "matrix|scalar", CORE, det_trace, 1, CMD_NO_N, "one square matrix")
FUNCTION("GetInverse", 1, 1, "matrix|scalar", CORE, inverse, 0, CMD_NO_N, "one square matrix")
FUNCTION("GetElement", 2, 3, "matrix|array, scalar|range, [scalar|range]", CORE, element, 0, CMD_NO_N,
         "a matrix and one or two indices or ranges")
FUNCTION("GetRows", 1, CMD_MANY, "matrix|array, [scalar|range...]", CORE, rows_cols, 0, CMD_NO_N, NULL)
FUNCTION("GetColumns", 1, CMD_MANY, "matrix|array, [scalar|range...]", CORE, rows_cols, 1, CMD_NO_N, NULL)
FUNCTION("GetIdentityMatrix", 1, 2, "scalar, [scalar]", CORE, identity_zero, 0, CMD_NO_N, "one or two sizes")
FUNCTION("GetZeroMatrix", 1, 2, "scalar, [scalar]", CORE, identity_zero, 1, CMD_NO_N, "one or two sizes")
FUNCTION("GetDiagonalMatrix", 1, 3, "array|matrix|scalar, [scalar], [scalar]", CORE, diagonal, 0, CMD_NO_N,
         "an array or a square matrix, or one or two sizes and the diagonal element")
FUNCTION("GetEigen", 1, 2, "matrix|dyadic, [name]", CORE, eigen, 0, CMD_NO_N,
         "a square matrix or a dyadic, and optionally a name for the eigenvectors")

/* ---- linearization (7.9), cmd_lin.c ---- */
FUNCTION("Linearize", -1, 0, "scalar|vector|array|matrix, name[=scalar+unit]...", CORE, linearize, LIN_01, CMD_NO_N, NULL)
FUNCTION("Linearize0", -1, 0, "scalar|vector|array|matrix, name[=scalar+unit]...", CORE, linearize, LIN_0, CMD_NO_N, NULL)
FUNCTION("Linearize1", -1, 0, "scalar|vector|array|matrix, name[=scalar+unit]...", CORE, linearize, LIN_1, CMD_NO_N, NULL)
FUNCTION("GetTaylorSeries", -1, 0, "scalar|vector|array|matrix, range, name[=scalar+unit]...", CORE, linearize, LIN_TAYLOR, CMD_NO_N,
         NULL)

/* ---- the statements of Autolev 4.1 that MotionGenesis does not have (language.md 12): the first
 * statement that only one dialect has chooses it (parser/dialect.c); in a MotionGenesis file they are
 * unknown, with the hint `(an Autolev 4.1 statement)`.  `Newtonian`, the plurals (`Constants`,
 * `Particles`, ...), `Input`, `Output` are valid in both and decide nothing. ---- */
AUTOLEV("FRAMES", AL_WORD)
AUTOLEV("BODIES", AL_WORD)
AUTOLEV("MOTIONVARIABLES", AL_WORD)
AUTOLEV("AUTOZ", AL_WORD)
AUTOLEV("MASS", AL_WORD)
AUTOLEV("INERTIA", AL_WORD)
AUTOLEV("SIMPROT", AL_CALL)
AUTOLEV("KANE", AL_CALL)
AUTOLEV("FR", AL_CALL)
AUTOLEV("FRSTAR", AL_CALL)
AUTOLEV("V2PTS", AL_CALL)
AUTOLEV("A2PTS", AL_CALL)

/* ---- LATER (language.md, "How to read this document") ---- */
FUNCTION("Zee", -1, 0, "any", LATER, none, 0, 0, NULL)
FUNCTION("Factorial", -1, 0, "scalar", LATER, none, 0, 0, NULL)
FUNCTION("Spline", -1, 0, "any...", LATER, none, 0, 0, NULL)
FUNCTION("randomInteger", -1, 0, "any...", LATER, none, 0, 0, NULL)
METHOD("AddForceInverseSquare", RV_POINTS | RV_BODY, -1, 0, "any...", LATER, none, 0, 0, NULL, NULL, NULL)
METHOD("AddForceLinearActuator", RV_POINTS | RV_BODY, -1, 0, "any...", LATER, none, 0, 0, NULL, NULL, NULL)
METHOD("GetGeneralizedMomentum", RV_MASSES, -1, 0, "-", LATER, none, 0, 0, NULL, NULL, NULL)
METHOD("GetInertiaMatrix", RV_MASSES, -1, 0, "any...", LATER, none, 0, 0, NULL, NULL, NULL)
METHOD("GetEnergyCheckKane", RV_SYSTEM, -1, 0, "any...", LATER, none, 0, 0, NULL, NULL, NULL)
METHOD("GetMomentOfInertia", RV_MASSES, -1, 0, "any...", LATER, none, 0, 0, NULL, NULL, NULL)
METHOD("SetRodriguesParameterODE", RV_FRAMES, -1, 0, "frame, variable...", LATER, none, 0, 0, NULL, NULL, NULL)
METHOD("SetPoissonParameterODE", RV_FRAMES, -1, 0, "frame, variable...", LATER, none, 0, 0, NULL, NULL, NULL)

#undef KEYWORD
#undef STATEMENT
#undef METHOD
#undef FUNCTION
#undef SCALAR
#undef MATH
#undef MATH_AS
#undef SETTING
#undef PREDEFINED
#undef AUTOLEV
