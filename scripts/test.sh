#!/usr/bin/env bash
# Runs the whole test suite (GoogleTest through ctest) after setting up and building what is
# missing, and prints ctest's summary.
#
#   scripts/test.sh              Release build, every test
#   scripts/test.sh --sanitize   ASan + UBSan build in build-sanitize/, tests not labelled "slow"
#   scripts/test.sh -- ARGS      extra arguments for ctest (e.g. -R Rollout)
#
# With CI=true it runs both passes: the Release suite, then the sanitizer suite (which includes
# the fuzz harnesses' corpus and mutant runs, label "fuzz"; libFuzzer itself: scripts/fuzz.sh).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

mode=release
ctest_extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) mode=sanitize ;;
    --) shift; ctest_extra=("$@"); break ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done

export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
jobs="$(nproc)"

run_pass() {
  local pass="$1" dir ctest_args=(--output-on-failure -j "$jobs")
  if [ "$pass" = sanitize ]; then
    scripts/setup.sh --sanitize
    dir=build-sanitize
    ctest_args+=(-LE slow)
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  else
    scripts/setup.sh
    dir=build
  fi
  echo "test: $pass pass"
  (cd "$dir" && ctest "${ctest_args[@]}" "${ctest_extra[@]}")
}

if [ "${CI:-}" = true ]; then
  run_pass release
  run_pass sanitize
else
  run_pass "$mode"
fi
