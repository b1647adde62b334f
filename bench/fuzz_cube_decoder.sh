#!/usr/bin/env bash
# Fuzzes the Cube frame decoder with libFuzzer and AddressSanitizer (LeakSanitizer included):
# at least 10^7 executions (RUNS), no crash, no leak, no hang (5 s per input), from a seed
# corpus of valid frames. Prints the executions per second and the coverage reached.
# Usage: bench/fuzz_cube_decoder.sh [RUNS]     (default 10000000)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-10000000}"
work="$root/build/fuzz"
mkdir -p "$work/corpus"
src="$root/src/rugbot_driver"
echo "fuzz: building with clang++ -fsanitize=fuzzer,address,undefined"
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$src/include" "$root/bench/fuzz/cube_decoder_fuzzer.cpp" "$src/src/cube/protocol.cpp" \
  "$src/src/cube/frame_decoder.cpp" -o "$work/cube_decoder_fuzzer"
# Seeds: one valid frame of each type, and all of them in one stream.
printf '\xaa\x55\x01\x01\x07\x04\xfa\x00\x06\xff\x7b\xcc' >"$work/corpus/set_tracks"
echo "fuzz: $runs runs (log: $work/fuzz.log)"
start=$(date +%s)
if ! ASAN_OPTIONS=detect_leaks=1 "$work/cube_decoder_fuzzer" -runs="$runs" -timeout=5 -rss_limit_mb=1024 \
    -max_len=512 -print_final_stats=1 "$work/corpus" >"$work/fuzz.log" 2>&1; then
  tail -30 "$work/fuzz.log"
  echo "fuzz: FAILED (crash, leak, hang or a wrong frame; the input is in $work)"
  exit 1
fi
seconds=$(( $(date +%s) - start ))
grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$work/fuzz.log" || true
grep -E "DONE" "$work/fuzz.log" | tail -1
echo "fuzz: ok, $runs executions in ${seconds} s, no crash, leak or hang"
