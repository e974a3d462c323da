#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer harnesses with clang (ASan + UBSan) and runs each for a bounded time on the seed
# corpora the test suite writes (build/fuzz-seeds/<harness>/). Prints executions per harness; exits non-zero
# on any crash, leak or sanitizer report.
# Usage: scripts/fuzz.sh [SECONDS_PER_HARNESS]   (default 60)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build=${PALPATE_FUZZ_BUILD_DIR:-$here/build-fuzz}
seeds=${PALPATE_SEED_DIR:-$here/build/fuzz-seeds}

need=(clang libclang-rt-14-dev)
missing=()
for p in "${need[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPALPATE_FUZZERS=ON -DPALPATE_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)"

status=0
summary=()
for harness in "$build"/fuzz/fuzz_*; do
  [ -x "$harness" ] || continue
  name=$(basename "$harness")
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  seed_args=()
  [ -d "$seeds/$name" ] && seed_args+=("$seeds/$name")
  log="$build/$name.log"
  if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
       QT_LOGGING_RULES="*=false" \
       "$harness" -max_total_time="$seconds" -rss_limit_mb=3072 -malloc_limit_mb=2048 -timeout=20 \
       -print_final_stats=1 "$corpus" "${seed_args[@]}" >"$log" 2>&1; then
    echo "FAILED: $name (see $log)"; tail -40 "$log"; status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  summary+=("$(printf '%-22s %10s executions in %ss' "$name" "$execs" "$seconds")")
done
printf '%s\n' "${summary[@]}"
exit $status
