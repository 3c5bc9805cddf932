% a wheel that rolls without slipping: x' follows from phi' (a motion constraint)
NewtonianFrame N
RigidBody W
Constant Rw = 0.3 m, m = 2 kg, J = 0.1 kg*m^2
Variable x', phi''
W.SetMass(m)
W.SetInertia(Wcm, J, J, J)
W.RotateZ(N, -phi)
Wcm.Translate(No, x*Nx> + Rw*Ny>)
Roll = x' - Rw*phi'
SolveDt(Roll, x')
Lag = System.GetDynamicsLagrange()
Solve(Lag, phi'')
Input x = 0 m, phi = 0 rad, phi' = 1 rad/s, tFinal = 1 s
Output t, x
ODE() wheel
