#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer harnesses with clang (ASan + UBSan) and runs each for a bounded time on the seed
# corpora the test suite writes (build/fuzz-seeds/<harness>/, by tests/unit/tst_fuzzseeds.cpp). Prints the
# executions per harness; exits non-zero on any crash, leak, timeout or sanitizer report, whose input is kept as
# build-fuzz/artifacts/<harness>-crash-*.
# Usage: scripts/fuzz.sh [SECONDS_PER_HARNESS] [HARNESS...]   (default 60 s, every harness)
# Environment: PALPATE_FUZZ_BUILD_DIR (build-fuzz), PALPATE_SEED_DIR (build/fuzz-seeds), PALPATE_FUZZ_JOBS
# (parallel compile jobs, default nproc).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
only=("$@")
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

# -O1 with line tables only: stack traces keep file:line, and the build is a fraction of -O2 -g's time.
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
  -DPALPATE_FUZZERS=ON -DPALPATE_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --parallel "${PALPATE_FUZZ_JOBS:-$(nproc)}"

if [ ! -d "$seeds" ]; then
  echo "note: no seed corpora in $seeds (run the test suite first: tst_fuzzseeds writes them); starting from nothing"
fi
mkdir -p "$build/artifacts"
status=0
summary=()
for harness in "$build"/fuzz/fuzz_*; do
  [ -x "$harness" ] && [ -f "$harness" ] || continue
  name=$(basename "$harness")
  if [ ${#only[@]} -gt 0 ] && ! printf '%s\n' "${only[@]}" | grep -qx "$name"; then continue; fi
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  seed_args=()
  [ -d "$seeds/$name" ] && seed_args+=("$seeds/$name")
  # Inputs that once crashed or leaked (committed): each run starts by replaying them.
  [ -d "$here/fuzz/regressions/$name" ] && seed_args+=("$here/fuzz/regressions/$name")
  # A harness whose input is structured text (the session JSON) has a dictionary of its keys: fuzz/<harness>.dict.
  dict_args=()
  [ -f "$here/fuzz/$name.dict" ] && dict_args+=("-dict=$here/fuzz/$name.dict")
  log="$build/$name.log"
  # The harnesses cap volumes at PALPATE_MAX_VOLUME_MB=512 (fuzz/fuzzinput.cpp), below -malloc_limit_mb, so a
  # header that asks for more is refused by the reader's own check; a bigger malloc is a missing check.
  # fast_unwind_on_malloc=0: teem and zlib have no frame pointers, so only the slow unwinder sees the teem
  # frames (_nrrdRead) that the narrow leak suppressions in tests/sanitizer/lsan-fuzz.supp name.
  rc=0
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:handle_abort=1:fast_unwind_on_malloc=0 \
  LSAN_OPTIONS=suppressions="$here/tests/sanitizer/lsan-fuzz.supp":print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions="$here/tests/sanitizer/ubsan.supp" \
  QT_LOGGING_RULES="*=false" \
    "$harness" -max_total_time="$seconds" -rss_limit_mb=3072 -malloc_limit_mb=2048 -timeout=20 \
      -artifact_prefix="$build/artifacts/$name-" -print_final_stats=1 "${dict_args[@]}" "$corpus" "${seed_args[@]}" >"$log" 2>&1 || rc=$?
  if [ $rc -ne 0 ]; then
    echo "FAILED: $name (exit $rc, see $log)"; grep -E "^==[0-9]+==|SUMMARY|runtime error|Test unit written" "$log" | head -20; status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  summary+=("$(printf '%-22s %10s executions in %ss%s' "$name" "$execs" "$seconds" "$([ $rc -ne 0 ] && echo '  FAILED')")")
done
printf '%s\n' "${summary[@]}"
exit $status
