NewtonianFrame N
Point Tip
K = Tip.GetKineticEnergy()
