# Writes tests/data/bicycle_reference.dat: run once, /usr/bin/python3 tests/data/bicycle_reference.py tests/data/bicycle_reference.dat
import numpy as np, sys
from scipy.optimize import brentq
M = np.array([[80.81722, 2.31941332208709], [2.31941332208709, 0.29784188199686]])
C1 = np.array([[0, 33.86641391492494], [-0.85035641456978, 1.68540397397560]])
K0 = np.array([[-80.95, -2.59951685249872], [-2.59951685249872, -0.80329488458618]])
K2 = np.array([[0, 76.59734589573222], [0, 2.65431523794604]])
g = 9.81
def A(v):
    Mi = np.linalg.inv(M)
    return np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ (g*K0 + v*v*K2), -Mi @ (v*C1)]])
def eig(v):
    e = np.linalg.eigvals(A(v))
    return sorted(e, key=lambda z: (round(z.real, 9), round(z.imag, 9)))
def branch(v, cplx):
    return max(z.real for z in np.linalg.eigvals(A(v)) if (abs(z.imag) > 1e-9) == cplx)
vw = brentq(lambda v: branch(v, True), 4.0, 4.5, xtol=1e-15, rtol=1e-15)
vc = brentq(lambda v: branch(v, False), 5.5, 6.5, xtol=1e-15, rtol=1e-15)
f = lambda x: '%.14e' % x
def row(name, X): return name + ' ' + ' '.join(f(x) for x in X.flatten())
out = []
out.append("""# bicycle_reference.dat - reference numbers for the benchmark bicycle (issue 24), from the
# published linear equations of Meijaard, Papadopoulos, Ruina and Schwab (2007), "Linearized
# dynamics equations for the balance and steer of a bicycle: a benchmark and review", Proc. R.
# Soc. A 463, 1955-1982: M q'' + v C1 q' + (g K0 + v^2 K2) q = 0 with q = [lean phi; steer delta]
# (the benchmark values of the paper, with 14 to 16 digits, as issue 24 quotes them).
# The state matrix of [phi; delta; phi'; delta'] is
#     A(v) = [0, I; -M^-1 (g K0 + v^2 K2), -M^-1 v C1].
# Computed once with /usr/bin/python3 and numpy (numpy.linalg.eigvals, LAPACK dgeev) by
# tests/data/bicycle_reference.py; Octave's eig gives the same eigenvalues within 5e-14, the
# rounding of these digits.
# Numbers with 15 significant digits, SI units (eigenvalues in 1/s).
#
# Lines (fields separated by blanks; '#' starts a comment line):
#   M|C1|K0|K2 a11 a12 a21 a22     the published 2x2 matrices, row by row
#   g VALUE                        gravity used with them (m/s^2)
#   eig V RE IM                    an eigenvalue of A(V); four lines per speed V, sorted by real part,
#                                  then by imaginary part
#   maxre V RE                     the largest real part of the eigenvalues of A(V)
#   weave V / capsize V            the speeds where the largest real part of the oscillatory pair
#                                  (weave) and of the real capsize eigenvalue change sign, found by
#                                  Brent's method on the matrices above; the paper gives
#                                  4.292382536341 and 6.024262015388 m/s, within %.1e and %.1e
#                                  of these.""" % (abs(vw - 4.292382536341), abs(vc - 6.024262015388)))
for name, X in (('M', M), ('C1', C1), ('K0', K0), ('K2', K2)):
    out.append(row(name, X))
out.append('g %s' % f(g))
for v in (0, 2, 5, 8):
    for z in eig(v):
        out.append('eig %g %s %s' % (v, f(z.real), f(0.0 if z.imag == 0 else z.imag)))
for v in (4.2923, 4.2924, 6.0242, 6.0243):
    out.append('maxre %g %s' % (v, f(max(z.real for z in eig(v)))))
out.append('weave %s' % f(vw))
out.append('capsize %s' % f(vc))
open(sys.argv[1], 'w').write('\n'.join(out) + '\n')
