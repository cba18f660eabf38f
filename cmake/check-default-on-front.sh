#!/usr/bin/env bash
# Is the inspector's first encode on the codec's Pareto front? (issue 13, "first encode on the
# front"). For each sequence: the first encode the inspector makes with its defaults (read from
# the sidecar of a headless --export), and `famc rd`'s front of (bpfv without the key frame, KG)
# with its default sweep; prints the front's KG at the first encode's own rate (piecewise linear
# between front points) and the ratio first / front. PASS when the ratio is at most 1.15.
#   cmake/check-default-on-front.sh [BUILD_DIR] [SEQUENCE...]   (default build/release, cow dance)
# Environment: FAMC_UNPACKED_DATA (default /work/data-cache), FAMC_RD_ARGS (extra `famc rd`
# options, e.g. "--cluster-counts 16 64"). Needs xvfb-run and jq. Exit status 1 when a sequence
# fails the check.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
shift || true
sequences=("$@")
((${#sequences[@]})) || sequences=(cow dance)
data=${FAMC_UNPACKED_DATA:-/work/data-cache}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

status=0
printf '%-18s %10s %9s %11s %7s  %s\n' sequence bpfv_nokey KG front_KG ratio verdict
for sequence in "${sequences[@]}"; do
  input=$data/$sequence
  xvfb-run -a -s "-screen 0 1600x1000x24" "$build/app/famc-inspector" "$input" \
    --export "$work/$sequence.png" --views decoded --legend off > /dev/null 2>&1
  rate=$(jq '.measures.bpfv_no_key_frame' "$work/$sequence.json")
  kg=$(jq '.measures.kg_percent' "$work/$sequence.json")
  # shellcheck disable=SC2086
  "$build/app/famc" rd "$input" --json --no-sted -q ${FAMC_RD_ARGS:-} > "$work/$sequence-rd.json"
  front_kg=$(jq -r '.front[] | "\(.bpfv_no_key) \(.kg)"' "$work/$sequence-rd.json" |
    awk -v r="$rate" '
      { rate[NR] = $1; kg[NR] = $2 }
      END {
        if (r <= rate[1]) { print kg[1]; exit }         # below the front: its first point
        for (i = 2; i <= NR; ++i)
          if (r <= rate[i]) { print kg[i-1] + (kg[i] - kg[i-1]) * (r - rate[i-1]) / (rate[i] - rate[i-1]); exit }
        print kg[NR]                                     # beyond the front: its last point
      }')
  verdict=$(awk -v a="$kg" -v b="$front_kg" 'BEGIN { r = a / b; printf "%.3f %s", r, (r <= 1.15 ? "PASS" : "FAIL") }')
  printf '%-18s %10.4f %9.4f %11.4f %7s  %s\n' "$sequence" "$rate" "$kg" "$front_kg" \
    "${verdict% *}" "${verdict#* }"
  [[ $verdict == *PASS ]] || status=1
  echo "  first encode: $(jq -c '.params | {qt, qw, qr, target_clusters, residual_mode}' \
    "$work/$sequence.json"), $(jq '.measures.clusters' "$work/$sequence.json") clusters"
done
exit $status
