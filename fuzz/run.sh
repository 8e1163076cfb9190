#!/usr/bin/env bash
# Runs one fuzz target: first every input of fuzz/regressions/NAME/ once
# (each is a finding that was fixed: it must pass), then libFuzzer for
# SECONDS on the corpus DIR/corpus/NAME (kept between runs, so that a
# campaign goes on where the last one stopped) seeded from DIR/seeds/NAME.
# Prints "fuzz NAME: N executions in S s" and writes N to DIR/counts/NAME.
# A finding stops it: libFuzzer's report is printed, the input is kept as
# DIR/findings/NAME-crash-... (or leak-, timeout-, oom-), and it exits 1.
# usage: fuzz/run.sh DIR NAME SECONDS RSS_MB TIMEOUT [DICT]
set -uo pipefail
dir=$1 name=$2 seconds=$3 rss=$4 timeout=$5 dict=${6:-}
bin=$dir/bin/fuzz_$name log=$dir/logs/$name.log
mkdir -p "$dir/corpus/$name" "$dir/findings" "$dir/logs" "$dir/counts" "$dir/tmp"
export TMPDIR=$dir/tmp

# libFuzzer's report, and where the input is.
fail() {
  echo "fuzz $name: $1 (log: $log)"
  grep -E 'ERROR|SUMMARY|runtime error|Test unit written|^    #[0-9]' "$log" | head -n 40
  exit 1
}

shopt -s nullglob
regressions=(fuzz/regressions/"$name"/*)
if [ ${#regressions[@]} -gt 0 ]; then
  "$bin" -rss_limit_mb="$rss" -timeout="$timeout" "${regressions[@]}" > "$log" 2>&1 ||
    fail "a regression input fails again"
fi

args=(-max_total_time="$seconds" -rss_limit_mb="$rss" -timeout="$timeout"
  -print_final_stats=1 -artifact_prefix="$dir/findings/$name-")
[ -n "$dict" ] && args+=(-dict="$dict")
start=$(date +%s)
"$bin" "${args[@]}" "$dir/corpus/$name" "$dir/seeds/$name" > "$log" 2>&1 ||
  fail "a finding"
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
[ -n "$runs" ] || fail "no execution count in the log"
echo "$runs" > "$dir/counts/$name"
printf 'fuzz %s: %s executions in %d s\n' "$name" "$runs" $(($(date +%s) - start))
