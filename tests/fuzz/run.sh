#!/bin/sh
# tests/fuzz/run.sh B SECONDS - runs B/fuzz_mgc (make fuzz) for SECONDS seconds.
# Seeds: the corpus of tests/fuzz/corpus.sh (inputs/, tests/errors/, tests/fuzz/seeds and regress,
# every script of tests/ and of the shell tests, every code example of language.md), written to
# B/seeds; new corpus entries go to B/corpus, which persists between runs.
# A crash, a hang (-timeout, seconds per input) or a leak stops the run, leaves the input in
# B/artifacts/ and fails. Ends with `fuzz: N executions in S s, no crash or hang`.
set -u
b=$1; secs=$2
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top/$b" || exit 2
mkdir -p corpus artifacts work
rm -f work/* 2>/dev/null
sh "$top/tests/fuzz/corpus.sh" "$top/$b/seeds" | tail -1 || exit 2
seeds="$top/$b/seeds"
log="$top/$b/fuzz.log"
start=$(date +%s)
# work/ is the current directory, because `Save NAME.all` writes files
(cd work && ASAN_OPTIONS=detect_leaks=1:exitcode=86 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ../fuzz_mgc -max_len=4096 -timeout=10 -rss_limit_mb=2048 -max_total_time="$secs" \
    -dict="$top/tests/fuzz/mgc.dict" -artifact_prefix="$top/$b/artifacts/" -print_final_stats=1 \
    ../corpus $seeds) >"$log" 2>&1
rc=$?
took=$(( $(date +%s) - start ))
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
if [ $rc -ne 0 ]; then
    grep -E "ERROR|SUMMARY|Test unit written|timeout" "$log" | head -20
    echo "fuzz: FAILED after ${execs:-?} executions in $took s (exit $rc); the input is in $b/artifacts/," \
         "log in $b/fuzz.log; add it to tests/fuzz/regress/"
    exit 1
fi
echo "fuzz: ${execs:-?} executions in $took s, no crash or hang ($(ls corpus | wc -l) corpus entries)"
