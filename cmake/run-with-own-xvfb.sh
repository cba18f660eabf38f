#!/usr/bin/env bash
# Runs a command on an X server of its own (Xvfb, 1600x1000x24), so that GUI tests run in
# parallel without sharing a display, its focus or its active window.
#   bash cmake/run-with-own-xvfb.sh COMMAND [ARGS...]
# Xvfb picks a free display itself and writes its number to a pipe when it accepts clients
# (-displayfd), so concurrent starts cannot race for one display number. The command's exit code
# is returned; the server is stopped on every exit path.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: bash cmake/run-with-own-xvfb.sh COMMAND [ARGS...]" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "run-with-own-xvfb: Xvfb is not installed" >&2; exit 2; }

work=$(mktemp -d)
server=""
cleanup() {
  if [ -n "$server" ]; then kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
mkfifo "$work/display"
Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
server=$!
# The first line on the pipe is the display number; EOF before it means Xvfb failed to start.
display=""
if ! read -r -t 30 display <"$work/display" || [ -z "$display" ]; then
  echo "run-with-own-xvfb: Xvfb did not start:" >&2
  cat "$work/xvfb.log" >&2
  exit 2
fi
export DISPLAY=":$display"
set +e
"$@"
status=$?
set -e
exit "$status"
