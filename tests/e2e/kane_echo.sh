#!/bin/sh
# acceptance-orbit.md 1.7: the responses of `mgc --echo orbit_kane.mg` are mathematically
# equal to the expected ones.  Each response's value (as mgc printed it) and the expected
# text are read back by mgc itself in a check script, and their difference, evaluated at
# random values of every symbol, must vanish (|difference| < 1e-9 of the magnitudes):
# a numeric zero test, not a text comparison.  Vectors are compared through their
# components along Ex>, Ey>, Ez>, and the rotation matrix element by element.
set -u
"$MGC" --echo "$MGC_TOP/inputs/orbit_kane.mg" > echo.txt || { echo "FAIL: mgc --echo"; exit 1; }
cat > expected.txt <<'TXT'
E_N|[cos(theta), sin(theta), 0;  -sin(theta), cos(theta), 0;  0, 0, 1]
w_E_N>|theta'*Ez>
alf_E_N>|theta''*Ez>
p_O_Q>|r*Ex>
v_Q_N>|r'*Ex> + r*theta'*Ey>
a_Q_N>|(r''-r*theta'^2)*Ex> + (2*r'*theta'+r*theta'')*Ey>
Force_Q>|-G*mE*m/r^2*Ex>
Kane[1]|m*(r''-r*theta'^2) + G*mE*m/r^2
Kane[2]|m*r*(2*r'*theta'+r*theta'')
r''|r*theta'^2 - G*mE/r^2
theta''|-2*r'*theta'/r
HConstant|m*r^2*theta'
KePe|0.5*m*(r'^2+r^2*theta'^2) - G*m*mE/r
TXT
vals="r = 1.37, theta = 0.61, r' = 0.29, theta' = 0.83, r'' = 1.9, theta'' = -0.7, G = 1.13, mE = 0.77, m = 1.41"
{
    echo "NewtonianFrame N"
    echo "RigidFrame E"
    echo "Constant G, mE, m"
    echo "Variable r'', theta''"
    echo "E.RotateZ( N, theta );"
} > check.mg
n=0
while IFS='|' read -r name want; do
    got=$(grep -F -- "-> (" echo.txt | grep -F -- ") $name = " | head -1 | sed "s/^-> ([0-9]*) [^ ]* = //")
    [ -n "$got" ] || { echo "FAIL: no response for $name"; exit 1; }
    case "$name" in
        *'>')
            for ax in x y z; do
                echo "Echo( Evaluate( Dot( ($got) - ($want), E$ax> ), $vals ) )" >> check.mg; n=$((n + 1))
            done ;;
        E_N)
            g=$(printf '%s' "$got" | tr -d '[]' | sed 's/;  /, /g'); w=$(printf '%s' "$want" | tr -d '[]' | sed 's/;  /, /g')
            i=1
            while [ $i -le 9 ]; do
                ge=$(printf '%s' "$g" | cut -d, -f$i); we=$(printf '%s' "$w" | cut -d, -f$i)
                echo "Echo( Evaluate( ($ge) - ($we), $vals ) )" >> check.mg; n=$((n + 1)); i=$((i + 1))
            done ;;
        *)
            echo "Echo( Evaluate( ($got) - ($want), $vals ) )" >> check.mg; n=$((n + 1)) ;;
    esac
    echo "response $name = $got"
done < expected.txt
"$MGC" --echo check.mg > check.out 2> check.err || { echo "FAIL: the check script"; cat check.err; exit 1; }
grep -- '^-> ' check.out | sed 's/.* = //' | awk -v n=$n '
    { v = $1 + 0; if (v < 0) v = -v; if (v > worst) worst = v; k++ }
    END { printf "%d differences evaluated, largest |difference| %.3e (limit 1e-9)\n", k, worst; exit !(k == n && worst < 1e-9) }'
