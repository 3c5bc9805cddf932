#!/bin/sh
# tests/e2e/commands.sh - mgc --commands lists the command table (base/command_list.h): a line
# per name and kind with seven tab-separated fields, NAME KIND TAG RECEIVERS COUNT ARGS USAGE
# (docs/commands.md), each name once per kind; the statement keywords, the statements, the math
# functions and the LATER names are rows too.
set -u
. "$(dirname "$0")/lib/common.sh"
"$mgc" --commands >list.txt || { echo "mgc --commands failed"; exit 1; }
fail=0
for want in "AddForceGravity	method	CORE	body,particle,system	1..1	vector	a gravitational acceleration vector" \
            "SetMass	method	CORE	body,particle	1..1	scalar+unit|name=scalar+unit	one mass" \
            "Translate	method	CORE	point,particle	2..3	point, vector, [frame]	a point, a position vector and an optional frame" \
            "Rotate	method	CORE	frame,body	3..n	frame, sequence|vector, scalar...	a frame, a rotation sequence and its angles (or an axis and an angle)" \
            "GetDynamicsKane	method	CORE	system	0..0	-	no arguments" \
            "Express	function	CORE	-	2..2	vector|dyadic|array|matrix, frame	a vector or dyadic and a frame" \
            "Dt	function	CORE	-	1..n	scalar|vector|array|matrix, [frame]	-" \
            "Constant	keyword	CORE	-	any	name[+|-][=scalar+unit]...	-" \
            "Solve	statement	CORE	-	2..n	equations, variable|variable=scalar+unit...	equations and the unknowns to solve for" \
            "atan2	math	CORE	-	2..2	scalar, scalar	-" \
            "sinDegrees	math	CORE	-	1..1	scalar	-" \
            "Plot	statement	ignored	-	0..n	any...	-" \
            "Spline	function	LATER	-	any	any...	-" \
            "System	name	CORE	-	-	-	-"; do
    grep -qxF "$want" list.txt || { echo "missing line: $want"; fail=1; }
done
bad=$(awk -F'\t' 'NF != 7 || $2 !~ /^(keyword|statement|method|function|math|setting|name)$/ ||
                  $3 !~ /^(CORE|LATER|ignored)$/ || $5 !~ /^(any|[0-9]+\.\.([0-9]+|n))$/ && !($2 == "name" && $5 == "-") ||
                  ($2 == "method") != ($4 != "-") || $6 == "" || $7 == ""' list.txt)
[ -z "$bad" ] || { echo "malformed lines:"; echo "$bad"; fail=1; }
dups=$(cut -f1,2 list.txt | sort -f | uniq -di)
[ -z "$dups" ] || { echo "listed twice: $dups"; fail=1; }
n=$(wc -l <list.txt)
[ "$n" -ge 150 ] || { echo "only $n lines"; fail=1; }
for k in keyword statement method function math; do
    grep -q "	$k	" list.txt || { echo "no $k listed"; fail=1; }
done
[ $fail -eq 0 ] && echo "commands: $n lines"
exit $fail
