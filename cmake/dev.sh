#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine.
#   bash cmake/dev.sh inspector   install packages, build, open the inspector on the bundled sample
#   bash cmake/dev.sh test        install packages, build, run the whole test suite (under Xvfb)
# Environment: FAMC_PRESET (default "release"), FAMC_JOBS (default: number of cores),
#   FAMC_FUZZ_SECONDS (seconds per fuzzer in `test`, default 30 under CI=true, else 60),
#   FAMC_UNPACKED_DATA (where the big shared sequences are unpacked, default ~/.cache/famc/data).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
what=${1:-}
preset=${FAMC_PRESET:-release}
jobs=${FAMC_JOBS:-$(nproc)}

case "$what" in
  inspector|test) ;;
  *) echo "usage: bash cmake/dev.sh inspector|test" >&2; exit 2 ;;
esac

# Phase timings, printed at the end of `test` (and when a phase fails).
phase_names=() phase_seconds=()
phase_start=$SECONDS phase_name=""
phase() {  # NAME: ends the running phase, starts NAME ("" ends the last one)
  if [ -n "$phase_name" ]; then
    phase_names+=("$phase_name") phase_seconds+=($((SECONDS - phase_start)))
  fi
  phase_name=$1 phase_start=$SECONDS
}
print_phases() {
  phase ""
  echo "dev.sh: time per phase"
  for i in "${!phase_names[@]}"; do
    printf '  %-34s %5d s\n' "${phase_names[$i]}" "${phase_seconds[$i]}"
  done
  printf '  %-34s %5d s\n' total "$SECONDS"
}
[ "$what" = test ] && trap print_phases EXIT

phase "install packages"
bash cmake/install-deps.sh
# A compiler cache outside the clone (~/.cache/ccache) makes rebuilds and repeated CI runs fast;
# paths are hashed relative to the clone, so a clone elsewhere still hits.
if command -v ccache >/dev/null 2>&1; then
  export CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
fi
phase "build ($preset)"
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$jobs"
build="build/$preset"

if [ "$what" = inspector ]; then
  sample="$build/sample/sample.pc2"
  if [ -n "${DISPLAY:-}" ]; then
    exec "$build/app/famc-inspector" "$sample"
  fi
  echo "dev.sh: no DISPLAY; starting the inspector under xvfb-run" >&2
  exec xvfb-run -a -s "-screen 0 1600x1000x24" "$build/app/famc-inspector" "$sample"
fi

# The big shared sequences are unpacked once into a cache outside the clone, so that a second run
# (another clone, the same machine) does not unpack them again. Under CI=true the data must be
# there: a missing ../shared/data stops the run, and a test that needs it fails instead of
# skipping (tests/support/test_data.h).
export FAMC_SHARED_DATA=${FAMC_SHARED_DATA:-$root/../shared/data}
export FAMC_UNPACKED_DATA=${FAMC_UNPACKED_DATA:-${XDG_CACHE_HOME:-$HOME/.cache}/famc/data}
if [ "${CI:-}" = true ] && [ ! -d "$FAMC_SHARED_DATA" ]; then
  echo "dev.sh: CI=true but the shared data $FAMC_SHARED_DATA is missing" >&2
  exit 1
fi
phase "unpack shared data"
bash cmake/unpack-shared-data.sh "$FAMC_SHARED_DATA" "$FAMC_UNPACKED_DATA"

# Tests: everything registered with CTest; GUI tests need an X server, so the whole run is under Xvfb.
phase "test suite ($preset)"
xvfb-run -a -s "-screen 0 1600x1000x24" \
  ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900

# Sanitizers (issue 6): the codec, the CLI and their unit tests built with ASan + UBSan at -O1
# (the `asan` preset); any report or leak fails. The tests that need ../shared/data ran above;
# here the data is declared absent (FAMC_SHARED_DATA_ABSENT=1) and they skip: under ASan they
# would double the CI time. So are the seven tests that repeat whole encodes most (dense rate and
# quality sweeps, RD fronts, one encode per option-table row): three quarters of the sanitizer
# suite's time, while the shorter tests of the same suites still run every code path under ASan.
asan_repeats='RateControl\.NeverAboveTarget|QualityControl\.Target|CodecCli\.TargetBpfv'
asan_repeats+='|CompareCliTest\.(FrontsAreParetoOptimal|MeasuresMatchTheCurve|StedFrontDiffers)'
asan_repeats+='|ParamsCli\.EveryFlagOfTheTable'
phase "build (asan)"
cmake --preset asan
cmake --build --preset asan -j "$jobs"
phase "test suite (asan)"
ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  FAMC_SHARED_DATA="$root/build/asan/no-shared-data" FAMC_UNPACKED_DATA="$root/build/asan/no-shared-data" \
  FAMC_SHARED_DATA_ABSENT=1 \
  ctest --test-dir build/asan --output-on-failure -j "$jobs" --timeout 900 -FS shared_data -E "unpack_shared_data|$asan_repeats"

# Fuzzers (clang, libFuzzer + ASan + UBSan): each for FAMC_FUZZ_SECONDS (default 30 under CI, 60
# otherwise); any crash, timeout or memory blow-up fails. Prints executions per fuzzer.
phase "fuzzers (build and run)"
default_fuzz_seconds=60
[ "${CI:-}" = true ] && default_fuzz_seconds=30
FAMC_FUZZ_SECONDS=${FAMC_FUZZ_SECONDS:-$default_fuzz_seconds} FAMC_JOBS=$jobs bash cmake/run-fuzzers.sh
