#!/usr/bin/env bash
# Regenerates docs/benchmarks/*: famc-bench tables and RD plots, Google Benchmark figures of the
# codec's hot paths, the callgrind instruction count of the sample decoder, and the speed/memory
# targets on dance. The one command:
#   cmake/run-bench.sh [BUILD_DIR]        (default build/bench)
# Environment: FAMC_UNPACKED_DATA (unpacked sequences; default BUILD_DIR/data), FAMC_BENCH_ARGS
# (extra famc-bench options, e.g. "--sequences dance,cow"), FAMC_BENCH_MACHINE (free text added
# to the machine description), FAMC_BENCH_SKIP (any of: rd gbench callgrind targets).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/bench}
docs=$root/docs/benchmarks
skip=" ${FAMC_BENCH_SKIP:-} "
mkdir -p "$docs"

# Debian packages this script needs beyond the build ones (installed when missing and root).
missing=()
for pkg in libmeshoptimizer-dev libzstd-dev gnuplot-nox valgrind time; do
  dpkg -s "$pkg" > /dev/null 2>&1 || missing+=("$pkg")
done
if ((${#missing[@]})); then
  if [[ $(id -u) == 0 ]]; then apt-get install -y "${missing[@]}"; else
    echo "run-bench: missing packages: ${missing[*]} (apt-get install them)" >&2; exit 1; fi
fi

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFAMC_BUILD_GUI=OFF \
  -DFAMC_BUILD_PLAYER=OFF -DFAMC_BUILD_BENCH=ON > /dev/null
cmake --build "$build" -j2 --target famc famc_sample famc-bench bench_codec

export FAMC_UNPACKED_DATA=${FAMC_UNPACKED_DATA:-$build/data}
bash "$root/cmake/unpack-shared-data.sh" "$root/../shared/data" "$FAMC_UNPACKED_DATA"

machine="$(nproc) cores online, $(awk '/MemTotal/ {printf "%.1f GiB RAM", $2 / 1048576}' /proc/meminfo), load average at start $(cut -d' ' -f1 /proc/loadavg)${FAMC_BENCH_MACHINE:+, $FAMC_BENCH_MACHINE}"

if [[ $skip != *" rd "* ]]; then
  # shellcheck disable=SC2086
  "$build/tests/bench/famc-bench" --out "$docs" --machine "$machine" ${FAMC_BENCH_ARGS:-}
  rm -f "$docs"/*.gp "$docs"/*.dat.tmp
fi

if [[ $skip != *" gbench "* ]]; then
  "$build/tests/bench/bench_codec" --benchmark_out="$docs/bench_codec.json" \
    --benchmark_out_format=json | tee "$docs/bench_codec.txt"
fi

if [[ $skip != *" callgrind "* ]]; then
  bash "$root/cmake/callgrind-decoder.sh" "$build" "$build/callgrind" | tee "$docs/callgrind-decoder.txt"
fi

if [[ $skip != *" targets "* ]]; then
  dance=$FAMC_UNPACKED_DATA/dance
  out=$docs/speed-targets.txt
  {
    echo "Speed targets on dance ($(date -u '+%Y-%m-%d %H:%M UTC'); $machine)"
    echo "command: famc encode \$FAMC_UNPACKED_DATA/dance -o dance.famc -q   (default options)"
    /usr/bin/time -v "$build/app/famc" encode "$dance" -o "$build/dance.famc" -q 2>&1 |
      grep -E "Elapsed|Maximum resident|User time|System time"
    echo "command: famc decode dance.famc -o dance.pc2 -q"
    /usr/bin/time -v "$build/app/famc" decode "$build/dance.famc" -o "$build/dance-decoded.pc2" --format pc2 -q 2>&1 |
      grep -E "Elapsed|Maximum resident|User time|System time"
    echo "(famc times include reading the 201 OBJ files / writing the .pc2; bench_codec.txt has"
    echo " the in-memory BM_EncodeFull/dance, BM_ReencodeAfterQrChange/dance, BM_Decode/dance)"
  } | tee "$out"
fi
echo "run-bench: wrote $docs"
