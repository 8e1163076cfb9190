#!/usr/bin/env bash
# The build's dependencies: mk/ini-deps.sh follows a case to its flow table,
# its valve file and the chain of valve files that one extends (base =),
# stops at a cycle; and, with the figures rendered (make check renders them
# first), make re-runs exactly what a change touches: nothing for a relinked
# bin/prv, one case for its case file, one datasheet for a variant.
# The build under test: see tests/harness.sh.
# Prints "build: N passed, N failed".
set -u
SUITE=build
source tests/harness.sh

# ---- mk/ini-deps.sh
mkdir -p "$tmp/c/valves" "$tmp/c/variants"
printf '[case]\nvalve = valves/big.ini   ; a comment\n[input]\ntable_file = flow.csv\n' \
  > "$tmp/c/run.ini"
printf 't [s],Q1 [L/min]\n0,0\n' > "$tmp/c/flow.csv"
printf '[valve]\nbase = ../variants/mid.ini\n' > "$tmp/c/valves/big.ini"
printf 'base = ../valves/paper.ini\n[main]\nd_m = 16 mm\n' > "$tmp/c/variants/mid.ini"
printf '[valve]\nCd = 0.62\n' > "$tmp/c/valves/paper.ini"
got=$(bash mk/ini-deps.sh T "$tmp/c/run.ini")
want="T: $tmp/c/flow.csv $tmp/c/run.ini $tmp/c/valves/big.ini $tmp/c/valves/../variants/mid.ini \
$tmp/c/valves/../variants/../valves/paper.ini"
check "a case, its table, its valve file and the base chain: $got" test "$got" = "$want"
got=$(bash mk/ini-deps.sh V "$tmp/c/variants/mid.ini")
check "a valve file and its base: $got" \
  test "$got" = "V: $tmp/c/variants/mid.ini $tmp/c/variants/../valves/paper.ini"
printf '[valve]\nbase = ../valves/big.ini\n' > "$tmp/c/variants/mid.ini"
got=$(bash mk/ini-deps.sh T "$tmp/c/valves/big.ini")
check "a cycle ends the chain: $got" \
  test "$got" = "T: $tmp/c/valves/big.ini $tmp/c/valves/../variants/mid.ini"
printf '[case]\nvalve = valves/nosuch.ini\n' > "$tmp/c/missing.ini"
got=$(bash mk/ini-deps.sh T "$tmp/c/missing.ini")
check "a missing valve file is left to prv: $got" test "$got" = "T: $tmp/c/missing.ini"

# ---- what make re-runs
# On a copy of the build (times kept) whose prv logs every command it is
# given, make renders the figures for real after a relink and as if a case
# file or a variant had changed (-W FILE: nothing is touched).
if ls "$build"/stamps/case/* >/dev/null 2>&1 && [ -e "$build/hash/results" ]; then
  copy=$tmp/build
  mkdir -p "$copy" "$tmp/bin"
  for f in obj libprv.a flags.mk compile-command .deps-ok gen hash stamps; do cp -a "$build/$f" "$copy/"; done
  cp -a "$bin/prv" "$tmp/bin/prv.real"
  printf '#!/bin/sh\necho "$*" >> "%s"\nexec "%s" "$@"\n' "$tmp/log" "$tmp/bin/prv.real" \
    > "$tmp/bin/prv"
  chmod +x "$tmp/bin/prv"
  touch "$tmp/bin/prv"   # a relink: bin/prv newer than everything
  remake() { # remake [-W FILE]: the prv commands make ran, sorted
    : > "$tmp/log"
    imake BUILD="$copy" BIN="$tmp/bin" SHEET_DIR="$tmp/sheets" "$@" figures >/dev/null 2>&1
    grep -oE '^(run|datasheet) [^ ]+' "$tmp/log" | sort
  }
  # A build rendered before the last change of code (a bare make test) is
  # brought up to date first; under make check this runs nothing.
  remake >/dev/null
  touch "$tmp/bin/prv"
  got=$(remake)
  check "a relinked bin/prv re-runs nothing: $got" test -z "$got"
  got=$(remake -W cases/transient-150bar.ini)
  check "a case file re-runs that case: $got" test "$got" = "run cases/transient-150bar.ini"
  got=$(remake -W cases/variants/no-spool.ini)
  check "a variant re-runs its datasheet: $got" test "$got" = "datasheet cases/variants/no-spool.ini"
  got=$(remake)
  check "then nothing: $got" test -z "$got"
  # make report renders into the build and reads from there; figures/ is
  # only ever written by accept-figures.
  plan=$(imake -n BUILD="$copy" BIN="$tmp/bin" SHEET_DIR="$tmp/sheets" \
    -W cases/valves/paper.ini report 2>/dev/null)
  check "make report renders every case into BUILD/figures" \
    test "$(grep -c -- "run cases/.* --figures $copy/figures" <<<"$plan")" = "$(ls cases/*.ini | wc -l)"
  check "make report builds the report from BUILD/figures" \
    grep -q -- "--figures $copy/figures --cases cases -o report/build/report.html" <<<"$plan"
  check "make report writes nothing into figures/" eval '! grep -qE -- "--figures +figures( |$)" <<<"$plan"'
else
  echo "build: figures not rendered yet (make check renders them first); re-runs not tested"
fi

tally_report
