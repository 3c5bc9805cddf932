#!/bin/sh
# Save NAME.all writes the transcript so far, including the Save line, exactly as --echo
# prints it up to there; Save NAME.html the same text, with & < > escaped, in one <pre>.
set -u
cat > pend.mg <<'MG'
% Simple pendulum: bob on a massless rod
NewtonianFrame N
RigidFrame R
Particle Bob
Constant Len = 0.8 m, g = 9.81 m/s^2
Bob.SetMass( mB = 1.5 kg )
Variable phi''
R.RotateZ( N, phi )
Bob.Translate( No, -Len*Ry> )
Bob.AddForceGravity( -g*Ny> )
Zero = Dot( Nz>, System.GetDynamics(No) )
Solve( Zero, phi'' )
Save pend.all
Save pend.html
Input phi = 30 deg, phi' = 0 rad/s, tFinal = 10 s, tStep = 0.1 s
Output t sec, phi deg
ODE() pend
MG
"$MGC" --echo pend.mg > echo.txt || { echo "FAIL: mgc"; exit 1; }
n=$(grep -n "(.*) Save pend.all" echo.txt | cut -d: -f1)
head -n "$n" echo.txt > want.all
cmp -s want.all pend.all || { echo "FAIL: pend.all differs from the transcript up to its Save line"; diff want.all pend.all | head; exit 1; }
grep -q "^-> (21) phi'' = " pend.all || { echo "FAIL: pend.all lacks phi''"; exit 1; }
grep -q "<pre>" pend.html && grep -q "Len\*Ry&gt;" pend.html && ! grep -q "Ry>" pend.html || { echo "FAIL: pend.html"; exit 1; }
[ -x pend ] && ./pend -q && [ "$(tail -n +6 pend.1 | wc -l)" -eq 101 ] || { echo "FAIL: pend"; exit 1; }
echo "pend.all: $(wc -l < pend.all) lines, the transcript up to line $n; pend.html escaped; pend.1: 101 rows"
grep -- "-> (" pend.all
