% Corpus 1: a driven spring-mass-damper. A block Q slides along Nx>, held by a spring and a
% damper to No and pushed by F0*sin(W*t); compared with the closed-form solution.
NewtonianFrame N
Particle       Q
Variable       s''
Constant       k = 100 N/m, c = 2 N*s/m, L0 = 0.5 m, F0 = 5 N, W = 6 rad/s
Q.SetMass( m = 1.5 kg )
Q.Translate( No, (L0 + s)*Nx> )
Q.AddForceSpring( No, k, L0 )
Q.AddForceDamper( No, c )
Q.AddForce( F0*sin(W*t)*Nx> )
Zero = Dot( Q.GetDynamics(), Nx> )
Solve( Zero, s'' )
% the closed form: transient plus steady state
Constant       s0 = 0.1 m, v0 = 0 m/s
wn = sqrt(k/m)
zeta = c/(2*sqrt(k*m))
wd = wn*sqrt(1 - zeta^2)
Xp = F0/sqrt((k - m*W^2)^2 + (c*W)^2)
ph = atan2(c*W, k - m*W^2)
Ac = s0 + Xp*sin(ph)
Bc = (v0 - Xp*W*cos(ph) + zeta*wn*Ac)/wd
Sc = exp(-zeta*wn*t)*(Ac*cos(wd*t) + Bc*sin(wd*t)) + Xp*sin(W*t - ph)
Err = s - Sc
Input  s = 0.1 m, s' = 0 m/s
Input  tFinal = 10 s, tStep = 0.05 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, s m, Sc m, Err m
ODE()  driven_smd
