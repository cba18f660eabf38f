#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine.
#   bash cmake/dev.sh inspector   install packages, build, open the inspector on the bundled sample
#   bash cmake/dev.sh test        install packages, build, run the whole test suite (under Xvfb)
# Environment: FAMC_PRESET (default "release"), FAMC_JOBS (default: number of cores).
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
