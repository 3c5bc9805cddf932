NewtonianFrame N
Particle Bob
Bob.SetMass(m = 1 kg)
Bob.Translate(No, 0>)
Bob.AddForceGravty(-9.8*Ny>)
Bob.AddForceInverseSquare(No, 1)
x = System.GetKinticEnergy()
Bob.Frobnicate(1)
