#!/usr/bin/env bash
# Builds the libFuzzer targets (notation parsers, documents, glove codecs) with clang (build-fuzz/)
# and runs each one for a bounded time on a copy of its seed corpus (tests/fuzz/corpus), two at a
# time. A crash, a sanitizer report or a failed check fails the run with the input that caused it
# (saved as build-fuzz/crash-NAME-*); each target's log is build-fuzz/logs/TARGET.log.
#   FUZZ_SECONDS   seconds per target (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/common.sh
signwright_install_packages
seconds="${FUZZ_SECONDS:-60}"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS=-Wno-unknown-warning-option \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
  -DSIGNWRIGHT_FUZZ=ON -DSIGNWRIGHT_BUILD_BENCHMARKS=OFF -DSIGNWRIGHT_SUTTON_NPM=OFF \
  -DSIGNWRIGHT_PLUGINS=all >/dev/null
targets=(fuzz_fsw fuzz_hamnosys fuzz_sigml fuzz_stokoe fuzz_posture fuzz_gesture fuzz_sign
  fuzz_text fuzz_lexicon fuzz_devices)
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}"
mkdir -p build-fuzz/logs
# One target's run; its output (with -print_final_stats) goes to build-fuzz/logs/TARGET.log.
fuzz_one() {
  local target="$1" name="${1#fuzz_}"
  local corpus="build-fuzz/corpus/$name"
  mkdir -p "$corpus"
  cp -n tests/fuzz/corpus/"$name"/* "$corpus"/ 2>/dev/null || true
  (cd build-fuzz && ./bin/"$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
     -print_final_stats=1 -artifact_prefix="crash-$name-" "corpus/$name") \
    >"build-fuzz/logs/$target.log" 2>&1
}
# Two targets at a time (the machine has two cores), so the whole run takes about half as long.
failed=()
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  pair=("${targets[@]:i:2}")
  pids=()
  for target in "${pair[@]}"; do
    echo "signwright: fuzzing $target for ${seconds}s" >&2
    fuzz_one "$target" &
    pids+=($!)
  done
  for j in "${!pids[@]}"; do
    target="${pair[$j]}"
    if wait "${pids[$j]}"; then
      grep -E '^stat::(number_of_executed_units|peak_rss_mb)' "build-fuzz/logs/$target.log" |
        sed "s/^/$target /" >&2
    else
      tail -n 60 "build-fuzz/logs/$target.log" >&2
      failed+=("$target")
    fi
  done
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "signwright: fuzzing failed: ${failed[*]} (inputs: build-fuzz/crash-*)" >&2
  exit 1
fi
echo "signwright: fuzzing found nothing in ${seconds}s per target" >&2
