% GetStaticsKane of forces written with a named quantity: mgc aborted (free() of arena memory in kane_at_rest, mech/kane.c)
NewtonianFrame N
RigidBody A
Variable qA', TA
Constant L = 1 m, mA = 2 kg, g = 9.8 m/s^2, k = 3 N*m/rad
A.RotateZ(N, qA)
Acm.Translate(No, L*Ax>)
A.SetMass(mA)
A.SetInertia(Acm, 0, 0, 0)
Acm.AddForce(-mA*g*Ny>)
Tspring = -k*qA + TA
A.AddTorque(Tspring*Nz>)
SetGeneralizedSpeed(qA')
Stat = System.GetStaticsKane()
