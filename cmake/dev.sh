#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine.
#   bash cmake/dev.sh inspector   install packages, build, open the inspector on the bundled sample
#   bash cmake/dev.sh test        install packages, build, run the whole test suite (under Xvfb)
# Environment: FAMC_PRESET (default "release"), FAMC_JOBS (default: number of cores),
#   FAMC_FUZZ_SECONDS (seconds per fuzzer in `test`, default 60).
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

bash cmake/install-deps.sh
# A compiler cache outside the clone (~/.cache/ccache) makes rebuilds and repeated CI runs fast;
# paths are hashed relative to the clone, so a clone elsewhere still hits.
if command -v ccache >/dev/null 2>&1; then
  export CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
fi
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

# Tests: everything registered with CTest; GUI tests need an X server, so the whole run is under Xvfb.
export FAMC_SHARED_DATA=${FAMC_SHARED_DATA:-$root/../shared/data}
xvfb-run -a -s "-screen 0 1600x1000x24" \
  ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900

# Sanitizers (issue 6): the codec, the CLI and their unit tests built with ASan + UBSan at -O1
# (the `asan` preset); any report or leak fails. Tests that need ../shared/data skip here (they
# ran above; under ASan they would double the CI time).
cmake --preset asan
cmake --build --preset asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  FAMC_SHARED_DATA="$root/build/asan/no-shared-data" FAMC_UNPACKED_DATA="$root/build/asan/no-shared-data" \
  ctest --test-dir build/asan --output-on-failure -j "$jobs" --timeout 900 -FS shared_data -E unpack_shared_data

# Fuzzers (clang, libFuzzer + ASan + UBSan): each for FAMC_FUZZ_SECONDS (default 60); any crash,
# timeout or memory blow-up fails. Prints executions and executions per second per fuzzer.
FAMC_FUZZ_SECONDS=${FAMC_FUZZ_SECONDS:-60} FAMC_JOBS=$jobs bash cmake/run-fuzzers.sh
