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

/* the receivers a command accepts (a set of these bits) */
enum {
    RV_FRAME = 1,               /* a frame that is not a body (N, RigidFrame) */
    RV_BODY = 2,                /* a RigidBody */
    RV_POINT = 4,               /* a point that is not a particle (Point, No, Bcm) */
    RV_PARTICLE = 8,            /* a Particle */
    RV_SYSTEM = 16,             /* System or System(...) */
    RV_FRAMES = RV_FRAME | RV_BODY,
    RV_POINTS = RV_POINT | RV_PARTICLE,
    RV_MASSES = RV_BODY | RV_PARTICLE | RV_SYSTEM,
    RV_OBJECTS = RV_FRAMES | RV_POINTS
};

/* how a command is written */
typedef enum CmdKind {
    CMD_METHOD,                 /* Receiver.Name(args) */
    CMD_FUNC,                   /* Name(args), arguments of any kind (vectors, frames, ...) */
    CMD_SCALAR                  /* Name(args), scalar arguments, a scalar result */
} CmdKind;

/* flags */
enum {
    CMD_NO_N = 1,               /* needs no NewtonianFrame (mass and inertia, language.md 1.1) */
    CMD_OWN_RECV = 2,           /* the handler explains a receiver it does not accept */
    CMD_RAW_ARGS = 4,           /* CMD_SCALAR: the handler reads the arguments itself */
    CMD_COUNT_SELECTS = 8       /* FUNC: the entry is only for lo..hi arguments (else the SCALAR one) */
};

typedef struct Cmd Cmd;
/* METHOD and FUNC: r is the receiver (NULL for a FUNC); NULL for a statement or an error */
typedef Val *CmdFn(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc);
/* SCALAR: args[0..n-1] are the lowered arguments (NULL with CMD_RAW_ARGS) */
typedef Ex *CmdScalarFn(Eval *ev, Ast *call, Ex **args, int n, const Cmd *c, LowerCtx *lc);

struct Cmd {
    const char *name;
    CmdKind kind;
    unsigned recv;              /* METHOD: the receivers it accepts (RV_*) */
    int lo, hi;                 /* argument count, checked before the handler; lo < 0: the handler checks */
    const char *usage;          /* the message "Name expects <usage>" for a wrong count */
    CmdFn *fn;
    CmdScalarFn *sfn;
    int variant;                /* a choice within a handler (SetMassInertia's mass, Dot or Cross, ...) */
    unsigned flags;
    const char *what;           /* getters of 7.8: what a massless member of System(...) has none of */
    const char *why;            /* after "'P' is a point; " for a receiver not in recv (%s: the command) */
};

/* the table, ended by a NULL name */
extern const Cmd cmd_table[];
/* the entry for name written as kind, or NULL */
const Cmd *cmd_find(const char *name, CmdKind kind);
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
CmdFn cmd_each, cmd_system, cmd_dot_cross, cmd_express, cmd_magnitude, cmd_angle_between, cmd_dt_vec, cmd_d_vec, cmd_explicit_val;
CmdScalarFn cmd_evaluate, cmd_sqrt, cmd_dt, cmd_d, cmd_explicit, cmd_expand, cmd_factor, cmd_to_number;

#endif
