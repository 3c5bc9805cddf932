#!/bin/sh
# bench/gen_chain.sh - writes the benchmark models of issue 8 as MotionGenesis scripts.
#
#   sh bench/gen_chain.sh pendcart N kane|lagrange [solve|ode] [NAME]  > NAME.mg
#   sh bench/gen_chain.sh chain3d  N [solve|ode] [NAME]                 > NAME.mg
#   sh bench/gen_chain.sh pendcartd N kane|lagrange [solve|ode] [NAME] > NAME.mg
#
# pendcart: planar n-link pendulum on a cart.  Particle C (mass mc) slides on Nx> (x);
#   n massless links of length L with absolute angles q1..qn about Nz> (RigidFrame Ai,
#   Ai.RotateZ(N, qi)); a point mass m at the end of every link,
#   Pi.Translate(P(i-1), -L*Aiy>) (P0 = C), so qi = 0 hangs straight down and is stable
#   under gravity -g*Ny>.  kane: System.AddForceGravity(-g*Ny>) and GetDynamicsKane;
#   lagrange: U = System.GetForceGravityPotentialEnergy(-g*Ny>, No) and
#   GetDynamicsLagrange(SystemPotential = U).
# pendcartd: the same pendulum on a cart as users write it, with a mass and a length of its
#   own for every link: constants m1..mn (0.5 + 0.05*(i mod 5) kg) and L1..Ln
#   (0.4 + 0.05*(i mod 3) m) instead of one m and one L.
# chain3d: n rigid bodies B1..Bn, each with mass mB and a full inertia matrix about Bicm
#   (three moments and three products; a physical one: the moments satisfy the triangle
#   inequality, which Simbody checks -- Iyy was 0.025 before issue 18, above Ixx + Izz), revolute joints alternately about X and Y
#   (Bi.RotateX(B(i-1), qi) for odd i, RotateY for even i; B0 = N); Bio is at the tip of
#   B(i-1) (Bio.Translate(B(i-1)o, -L*B(i-1)z>)), Bicm at Bio + (a*Bix> - L/2*Biz>);
#   gravity -g*Nz>, Kane.
# solve: Solve(eqs, x'', q1'', ...) then ODE() NAME (symbolic solution in the C);
# ode:   ODE(eqs, x'', q1'', ...) NAME (the C builds the mass matrix and factors it at
#        every right-hand side).  Default: solve for pendcart with n <= 2 (Cramer's rule;
#        as fast as ode there), ode otherwise (the closed forms of mgc's symbolic
#        Gaussian elimination grow quickly; bench/README.md has the figures).
# NAME defaults to pendcart_kane_N, pendcart_lagrange_N or chain3d_N.
#
# The state vector mgc builds is x, q1..qn, x', q1'..qn' (pendcart) or q1..qn, q1'..qn'
# (chain3d); bench/harness.c checks the names before it uses them.
set -eu

usage() {
    echo "usage: $0 pendcart N kane|lagrange [solve|ode] [NAME]" >&2
    echo "       $0 chain3d N [solve|ode] [NAME]" >&2
    exit 2
}

[ $# -ge 2 ] || usage
model=$1
distinct=0
[ "$model" = pendcartd ] && { model=pendcart; distinct=1; }
n=$2
case $n in ''|*[!0-9]*) usage ;; esac
[ "$n" -ge 1 ] || usage

case $model in
pendcart)
    [ $# -ge 3 ] || usage
    method=$3
    case $method in kane|lagrange) ;; *) usage ;; esac
    form=${4:-auto}
    if [ $distinct = 1 ]; then name=${5:-pendcartd_${method}_$n}; else name=${5:-pendcart_${method}_$n}; fi
    ;;
chain3d)
    method=kane
    form=${3:-auto}
    name=${4:-chain3d_$n}
    ;;
*) usage ;;
esac
case $form in
auto) if [ "$model" = pendcart ] && [ "$n" -le 2 ]; then form=solve; else form=ode; fi ;;
solve|ode) ;;
*) usage ;;
esac

