#!/usr/bin/env bash
# Regenerates the .famc seeds of tests/fuzz/corpus/{decode,probe} with the real encoder:
#   bash tests/fuzz/make_famc_seeds.sh path/to/famc
# Inputs: tests/support/synthetic.h WavySheet(6, 6, false) and WavySheet(4, 3, true), written as
# OBJ + PC2 by the Python below (same formula). The seeds named *_v2.famc were made when the
# encoder always wrote format 2 (it now writes format 1 unless a format-2 tool is chosen, so
# sheet_dct_v2 and the like come out as format 1 today); the format-1 seeds without a suffix were
# made by the first encoder and are kept as they are, like sheet_context_order.famc and
# sheet_codec_order.famc (copies of the golden streams with key-frame variants 2 and 3).
set -euo pipefail
famc=${1:?usage: make_famc_seeds.sh FAMC_EXECUTABLE}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp" <<'PY'
import math, struct, sys
def sheet(n, frames, cube):
    V = n * n + (8 if cube else 0)
    tris = []
    for i in range(n - 1):
        for j in range(n - 1):
            v = i * n + j
            tris += [(v, v + 1, v + n + 1), (v, v + n + 1, v + n)]
    if cube:
        for f in [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7),
                  (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]:
            tris.append(tuple(n * n + k for k in f))
    pos = []
    for f in range(frames):
        t, fr = f / 25.0, []
        for i in range(n):
            for j in range(n):
                x, y = j / (n - 1), i / (n - 1)
                fr.append((x, y, 0.15 * math.sin(6 * x - 4 * t) * x))
        if cube:
            a = 1.5 * t
            for k in range(8):
                cx, cy, cz = [0.1 if k & b else -0.1 for b in (1, 2, 4)]
                fr.append((1.4 + math.cos(a) * cx - math.sin(a) * cy + 0.2 * t,
                           0.5 + math.sin(a) * cx + math.cos(a) * cy, 0.3 + cz))
        pos.append(fr)
    return V, tris, pos
def write(name, n, frames, cube):
    V, tris, pos = sheet(n, frames, cube)
    with open(f"{sys.argv[1]}/{name}.obj", "w") as o:
        o.writelines("v %r %r %r\n" % p for p in pos[0])
        o.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris)
    with open(f"{sys.argv[1]}/{name}.pc2", "wb") as o:
        o.write(b"POINTCACHE2\0" + struct.pack("<iiffi", 1, V, 0, 1, frames))
        for fr in pos:
            for p in fr:
                o.write(struct.pack("<3f", *p))
write("sheet", 6, 6, False)
write("cube", 4, 3, True)
PY
enc() { "$famc" encode -q --threads 1 "$@"; }
enc "$tmp/sheet.pc2" -o "$tmp/sheet_dct_v2.famc"
enc "$tmp/sheet.pc2" -o "$tmp/sheet_temporal_segments_v2.famc" --residual-mode temporal --segment 3
enc "$tmp/sheet.pc2" -o "$tmp/sheet_original_no_residuals_v2.famc" --mode original --qr 0
enc "$tmp/cube.pc2" -o "$tmp/sheet_cube_v2.famc"
enc "$tmp/sheet.pc2" -o "$tmp/sheet_all_tools_v2.famc" --residual-mode auto --dct-block 2 \
    --transform-ld on --barycentre-removal on
enc "$tmp/cube.pc2" -o "$tmp/sheet_cube_ld_v2.famc" --residual-mode ld --mode original \
    --barycentre-removal on
for dir in decode probe; do cp "$tmp"/*.famc "$here/corpus/$dir/"; done
