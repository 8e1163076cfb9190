#!/usr/bin/env bash
# make install into a temporary PREFIX (and a DESTDIR): the installed prv
# runs and tells its version, an installed example case runs from another
# folder, the installed man page renders without a warning, the completion
# registers, and make uninstall removes it all. The build it installs is the
# one under test (tests/harness.sh). Prints "install: N passed, N failed".
set -u
SUITE=install
source tests/harness.sh

# Installing must not rebuild the build under test: a make that spelt the
# build otherwise or dropped its flags once relinked the ASan build's prv
# without sanitizers in the middle of make asan.
prefix=$tmp/x
before=$(stat -c '%Y.%y' "$build/libprv.a" "$bin/prv")
check "make install PREFIX=$prefix" imake install PREFIX="$prefix"
check "make install rebuilt nothing of the build under test" \
  test "$(stat -c '%Y.%y' "$build/libprv.a" "$bin/prv")" = "$before"
check "bin/prv installed, executable" test -x "$prefix/bin/prv"
check "installed prv --version" eval '"$prefix/bin/prv" --version | head -n 1 | grep -q "^prv [0-9]"'
check "the MPI plugin installed where prv looks" test -f "$prefix/lib/prvsim/prv-mpi.so"
check "man page installed" test -f "$prefix/share/man/man1/prv.1"
check "completion installed" test -f "$prefix/share/bash-completion/completions/prv"
check "the cases tree installed" test -f "$prefix/share/prvsim/cases/valves/paper.ini"
n_src=$(find cases -type f | wc -l)
n_inst=$(find "$prefix/share/prvsim/cases" -type f | wc -l)
check "every case file installed ($n_src)" test "$n_src" = "$n_inst"

mkdir "$tmp/elsewhere"
check "an installed case runs from another folder" eval '(cd "$tmp/elsewhere" &&
  "$prefix/bin/prv" run "$prefix/share/prvsim/cases/transient-100bar.ini" -o out \
    --set t_end=5ms && test -s out/transient-100bar.csv)'

if command -v man >/dev/null; then
  page=$(MANWIDTH=80 MANPAGER=cat man --warnings -l "$prefix/share/man/man1/prv.1" 2>"$tmp/warnings")
  check "man -l renders the installed page" test -n "$page"
  check "no groff warnings: $(head -c 300 "$tmp/warnings")" test ! -s "$tmp/warnings"
  for section in NAME SYNOPSIS DESCRIPTION OPTIONS "EXIT STATUS" COMMANDS FILES; do
    check "the page has $section" grep -qx "$section" <<<"$page"
  done
  check "the page has every command" eval 'for c in $("$prefix/bin/prv" help --commands); do
    grep -q "^   prv $c\$" <<<"$page" || exit 1; done'
  check "the page lists exit code 130" grep -q "^       130 " <<<"$page"
else
  echo "install: man is not installed, the page is not rendered"
fi

check "the installed completion registers _prv" \
  bash -c 'source "$1" && complete -p prv | grep -q -- "-F _prv"' _ \
  "$prefix/share/bash-completion/completions/prv"

check "make install DESTDIR=... PREFIX=/usr" imake install DESTDIR="$tmp/stage" PREFIX=/usr
check "DESTDIR holds usr/bin/prv" test -x "$tmp/stage/usr/bin/prv"
check "DESTDIR holds usr/share/prvsim/cases" test -d "$tmp/stage/usr/share/prvsim/cases"

check "make uninstall" imake uninstall PREFIX="$prefix"
check "uninstall leaves no file" test -z "$(find "$prefix" -type f)"

tally_report
