# harness.sh — what the shell tests share (sourced; harness.h's counterpart).
# A test sets SUITE, sources this file from the repository (tests/run.sh
# runs there), calls check for each assertion and ends with tally_report.
#   build, bin  the build under test: the test's grandparent folder (it runs
#               from BUILD/tests) and the folder of $PRV_BIN
#   tmp         a temporary folder, removed at exit
#   imake ARGS  a make of its own on that build, not part of the make that
#               runs the tests; under make test it is given the variables the
#               build was made with (PRV_MAKE_*), so it rebuilds nothing
build=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "$(dirname "${PRV_BIN:-bin/prv}")" && pwd)
passed=0 failed=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

check() { # check WHAT COMMAND...: passes when COMMAND succeeds
  local what=$1; shift
  if "$@" >/dev/null 2>&1; then passed=$((passed + 1)); else
    failed=$((failed + 1)); echo "FAIL $SUITE: $what" >&2; fi
}

imake() {
  env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s --no-print-directory \
    BUILD="${PRV_MAKE_BUILD:-$build}" BIN="${PRV_MAKE_BIN:-$bin}" \
    ${PRV_MAKE_CFLAGS+"CFLAGS=$PRV_MAKE_CFLAGS"} ${PRV_MAKE_LDFLAGS+"LDFLAGS=$PRV_MAKE_LDFLAGS"} "$@"
}

tally_report() {
  echo "$SUITE: $passed passed, $failed failed"
  [ "$failed" = 0 ]
}
