#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz, docs/fuzzing.md) in build-fuzz/ with clang and
# runs them.
#
#   scripts/fuzz.sh                     every target for 600 s, 2 at a time
#   scripts/fuzz.sh -t SECONDS [T...]   the given targets (names without fuzz_) SECONDS each
#   scripts/fuzz.sh -j N ...            N fuzzers at a time (default 2)
#   scripts/fuzz.sh --smoke             the CI runs: a fixed number of executions per target (ctest -L fuzz)
#
# Long runs keep their corpus in build-fuzz/corpus/<target>/ (seeded from tests/fuzz/<target>/),
# crashes in build-fuzz/fuzz/artifacts/<target>/, logs in build-fuzz/fuzz/logs/<target>.log.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

seconds=600
parallel=2
smoke=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    -t) seconds="$2"; shift ;;
    -j) parallel="$2"; shift ;;
    --smoke) smoke=1 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *) targets+=("$1") ;;
  esac
  shift
done

export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
export CCACHE_DIR="${CCACHE_DIR:-$root/.cache/ccache}"
dir=build-fuzz

# clang and its libFuzzer/sanitizer runtimes are only needed here (CI runs the GCC replays of the
# harnesses in the sanitizer tree), so setup.sh leaves them out and this installs them once.
fuzz_packages=(clang libclang-rt-14-dev)
missing=()
for pkg in "${fuzz_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fuzz: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [ ! -f "$dir/CMakeCache.txt" ]; then
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  # Only the libraries the harnesses link are built (target s2sim_fuzzers), with the sanitizer
  # tree's -O1 -g1; no tests, benchmarks or libtorch plugin.
  cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DS2SIM_FUZZ=ON -DS2SIM_BUILD_TESTS=OFF \
    -DS2SIM_BUILD_BENCHMARKS=OFF -DS2SIM_WITH_TORCH=OFF >/dev/null
fi
echo "fuzz: building $dir/ (target s2sim_fuzzers)"
cmake --build "$dir" -j "$(nproc)" --target s2sim_fuzzers

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
if [ "$smoke" = 1 ]; then
  (cd "$dir" && ctest --output-on-failure -L fuzz -j "$(nproc)")
  exit
fi

if [ ${#targets[@]} -eq 0 ]; then
  for seeds in tests/fuzz/*/; do targets+=("$(basename "$seeds")"); done
fi
run_one() {
  local t="$1"
  mkdir -p "$dir/corpus/$t" "$dir/fuzz/artifacts/$t" "$dir/fuzz/logs"
  # -malloc_limit_mb: one allocation of 256 MB from a small input is a finding in itself; under
  # the 2 GB default such amplification only shows as a low exec/s (the scene codec's 120 MB of
  # tracks from a 3 KB row was found by a corpus replay with -malloc_limit_mb=64).
  if "$dir/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 -malloc_limit_mb=256 \
    -print_final_stats=1 -artifact_prefix="$dir/fuzz/artifacts/$t/" \
    "$dir/corpus/$t" "tests/fuzz/$t" >"$dir/fuzz/logs/$t.log" 2>&1; then
    status=ok
  else
    status="FAILED (see $dir/fuzz/logs/$t.log)"
  fi
  runs="$(grep -o 'stat::number_of_executed_units: [0-9]*' "$dir/fuzz/logs/$t.log" | tail -1 | grep -o '[0-9]*$' || echo '?')"
  rate="$(grep -o 'exec/s: [0-9]*' "$dir/fuzz/logs/$t.log" | tail -1 | grep -o '[0-9]*$' || echo '?')"
  echo "fuzz: $t: $runs executions ($rate exec/s) in ${seconds} s: $status"
}
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, $parallel at a time"
running=0
for t in "${targets[@]}"; do
  [ -x "$dir/fuzz/fuzz_$t" ] || { echo "fuzz.sh: no target '$t' (see tests/fuzz/)" >&2; exit 2; }
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then wait -n; running=$((running - 1)); fi
done
wait
failed=0
for t in "${targets[@]}"; do
  grep -q "ERROR: libFuzzer\|ERROR: AddressSanitizer\|runtime error:\|deadly signal" \
    "$dir/fuzz/logs/$t.log" && failed=1
done
exit "$failed"
