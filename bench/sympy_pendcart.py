"""bench/sympy_pendcart.py - the pendulum on a cart of bench/gen_chain.sh, derived with
sympy.physics.mechanics.KanesMethod, for comparison with mgc's derivation time.

    /usr/bin/python3 bench/sympy_pendcart.py N      ->  "sympy_s=T"

Same model: cart C (mass mc) on N.x with coordinate x, links of length L at absolute angles
q1..qn about N.z, point mass m at P_i = P_(i-1) - L*A_i.y, gravity -g*N.y; speeds
u0 = x', ui = qi'.  The time is the derivation only (points, velocities, KanesMethod and
kanes_equations, which forms the mass matrix and forcing vector), not code generation:
mgc's time also includes writing the C.  Optional: the bench skips it when sympy is missing.
"""
import sys
import time


def main():
    n = int(sys.argv[1])
    t0 = time.perf_counter()
    import sympy as sm
    import sympy.physics.mechanics as me
    t_import = time.perf_counter() - t0

    t0 = time.perf_counter()
    mc, m, L, g = sm.symbols('mc m L g')
    q = me.dynamicsymbols('x q1:%d' % (n + 1))
    u = me.dynamicsymbols('u0:%d' % (n + 1))
    N = me.ReferenceFrame('N')
    O = me.Point('O')
    O.set_vel(N, 0)
    C = O.locatenew('C', q[0] * N.x)
    C.set_vel(N, u[0] * N.x)
    particles = [me.Particle('Pc', C, mc)]
    loads = [(C, -mc * g * N.y)]
    prev = C
    for i in range(1, n + 1):
        A = N.orientnew('A%d' % i, 'Axis', (q[i], N.z))
        A.set_ang_vel(N, u[i] * N.z)
        P = prev.locatenew('P%d' % i, -L * A.y)
        P.v2pt_theory(prev, N, A)
        particles.append(me.Particle('Pa%d' % i, P, m))
        loads.append((P, -m * g * N.y))
        prev = P
    kd = [q[i].diff() - u[i] for i in range(n + 1)]
    kane = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    fr, frstar = kane.kanes_equations(particles, loads)
    M = kane.mass_matrix
    F = kane.forcing
    t_derive = time.perf_counter() - t0
    print("sympy_s=%.6f import_s=%.3f rows=%d" % (t_derive, t_import, M.shape[0] + 0 * len(F)))


if __name__ == '__main__':
    main()
