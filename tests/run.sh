#!/usr/bin/env bash
# Runs every test program in DIR, then prints the plain total line that CI reads.
# usage: tests/run.sh DIR PRV
set -u
dir=$1
export PRV_BIN=$2
passed=0 failed=0 crashed=0
for t in "$dir"/test_*; do
  [ -x "$t" ] || continue
  out=$("$t" 2> >(sed 's/^/  /' >&2)); rc=$?
  printf '%s\n' "$out"
  line=$(printf '%s\n' "$out" | grep -E '^[a-z_-]+: [0-9]+ passed, [0-9]+ failed$' | tail -n 1)
  if [ -z "$line" ]; then
    echo "$(basename "$t"): crashed or printed no summary (exit $rc)"
    crashed=$((crashed + 1)); continue
  fi
  p=$(sed -E 's/.*: ([0-9]+) passed.*/\1/' <<<"$line")
  f=$(sed -E 's/.* ([0-9]+) failed$/\1/' <<<"$line")
  passed=$((passed + p)); failed=$((failed + f))
  [ "$rc" = 0 ] || [ "$f" != 0 ] || crashed=$((crashed + 1))
done
failed=$((failed + crashed))
echo "total: $passed passed, $failed failed"
[ "$failed" = 0 ]
