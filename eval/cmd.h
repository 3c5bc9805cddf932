/* eval/cmd.h - the table of commands and the helpers shared by the command
 * families of eval/: cmd_decl.c (declarations of objects, assignments to
 * kinematic and force names), cmd_kin.c (rotations, Translate, Set*Velocity),
 * cmd_mass.c (SetMass, SetInertia), cmd_force.c (forces and torques),
 * cmd_get.c (the getters of points, frames and sets), cmd_dyn.c (generalized
 * speeds, Kane, Lagrange), cmd_fn.c (the vector and symbolic functions).
 * cmd.c holds the table and chooses a command's handler from it, as Lua
 * registers its library functions with luaL_Reg: adding a command is one
 * line of the table and its handler. */
#ifndef MGC_EVAL_CMD_H
#define MGC_EVAL_CMD_H

#include "eval_int.h"

/* A row of the command table (base/command_list.h) with its handler bound (cmd.c) */
typedef struct Cmd Cmd;
/* METHOD and FUNCTION: r is the receiver (NULL for a FUNCTION); NULL for a statement or an error */
typedef Val *CmdFn(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc);
/* SCALAR and MATH_AS: args[0..n-1] are the lowered arguments (NULL with CMD_RAW_ARGS) */
typedef Ex *CmdScalarFn(Eval *ev, Ast *call, Ex **args, int n, const Cmd *c, LowerCtx *lc);
/* KEYWORD (call NULL) and STATEMENT */
typedef void CmdStmtFn(Eval *ev, Stmt *s, Ast *call, const Cmd *c);

struct Cmd {
    const char *name;
    CmdKind kind;
    CmdTag tag;
    unsigned recv;              /* METHOD: the receivers it accepts (RV_*) */
    int lo, hi;                 /* argument count, checked before the handler; lo < 0: the handler checks */
    const char *args;           /* the kinds of the arguments (mgc --commands) */
    const char *usage;          /* the message "Name expects <usage>" for a wrong count */
    CmdFn *fn;                  /* METHOD, FUNCTION */
    CmdScalarFn *sfn;           /* SCALAR, MATH_AS */
    CmdStmtFn *stfn;            /* KEYWORD, STATEMENT, SETTING */
    int variant;                /* a choice within a handler; KEYWORD: its Keyword; MATH: its FnId */
    unsigned flags;             /* CMD_* (base/commands.h) */
    const char *what;           /* getters of 7.8: what a massless member of System(...) has none of */
    const char *why;            /* after "'P' is a point; " for a receiver not in recv (%s: the command) */
};

/* the variants of the shared handlers (the variant column of base/command_list.h) */
enum { ROT_X = 0, ROT_Y = 1, ROT_Z = 2, ROT_SEQ = 3, ROT_AXIS = 3, ROT_NEG = 4, ROT_MATRIX = 8 };  /* cmd_rotate */
enum { KIN_VEL = 1, KIN_ACC = 2 };                      /* cmd_angular, cmd_set_velocity */
enum { TR_TRANSLATE, TR_SETPOS, TR_POSVEL };           /* cmd_translate */
enum {                                                  /* cmd_set_getter */
    GET_MASS, GET_KINETIC_ENERGY, GET_LINEAR_MOMENTUM, GET_ANGULAR_MOMENTUM, GET_CM_POSITION,
    GET_GRAVITY_POTENTIAL, GET_POWER, GET_DYNAMICS, GET_RESULTANT_FORCE, GET_RESULTANT_MOMENT
};

/* the table, ended by a NULL name */
extern const Cmd cmd_table[];
/* the CORE row for name written as kind, or NULL */
const Cmd *cmd_find(const char *name, CmdKind kind);
/* the first row of this name, of any kind and tag, or NULL */
const Cmd *cmd_named(const char *name);
/* the row of a statement keyword */
const Cmd *cmd_keyword(Keyword kw);
/* the first row of this name with this tag (LATER, IGNORED), or NULL */
const Cmd *cmd_tagged(const char *name, CmdTag tag);
/* the RV_* bit of a receiver's value, or 0 when it is no object */
unsigned cmd_receiver_class(const Val *r);
/* "a frame, a rigid body", for messages and listings */
const char *cmd_receivers_text(unsigned recv);

