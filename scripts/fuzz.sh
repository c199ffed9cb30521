#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time: scripts/fuzz.sh TARGET SECONDS [extra libFuzzer args]
#   TARGET: fuzz_obj fuzz_off fuzz_ply fuzz_stl fuzz_repair fuzz_upload fuzz_options (or "all")
# Builds the fuzzers (clang-14, -DDCQUAD_BUILD_FUZZ=ON) into ${DCQUAD_FUZZ_BUILD:-build-fuzz}/,
# writes the seed corpora there (fuzz/make_seeds.py), and keeps the growing corpus in
# <build>/corpus/TARGET and any crash in <build>/artifacts/. Exits non-zero on a crash.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET SECONDS}
seconds=${2:?usage: scripts/fuzz.sh TARGET SECONDS}
shift 2
build=${DCQUAD_FUZZ_BUILD:-build-fuzz}
all=(fuzz_obj fuzz_off fuzz_ply fuzz_stl fuzz_repair fuzz_upload fuzz_options)
if [ "$target" = all ]; then
  for t in "${all[@]}"; do bash "$0" "$t" "$seconds" "$@"; done
  exit 0
fi
command -v clang++-14 >/dev/null || { echo "fuzz.sh: clang++-14 not found (apt-get install clang-14 libclang-rt-14-dev)"; exit 2; }
if [ ! -f "$build/build.ninja" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DDCQUAD_BUILD_FUZZ=ON -DDCQUAD_BUILD_TESTS=OFF -DDCQUAD_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$build" --target "$target"
if [ ! -d "$build/seeds" ]; then python3 fuzz/make_seeds.py "$build/seeds" >/dev/null; fi
corpus="$build/corpus/$target"
mkdir -p "$corpus" "$build/artifacts"
dict=()
case "$target" in
  fuzz_obj|fuzz_off|fuzz_ply|fuzz_stl) dict=(-dict="fuzz/dict/${target#fuzz_}.dict") ;;
esac
seeds=()
if [ -d "$build/seeds/$target" ]; then seeds=("$build/seeds/$target"); fi
# -rss_limit_mb and -timeout turn memory blow-ups and hangs into findings too.
exec "$build/bin/$target" "$corpus" "${seeds[@]}" "${dict[@]}" -max_total_time="$seconds" \
  -max_len=65536 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$build/artifacts/$target-" "$@"
