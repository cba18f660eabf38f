#!/usr/bin/env bash
# The inspector's interactive loop idle and while a 2-job compile runs (issue 14: a change during
# a compile at most 2x slower than idle). Runs `famc-inspector --benchmark-interaction INPUT
# --json` once idle, then again while this clone's codec library is compiled over and over with
# two jobs (no compiler cache, in a temporary build tree, at normal priority), and prints each
# figure idle, under the compile, and their ratio.
#   usage: tests/bench/interaction_under_compile.sh BUILD_DIR INPUT   (needs $DISPLAY, python3)
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BUILD_DIR INPUT" >&2; exit 2; }
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
inspector=$1/app/famc-inspector
input=$2
[ -x "$inspector" ] || { echo "$0: no inspector at $inspector" >&2; exit 1; }
[ -e "$input" ] || { echo "$0: no input $input" >&2; exit 1; }
work=$(mktemp -d)
compile_pid=""
cleanup() {
  [ -n "$compile_pid" ] && kill -- -"$compile_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

"$inspector" --benchmark-interaction "$input" --json > "$work/idle.json"
cmake -S "$root" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFAMC_BUILD_GUI=OFF \
  -DFAMC_BUILD_PLAYER=OFF -DFAMC_BUILD_TESTS=OFF -DFAMC_BUILD_BENCH=OFF \
  -DCMAKE_CXX_COMPILER_LAUNCHER= -DCMAKE_C_COMPILER_LAUNCHER= > "$work/configure.log"
set -m  # the compile loop gets its own process group, killed as a whole
(while true; do
   ninja -C "$work/build" -t clean > /dev/null
   CCACHE_DISABLE=1 ninja -C "$work/build" -j 2 famc_codec > /dev/null
 done) &
compile_pid=$!
set +m
sleep 15  # both compile jobs running
"$inspector" --benchmark-interaction "$input" --json > "$work/compile.json"

python3 - "$work/idle.json" "$work/compile.json" <<'PY'
import json, sys
idle, busy = (json.load(open(p)) for p in sys.argv[1:3])
print(f"{'figure':<20}{'idle':>10}{'compile':>10}{'ratio':>8}")
for key in ("first_view_s", "qr_change_s", "qt_change_s", "clusters_change_s", "max_stall_ms",
            "max_stall_cpu_ms", "playback_fps"):
    a, b = idle[key], busy[key]
    print(f"{key:<20}{a:>10.3f}{b:>10.3f}{b / a if a else float('nan'):>8.2f}")
PY