awk -v model="$model" -v distinct="$distinct" -v n="$n" -v method="$method" -v form="$form" -v name="$name" '
function unknowns(   s, i) {
    s = (model == "pendcart") ? "x'"''"'" : ""
    for (i = 1; i <= n; i++)
        s = s (s == "" ? "" : ", ") "q" i "'"''"'"
    return s
}
# a comma-separated list of prefix1..prefixn, several statements of at most 10 names
function decl(kw, prefix, extra,   i, s) {
    s = extra
    for (i = 1; i <= n; i++) {
        s = s (s == "" ? "" : ", ") prefix i
        if (i % 10 == 0 || i == n) {
            print kw "  " s
            s = ""
        }
    }
}
BEGIN {
    if (model == "pendcart") {
        printf "%% %s: planar %d-link pendulum on a cart%s (%s, %s); written by bench/gen_chain.sh\n", name, n,
            distinct ? ", a mass and a length per link" : "",
            method == "kane" ? "Kane" : "Lagrange", form == "solve" ? "Solve" : "ODE(eqs, unknowns)"
        print "NewtonianFrame N"
        decl("RigidFrame", "A", "")
        decl("Particle  ", "P", "C")
        if (distinct) {
            print "Constant  mc = 1 kg, g = 9.81 m/s^2"
            for (i = 1; i <= n; i++)
                printf "Constant  m%d = %.2f kg, L%d = %.2f m\n", i, 0.5 + 0.05 * (i % 5), i, 0.4 + 0.05 * (i % 3)
        } else
            print "Constant  mc = 1 kg, m = 0.5 kg, L = 0.5 m, g = 9.81 m/s^2"
        for (i = 1; i <= n; i += 10) {
            s = (i == 1) ? "x'"''"'" : ""
            for (j = i; j < i + 10 && j <= n; j++)
                s = s (s == "" ? "" : ", ") "q" j "'"''"'"
            print "Variable  " s
        }
        print "C.SetMass( mc )"
        for (i = 1; i <= n; i++) print "P" i ".SetMass( m" (distinct ? i : "") " )"
        for (i = 1; i <= n; i++) print "A" i ".RotateZ( N, q" i " )"
        print "C.Translate( No, x*Nx> )"
        for (i = 1; i <= n; i++)
            print "P" i ".Translate( " (i == 1 ? "C" : "P" (i - 1)) ", -L" (distinct ? i : "") "*A" i "y> )"
        if (method == "kane") {
            print "System.AddForceGravity( -g*Ny> )"
            eq = "Kane"
            print "Kane = System.GetDynamicsKane()"
        } else {
            eq = "Lag"
            print "U = System.GetForceGravityPotentialEnergy( -g*Ny>, No )"
            print "Lag = System.GetDynamicsLagrange( SystemPotential = U )"
        }
        # a smooth, small initial shape: every link 0.1 to 0.3 rad off the vertical
        s = "x = 0 m, x'"'"' = 0 m/s"
        print "Input  " s
        for (i = 1; i <= n; i++)
            printf "Input  q%d = %.4f rad, q%d'"'"' = 0 rad/s\n", i, 0.2 + 0.1 * sin(i), i
    } else {
        printf "%% %s: 3-D chain of %d rigid bodies, revolute joints about X and Y in turn (Kane, %s);\n", name, n,
            form == "solve" ? "Solve" : "ODE(eqs, unknowns)"
        print "% written by bench/gen_chain.sh"
        print "NewtonianFrame N"
        decl("RigidBody ", "B", "")
        print "Constant  mB = 1 kg, L = 0.4 m, a = 0.02 m, g = 9.81 m/s^2"
        print "Constant  Ixx = 0.02 kg*m^2, Iyy = 0.022 kg*m^2, Izz = 0.004 kg*m^2"
        print "Constant  Ixy = 0.001 kg*m^2, Iyz = 0.0005 kg*m^2, Izx = 0.0008 kg*m^2"
        for (i = 1; i <= n; i += 10) {
            s = ""
            for (j = i; j < i + 10 && j <= n; j++)
                s = s (s == "" ? "" : ", ") "q" j "'"''"'"
            print "Variable  " s
        }
        for (i = 1; i <= n; i++)
            print "B" i ".SetMassInertia( mB, Ixx, Iyy, Izz, Ixy, Iyz, Izx )"
        for (i = 1; i <= n; i++)
            print "B" i ".Rotate" (i % 2 ? "X" : "Y") "( " (i == 1 ? "N" : "B" (i - 1)) ", q" i " )"
        print "B1o.Translate( No, 0> )"
        for (i = 2; i <= n; i++)
            print "B" i "o.Translate( B" (i - 1) "o, -L*B" (i - 1) "z> )"
        for (i = 1; i <= n; i++)
            print "B" i "cm.Translate( B" i "o, a*B" i "x> - L/2*B" i "z> )"
        print "System.AddForceGravity( -g*Nz> )"
        eq = "Kane"
        print "Kane = System.GetDynamicsKane()"
        for (i = 1; i <= n; i++)
            printf "Input  q%d = %.4f rad, q%d'"'"' = 0 rad/s\n", i, 0.3 * sin(i + 0.5), i
    }
    print "Input  tFinal = 10 s, tStep = 0.01 s"
    if (model == "pendcart") print "Output t s, x m, q1 rad"
    else print "Output t s, q1 rad"
    if (form == "solve") {
        print "Solve( " eq ", " unknowns() " )"
        print "ODE() " name
    } else {
        print "ODE( " eq ", " unknowns() " ) " name
    }
}'
