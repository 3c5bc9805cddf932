#!/bin/sh
# tier: slow
# tests/e2e/run_bad_input_m.sh - NAME.m's own bad input (language.md 10.5, 10.6, issue 26): the
# MATLAB/Octave program takes its values as name-value arguments in SI units, not --set, so its
# bad values are NaN, Inf, 1e400 (Inf in a double), an empty value, text, a vector and a complex
# number, and its unwritable 'out' is /proc (no file can be made there), a file in the way of
# the directory or of a directory below it, /sys (no directory can be made) and a directory in
# the way of NAME.2: each one line `NAME: error: ...` on standard error and status 2, and
# nothing written (no table, no directory: NAME.1, already made when NAME.2 fails, goes again).
# A good 'out' of two missing levels writes both tables there.  One Octave session for all.
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/targets.sh"
. "$(dirname "$0")/lib/osc_model.sh"
osc_model "Output t s, x' m/s" "ODE() two.m" >two.mg
"$mgc" two.mg >mgc.out 2>mgc.err || { cat mgc.err; echo "FAIL mgc two.mg"; exit 1; }
# each case: a directory cI with what is in the way, the arguments, the message expected
cat > cases.m <<'EOF2'
cases = {{{'k', NaN}, '', 'two: error: ''k'' needs a finite number (SI units)'}, ...
         {{'k', Inf}, '', 'two: error: ''k'' needs a finite number (SI units)'}, ...
         {{'m', 1e400}, '', 'two: error: ''m'' needs a finite number (SI units)'}, ...
         {{'k', []}, '', 'two: error: ''k'' needs a finite number (SI units)'}, ...
         {{'k', 'abc'}, '', 'two: error: ''k'' needs a finite number (SI units)'}, ...
         {{'k', [1 2]}, '', 'two: error: ''k'' needs a finite number (SI units)'}, ...
         {{'k', 1 + 2i}, '', 'two: error: ''k'' needs a finite number (SI units)'}, ...
         {{'out', '/proc'}, '', 'two: error: cannot create ''/proc/two.1'''}, ...
         {{'out', 'afile'}, 'file', 'two: error: cannot create directory ''afile'': '}, ...
         {{'out', 'afile/sub'}, 'file', 'two: error: cannot create directory ''afile/sub'': '}, ...
         {{'out', ''}, '', 'two: error: ''out'' needs a directory'}, ...
         {{'out', '/sys/two-out'}, '', 'two: error: cannot create directory ''/sys/two-out'': '}, ...
         {{'out', 'res'}, 'dir2', 'two: error: cannot create ''res/two.2'''}};
top = pwd();
for i = 1:numel(cases)
  c = cases{i};
  d = sprintf('c%d', i); mkdir(d); cd(d);
  switch c{2}
    case 'file', fclose(fopen('afile', 'w'));
    case 'dir2', mkdir('res'); mkdir('res/two.2');
  end
  before = numel(dir('.')) + numel(dir('res'));
  s = two(c{1}{:}, 'quiet', true, 'plot', false);
  after = numel(dir('.')) + numel(dir('res'));
  printf('case %d status %d new %d expect %s\n', i, s, after - before, c{3});
  cd(top);
end
mkdir('good'); cd('good');
s = two('out', 'a/b', 'quiet', true, 'plot', false);
printf('good status %d files %d\n', s, exist('a/b/two.1', 'file') + exist('a/b/two.2', 'file'));
cd(top);
EOF2
octave --no-gui --norc --quiet --eval "addpath(pwd); cases" >oct.out 2>oct.err
awk '
    FNR == NR { err[++ne] = $0; next }
    $1 == "case" { n++
        msg = $0; sub(/^.* expect /, "", msg)
        line = ""; for (j = 1; j <= ne; j++) if (index(err[j], msg) == 1) { line = err[j]; used[j] = 1; break }
        if ($4 != 2 || $6 != 0 || line == "") { print "FAIL case " $2 " (" msg "): status " $4 ", " $6 " new entries, message " (line == "" ? "missing" : "ok"); bad = 1 }
        else print "ok   case " $2 ": status 2, nothing written: " line }
    $1 == "good" { good = ($3 == 0 && $5 == 4); print (good ? "ok  " : "FAIL") " out a/b (two missing levels): status " $3 ", two tables there" }
    END { if (n != 13) print "FAIL " n " cases of 13 ran"; exit bad || n != 13 || !good }' oct.err oct.out
rc=$?
[ $rc -eq 0 ] || { echo "octave said:"; head -20 oct.err; }
exit $rc
