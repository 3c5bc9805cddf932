#!/bin/sh
# tests/e2e/lang_mg5.sh - the small statements of MotionGenesis 5 era scripts (issue 15):
# compound assignments (0.7), sign-restricted constants (1.3, also refused by --set), the
# trailing comma of a declaration list (1.3), DtDt (7.5), SetUnitSystem with parentheses
# (9.4), session commands without parentheses (11.2), SetInput and Input x := v (10.1).
set -u
. "$(dirname "$0")/lib/common.sh"
has() { grep -qF -- "$2" "$1"; }
# the value of (n) NAME = ... in the transcript
resp() { grep -E "^-> \([0-9]+\) $1 = " tr.txt | tail -1 | sed -E 's/^-> \([0-9]+\) [^=]* = //'; }

cat > ok.mg <<'EOF2'
% a MotionGenesis 5 style script: every line below must be accepted
SetWorkingDirectory C:\Users\me\Homework 3   % a Windows path, skipped up to the comment
Help
SetUnitSystem( kg, meter, sec )
NewtonianFrame N
RigidBody A,
Point P,
Constant b+ = 2 1/s, L+ = 0.5 m, k-,
Constant mA, mB,
Variable q'', x'',
A.RotateZ(N, q)
P.SetPosition(No, L*Ax>)
Zero = mA*q
Zero += mB*q
Zero *= 2
Zero -= mA*q
Zero /= q
Arr[1] = q
Arr[2] = q
Arr[1] *= 3*cos(q)
Arr[2] += 1
H> = Ax>
H> += 2*Ay>
Acc = DtDt(sin(q))
AccArr = DtDt(Arr)
aP> = DtDt(P.GetPosition(No), N)
Plot q
q'' = -b*q' - k*sin(q)
x'' = -b^2*x
SetInput q = 30 deg, q' = 0 rad/s
Input x := 0.1 m, x' := 0 m/s, tFinal = 1 sec
Input k := -2 1/s^2
Root = sqrt(L^2)
Mag = abs(k)
ODE() ok
EOF2
"$mgc" --echo ok.mg >tr.txt 2>err.txt
rc=$?
check "the script compiles (exit 0)" test $rc -eq 0
[ $rc -eq 0 ] || sed 's/^/     | /' err.txt
check "Zero += / *= / -= / /=: ((mA*q + mB*q)*2 - mA*q)/q" test "$(resp Zero)" = "(mA*q+2*mB*q)/q"
grep -E "^-> \([0-9]+\) Zero = " tr.txt >zero.txt
check "each compound assignment responds" test "$(wc -l <zero.txt)" -eq 5
check "Arr[1] *= 3*cos(q)" test "$(resp 'Arr\[1\]')" = "3*q*cos(q)"
check "Arr[2] += 1" test "$(resp 'Arr\[2\]')" = "q + 1"
check "H> += 2*Ay>" test "$(resp 'H>')" = "Ax> + 2*Ay>"
check "DtDt(sin(q)) = cos(q)*q'' - sin(q)*q'^2" test "$(resp Acc)" = "cos(q)*q'' - sin(q)*q'^2"
check "DtDt of a vector in a frame: -L*q'^2*Ax> + L*q''*Ay>" test "$(resp 'aP>')" = "-L*q'^2*Ax> + L*q''*Ay>"
check "DtDt of an array, element by element" test "$(resp AccArr)" = "[3*cos(q)*q'' - 6*sin(q)*q'^2 - 3*q*cos(q)*q'^2 - 3*q*sin(q)*q'';  q'']"
check "L+: sqrt(L^2) is L" test "$(resp Root)" = "L"
check "k-: abs(k) is -k" test "$(resp Mag)" = "-k"
check "SetWorkingDirectory without parentheses: one warning" has err.txt "ok.mg:2:1: warning: 'SetWorkingDirectory' is ignored by mgc"
check "Plot q: a warning" has err.txt "ok.mg:27:1: warning: 'Plot' is ignored by mgc"
check "no other diagnostic" test "$(grep -c 'error\|warning' err.txt)" -eq 3
./ok --set k=-1 >out.txt 2>&1
check "the program runs with a negative k- (exit 0)" test $? -eq 0
rm -f ok.1
./ok --set b=-1 >out.txt 2>err2.txt
check "--set b=-1 of b+: exit 2" test $? -eq 2
check "--set b=-1: the message of 1.3" test "$(cat err2.txt)" = "ok: error: 'b' must not be negative"
check "--set b=-1: no table written" test ! -e ok.1
./ok --set "k=2 1/s^2" >out.txt 2>err2.txt
check "--set k=2 of k-: exit 2 and 'must not be positive'" test "$(cat err2.txt)" = "ok: error: 'k' must not be positive"
./ok --set b=0 >out.txt 2>&1
check "--set b=0 is accepted" test $? -eq 0

cat > bad.mg <<'EOF2'
Constant b+ = -2, c- = 3
Constant d+
Variable y'
y' = -d*y - c*W
W += 1
Arr[2] = 1
Arr[1] *= 3
Arr[3] -= 1
Output y+
SetUnitSystem( kg, cm, sec )
Input d = -1, y = 1, tFinal = 1
ODE() bad
EOF2
"$mgc" bad.mg >out.txt 2>err.txt
check "the errors: exit 1" test $? -eq 1
check "Constant b+ = -2: 'b' must not be negative" has err.txt "bad.mg:1:15: error: 'b' must not be negative"
check "Constant c- = 3: 'c' must not be positive" has err.txt "bad.mg:1:24: error: 'c' must not be positive"
check "W += 1 before W has a value" has err.txt "bad.mg:5:1: error: 'W' has no value to update; assign it first"
check "Arr[1] *= 3 before Arr[1] has a value" has err.txt "bad.mg:7:1: error: 'Arr[1]' has no value to update; assign it first"
check "Arr[3] -= 1 past the end" has err.txt "bad.mg:8:1: error: 'Arr[3]' has no value to update; assign it first"
check "a sign outside Constant" has err.txt "bad.mg:9:9: error: a sign after a name is only allowed in a Constant declaration (Constant b+)"
check "SetUnitSystem( kg, cm, sec )" has err.txt "bad.mg:10:1: error: only the kg, m, s unit system is supported"
check "Input d = -1 of d+" has err.txt "bad.mg:11:11: error: 'd' must not be negative"
[ $fail -eq 0 ] || sed 's/^/     | /' err.txt
exit $fail
