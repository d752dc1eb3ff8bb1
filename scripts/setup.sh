#!/usr/bin/env bash
# Installs every system package s2sim needs (idempotent; skips what is present), then configures
# and builds the Release tree in build/ with ccache.
#
#   scripts/setup.sh              install + Release build into build/
#   scripts/setup.sh --sanitize   install + ASan/UBSan build into build-sanitize/
#   scripts/setup.sh --no-install only configure and build
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

build_dir=build
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
install=1
for arg in "$@"; do
  case "$arg" in
    --sanitize)
      build_dir=build-sanitize
      # -O1 -g1: sanitizer reports keep file:line stacks, and the build (most of CI's time on
      # 2 cores) is about a quarter faster than RelWithDebInfo's -O2 -g
      # (maps/src/area_union.cpp: 138 s instead of 186 s).
      cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DS2SIM_SANITIZE=ON -DS2SIM_BUILD_BENCHMARKS=OFF
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")
      ;;
    --no-install) install=0 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

quiet() { if [ -t 1 ]; then "$@"; else "$@" >/dev/null; fi; }

if [ "$install" = 1 ]; then
  mapfile -t wanted < <(grep -vE '^\s*(#|$)' scripts/packages.txt)
  missing=()
  for pkg in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
    sudo_cmd=()
    [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
    export DEBIAN_FRONTEND=noninteractive
    quiet "${sudo_cmd[@]}" apt-get update -qq
    quiet "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "setup: all ${#wanted[@]} packages present"
  fi
fi

export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
export CCACHE_DIR="${CCACHE_DIR:-$root/.cache/ccache}"
mkdir -p "$CCACHE_DIR"

jobs="$(nproc)"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# Configure a new tree, and one whose configure did not finish (a cache but no build files).
if [ ! -f "$build_dir/CMakeCache.txt" ] ||
  { [ ! -f "$build_dir/build.ninja" ] && [ ! -f "$build_dir/Makefile" ]; }; then
  cmake -S . -B "$build_dir" "${generator[@]}" "${cmake_args[@]}" >/dev/null
fi
echo "setup: building $build_dir/ ($jobs jobs)"
cmake --build "$build_dir" -j "$jobs"
ln -sf "$build_dir/compile_commands.json" compile_commands.json 2>/dev/null || true
echo "setup: done ($build_dir/bin/s2sim)"
