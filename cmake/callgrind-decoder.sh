#!/usr/bin/env bash
# Instruction count of decoding the bundled sample (stable across noisy runs, unlike time):
#   cmake/callgrind-decoder.sh BUILD_DIR [OUT_DIR]
# Encodes BUILD_DIR/sample/sample.pc2 with default options, then runs `famc decode` under
# valgrind --tool=callgrind and prints "instructions: N" (whole process: start-up, reading the
# .famc, decoding, writing the .pc2) and "instructions in famc::Decode: N" (the decoder alone,
# inclusive). The callgrind profile stays in OUT_DIR (default
# BUILD_DIR/callgrind) for callgrind_annotate.
set -euo pipefail
build=${1:?usage: callgrind-decoder.sh BUILD_DIR [OUT_DIR]}
out=${2:-$build/callgrind}
famc=$build/app/famc
sample=$build/sample/sample.pc2
command -v valgrind > /dev/null || { echo "valgrind is not installed (apt-get install valgrind)" >&2; exit 1; }
[[ -x $famc ]] || { echo "$famc not built (cmake --build $build --target famc)" >&2; exit 1; }
[[ -f $sample ]] || { echo "$sample not built (cmake --build $build --target famc_sample)" >&2; exit 1; }
mkdir -p "$out"
"$famc" encode "$sample" -o "$out/sample.famc" -q > /dev/null
rm -rf "$out"/callgrind.out.* "$out/sample-decoded.pc2"
valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out.decode" \
  "$famc" decode "$out/sample.famc" -o "$out/sample-decoded.pc2" --format pc2 -q 2> "$out/valgrind.log" > /dev/null
count=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$out/valgrind.log")
[[ -n $count ]] || { echo "no instruction count in $out/valgrind.log" >&2; exit 1; }
# Inclusive count of famc::Decode alone (bytes in memory -> positions), without start-up and I/O.
decode=$(callgrind_annotate --inclusive=yes "$out/callgrind.out.decode" 2> /dev/null |
  sed -n 's/^ *\([0-9,]*\) .*:famc::Decode(std::span.*/\1/p' | head -1 | tr -d ,)
echo "instructions: $count (whole famc decode process)"
# Work done by the decoder's thread pool runs outside famc::Decode's call tree: add it.
pool=$(callgrind_annotate --inclusive=yes "$out/callgrind.out.decode" 2> /dev/null |
  sed -n 's/^ *\([0-9,]*\) .*:start_thread .*/\1/p' | head -1 | tr -d ,)
echo "instructions in famc::Decode: ${decode:-unknown} (calling thread) + ${pool:-0} (worker threads)"
echo "bytes: $(stat -c %s "$out/sample.famc")"