/* ---- helpers shared by the families (cmd.c) ---- */
int cmd_ensure_mech(Eval *ev);
Val *cmd_fail(Loc loc, LowerCtx *lc);           /* mech->err at loc */
int cmd_need_N(Loc loc, LowerCtx *lc);
int cmd_has_word(const char *s, const char *w);
const char *cmd_object_desc(Val *v);
const char *cmd_val_name(Val *v, Ast *a);
Val *cmd_arg(Eval *ev, Ast *a, LowerCtx *lc);
Val *cmd_arg_of(Eval *ev, Ast *a, VKind want, const char *cmd, LowerCtx *lc);
Ex  *cmd_unit_arg(Eval *ev, Ast *a, UDim want, const char *cmd, const char *desc, LowerCtx *lc);
Vec *cmd_arg_vec(Eval *ev, Ast *a, const char *cmd, LowerCtx *lc);
Ex *cmd_arg_scalar(Eval *ev, Ast *a, const char *cmd, LowerCtx *lc);
Frame *cmd_arg_frame(Eval *ev, Ast *a, LowerCtx *lc);
Point *cmd_arg_point(Eval *ev, Ast *a, LowerCtx *lc);
int cmd_nargs(Ast *call, int lo, int hi, const char *usage, LowerCtx *lc);
void cmd_respond_vec(Eval *ev, const char *name, Vec *v);
void cmd_respond_ex(Eval *ev, const char *name, Ex *e);
Val *cmd_array_of(int n, Ex **x);
Ex *cmd_explicit_cb(Ex *e, void *ctx);
ObjSet *cmd_as_set(Val *r, Ast *recv, const char *what, LowerCtx *lc);

/* ---- handlers, by family ---- */
/* cmd_kin.c */
/* form the velocities Translate deferred, before a kinematic definition changes (cmd_kin.c) */
void cmd_kin_freeze(void);
int cmd_set_angular(Eval *ev, Frame *b, Frame *a, Vec *w, int vel, int acc, Loc at, Loc loc, const char *redefined,
                    LowerCtx *lc);
CmdFn cmd_rotate, cmd_rotation_ode, cmd_translate, cmd_set_velocity, cmd_angular;
/* cmd_mass.c */
CmdFn cmd_set_mass, cmd_set_inertia;
/* cmd_force.c */
CmdFn cmd_add_force, cmd_spring_damper, cmd_gravity, cmd_add_torque;
/* cmd_get.c */
CmdFn cmd_set_getter, cmd_frame_getter, cmd_rotation_matrix, cmd_partial_angular, cmd_point_position, cmd_point_velocity,
    cmd_partial_velocity;
/* cmd_dyn.c */
CmdFn cmd_kane, cmd_lagrange, cmd_gen_speeds, cmd_gen_coords;
PtrVec cmd_independent_speeds(Eval *ev);
/* cmd_fn.c */
CmdFn cmd_each, cmd_system, cmd_dot_cross, cmd_express, cmd_magnitude, cmd_angle_between, cmd_dt_vec, cmd_d_vec, cmd_explicit_val,
    cmd_dtdt;
CmdScalarFn cmd_evaluate, cmd_sqrt, cmd_dt, cmd_d, cmd_explicit, cmd_expand, cmd_factor, cmd_to_number, cmd_degrees_in,
    cmd_degrees_out;
/* eval.c: the statement keywords and the commands written as statements */
CmdStmtFn stmt_constants, stmt_variables, stmt_specified, stmt_inputs, stmt_outputs, stmt_output_plots, stmt_unit_system,
    stmt_objects, stmt_solve, stmt_echo, stmt_constrain, stmt_animate, stmt_setinput, stmt_unit_system_call, stmt_ignored,
    stmt_setting;

#endif
