#!/bin/bash
# The key-frame chunk of `famc encode SEQ --qr 0 --clusters 8` with each order setting (the
# default: vertex order kept, triangles in the codec's order; both orders kept; the codec's
# vertex order) against `draco_encoder -qp 14 -cl 10` on the same first frame (positions and
# faces only), in bits per vertex, with the chunk's parts as `famc info --json` reports them
# (issue 18).
#
#   tests/bench/keyframe_vs_draco.sh FAMC_BINARY DATA_DIR [SEQ...]
#
# Needs draco_encoder (Debian package `draco`) and python3. Writes into a temporary folder.
set -euo pipefail
famc=$1
data=$2
shift 2
sequences=("$@")
[ ${#sequences[@]} -gt 0 ] || sequences=(dance cow crane chicken-crossing horse-gallop)
command -v draco_encoder >/dev/null || { echo "draco_encoder not found (apt-get install draco)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf "%-17s %6s | %-11s %3s %8s %7s %7s %7s %7s | %9s %6s\n" sequence V "order v/t" var bytes bpv draco order_v order_t draco_enc ratio
for s in "${sequences[@]}"; do
  first=$(ls "$data/$s" | sort -V | head -1)
  grep -E '^(v|f) ' "$data/$s/$first" > "$tmp/frame0.obj"
  draco_encoder -i "$tmp/frame0.obj" -o "$tmp/frame0.drc" -qp 14 -cl 10 >/dev/null
  draco=$(stat -c %s "$tmp/frame0.drc")
  for order in keep/codec keep/keep codec/codec; do
    "$famc" encode "$data/$s" --qr 0 --clusters 8 --vertex-order "${order%/*}" \
      --triangle-order "${order#*/}" -q -o "$tmp/s.famc" >/dev/null
    "$famc" info "$tmp/s.famc" --json | python3 -c "
import json, sys
j = json.load(sys.stdin); k = j['key_frame']; v = j['vertices']; d = $draco
b = lambda x: 8.0 * x / v
print('%-17s %6d | %-11s %3d %8d %7.2f %7.2f %7.2f %7.2f | %9.2f %6.3f' % ('$s', v, '$order',
      k['variant'], k['bytes'], b(k['bytes']), b(k['draco_bytes']), b(k['order_vertex_bytes']),
      b(k['order_triangle_bytes']), b(d), k['bytes'] / d))"
  done
done
