% found by tests/gen (issue 26): Solve of Lagrange's equations of three bodies and a particle
% (4 unknowns, Cramer's rule by minors): a minor without the replaced column that the
% determinant's pass never reached (a zero coefficient) was NULL, a SIGSEGV in minor_det;
% mgc --check now agrees with Kane and Gibbs-Appell to 1e-15
NewtonianFrame N
RigidBody B1, B2, B3
Particle Q1
RigidFrame A1, A2
Points P1( N )
Constant m0 = 1 kg, L0 = 1 m, T0 = 1 s
Constant Len = 0.5 ft, k = 10 N/m, F0 = 1.5 N, Tq = 0.2 J, th0 = 0.3 rad, v0 = 0.7 m/s
Variable qB1'', qB2'', qB3'', xQ1'', y1'
B1.SetMassInertia(mB1 = 0.75 kg, 1 kg*m^2, 2 kg*m^2, 3 kg*m^2)
B2.SetMass(mB2 = 0.5 kg)
B3.SetMassInertia(mB3 = 0.5 lbm, 1 kg*m^2, 2 kg*m^2, 3 kg*m^2)
Q1.SetMass(mQ1 = .5 lbm)
A2.RotateY(N, 0.2*t/T0)
B1.RotateX(A2, qB1)
B1cm.Translate(P1, Len*B1x>)
B2.RotateY(B1, qB2)
B2cm.Translate(B1cm, Len*B2x>)
B2o.Translate(B2cm, 0>)
B3.RotateZ(B2, qB3)
B3cm.Translate(B2cm, Len*B3x>)
Q1.Translate(B2o, xQ1*B1x> + Len*A2y>)
Dyn = GetDynamicsLagrange()
Solve(Dyn, qB1'', qB2'', qB3'', xQ1'')
