#!/bin/sh
# tests/e2e/commands.sh - mgc --commands lists the table of commands (eval/cmd.c): a line per
# command with its kind, receivers and argument count, each name once per kind.
set -u
. "$(dirname "$0")/lib/common.sh"
"$mgc" --commands >list.txt || { echo "mgc --commands failed"; exit 1; }
fail=0
for want in "AddForceGravity	method	a rigid body, a particle or System	1..1" \
            "SetMass	method	a rigid body or a particle	1..1" \
            "Translate	method	a point or a particle	2..2" \
            "Rotate	method	a frame or a rigid body	3..n" \
            "GetDynamicsKane	method	System	0..0" \
            "Express	function	-	2..2" \
            "Dt	function	-	1..n"; do
    grep -qxF "$want" list.txt || { echo "missing line: $want"; fail=1; }
done
dups=$(cut -f1,2 list.txt | sort -f | uniq -di)
[ -z "$dups" ] || { echo "listed twice: $dups"; fail=1; }
n=$(wc -l <list.txt)
[ "$n" -ge 80 ] || { echo "only $n commands listed"; fail=1; }
[ $fail -eq 0 ] && echo "commands: $n listed"
exit $fail
