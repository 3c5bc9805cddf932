% seed (issue 16): the older constraint form of language.md 6.1, Dependent[...] and Constrain
Variable u1', u2'
u1' = -u1
Dependent[1] = u1 - 2*u2
Constrain(Dependent[u2])
Input u1 = 1, tFinal = 1
