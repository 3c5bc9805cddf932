% language.md 7.5, 0.8: Dt of an array applies to each element; a vector element needs the frame
% (mgc crashed here before)
NewtonianFrame N
Variable q'
v[1] = q*Nx>
a = Dt( v )
