#!/usr/bin/env bash
# Builds net/fuzz/frame_fuzzer.cc with clang + libFuzzer (ASan, UBSan) in its
# own build dir and runs it for SECONDS on a copy of the seed corpus.
#   scripts/fuzz.sh SECONDS [extra libFuzzer flags]
# Needs Debian's `clang` and `libclang-rt-14-dev`. Exits non-zero on a crash.
set -euo pipefail
seconds=${1:?usage: scripts/fuzz.sh SECONDS}
shift
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CLASSMATE_FUZZ_BUILD_DIR:-$root/build-fuzz}
work=${CLASSMATE_FUZZ_WORK_DIR:-$build/fuzz-work}

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCLASSMATE_BUILD_GUI=OFF -DCLASSMATE_BUILD_TESTS=OFF -DCLASSMATE_BUILD_FUZZERS=ON >/dev/null
ninja -C "$build" classmate_frame_fuzzer

mkdir -p "$work/corpus" "$work/artifacts"
cp -n "$root"/net/fuzz/corpus/* "$work/corpus/" 2>/dev/null || true
echo "fuzzing frame decoder + handshake for ${seconds}s (corpus $work/corpus)"
"$build/net/classmate_frame_fuzzer" -max_total_time="$seconds" -max_len=4096 \
  -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$@" "$work/corpus"
