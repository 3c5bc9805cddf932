% language.md 11.2: Echo prints a scalar, vector, dyadic, matrix or array
NewtonianFrame N
Echo( Nx>, N )
