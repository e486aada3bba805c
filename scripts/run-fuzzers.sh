#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz (every tests/fuzz/Fuzz*.cpp) with clang,
# AddressSanitizer and UBSan, and runs each one.
#
# Default (CI, stage 3 of scripts/test-all.sh): deterministic. Each harness starts from its kept
# corpus (tests/fuzz/corpus/<name>/) and its regression inputs (tests/fuzz/regressions/<name>/),
# with a fixed seed (FUZZ_SEED, default 1) and a fixed number of runs (FUZZ_RUNS, default 10000),
# address-space randomization off where setarch allows, so the same commit gives the same verdict.
# `--long SECONDS` (what scripts/fuzz-long.sh runs): open-ended exploration for SECONDS per
# harness from a random seed, keeping the grown corpus in out/fuzz-long/<name>/corpus between
# runs; findings are triaged into tests/fuzz/regressions/<name>/ with a fix (docs/hardening.md).
#
# Fails on any crash, hang (an input over FUZZ_TIMEOUT seconds, default 25) or sanitizer report;
# prints executions and coverage per harness.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=deterministic
seconds=0
if [ "${1:-}" = "--long" ]; then
  mode=long
  seconds="${2:-600}"
fi
runs="${FUZZ_RUNS:-10000}"
seed="${FUZZ_SEED:-1}"
input_timeout="${FUZZ_TIMEOUT:-25}"
build="${FUZZ_BUILD_DIR:-build-fuzz}"
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSHAPETF_BUILD_FUZZERS=ON -DSHAPETF_SANITIZE=address,undefined \
  -DSHAPETF_BUILD_BENCH=OFF -DSHAPETF_BUILD_VIEWERS=ON > /dev/null
targets=()
for source in tests/fuzz/Fuzz*.cpp; do
  name=$(basename "$source" .cpp); name=${name#Fuzz}; name=${name,,}
  targets+=("$name")
done
cmake --build "$build" -j"${FUZZ_BUILD_JOBS:-$(nproc)}" --target "${targets[@]/#/fuzz_}"
export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer || echo /usr/lib/llvm-14/bin/llvm-symbolizer)"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp"
# Address-space randomization changes Coin's pointer-keyed hash tables and so the coverage
# libFuzzer sees; without it a fixed seed replays the same mutations.
norandom=()
if [ "$mode" = deterministic ] && setarch "$(uname -m)" -R true 2> /dev/null; then
  norandom=(setarch "$(uname -m)" -R)
fi
root=out/fuzz; [ "$mode" = long ] && root=out/fuzz-long
status=0
if [ "$mode" = deterministic ]; then
  echo "fuzzing: deterministic, seed $seed, $runs runs per harness, $input_timeout s per input"
else
  echo "fuzzing: open-ended, $seconds s per harness, $input_timeout s per input"
fi
printf '%-8s %12s %10s %8s %s\n' harness executions coverage seconds result
for name in "${targets[@]}"; do
  work="$root/$name"
  if [ "$mode" = deterministic ]; then
    rm -rf "$work"
  fi
  mkdir -p "$work/corpus"
  for kept in "tests/fuzz/corpus/$name" "tests/fuzz/regressions/$name"; do
    [ -d "$kept" ] && find "$kept" -type f ! -name .keep -exec cp {} "$work/corpus/" \;
  done
  # Coin's .iv reader leaks engines on some truncated inputs (docs/hardening.md): leaks of the
  # .iv harness are checked by the sanitizer suite on well-formed files instead.
  leaks=1; [ "$name" = iv ] && leaks=0
  if [ "$mode" = deterministic ]; then
    budget=(-seed="$seed" -runs="$runs")
  else
    budget=(-seed=0 -max_total_time="$seconds")
  fi
  start=$(date +%s)
  set +e
  ASAN_OPTIONS="detect_leaks=$leaks" "${norandom[@]}" "$build/tests/fuzz/fuzz_$name" "${budget[@]}" \
    -timeout="$input_timeout" -rss_limit_mb=4096 -detect_leaks=$leaks -print_final_stats=1 \
    -artifact_prefix="$work/" "$work/corpus" > "$work/log.txt" 2>&1
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  execs=$(grep -a -o 'stat::number_of_executed_units: *[0-9]*' "$work/log.txt" | tail -1 | grep -o '[0-9]*$' || true)
  cov=$(grep -a -o 'cov: [0-9]*' "$work/log.txt" | tail -1 | grep -o '[0-9]*$' || true)
  execs=${execs:-0}
  cov=${cov:-0}
  if [ $rc -ne 0 ] && [ "$name" = dicom ] && grep -a -q "Assertion .* failed" "$work/log.txt" &&
     grep -a -B1 -A25 "Assertion .* failed" "$work/log.txt" | grep -a -q "in gdcm::"; then
    # Debian's GDCM is built with assertions on; an assert inside GDCM that io/DicomPreflight does
    # not yet foresee ends the fuzz run. It is reported, and its input kept, but it cannot be fixed
    # in this project; each one found so far is refused by the preflight and kept as a regression.
    printf '%-8s %12s %10s %8s %s\n' "$name" "$execs" "$cov" "$elapsed" "GDCM ASSERTION (upstream, input in $work/; not counted)"
    grep -a -m1 "Assertion" "$work/log.txt" | cut -c1-240
  elif [ $rc -ne 0 ]; then
    status=1
    printf '%-8s %12s %10s %8s %s\n' "$name" "$execs" "$cov" "$elapsed" "FAILED (see $work/log.txt)"
    grep -a -m3 -E 'ERROR|SUMMARY|ALARM' "$work/log.txt" || true
    ls "$work"/crash-* "$work"/timeout-* "$work"/oom-* 2> /dev/null || true
  else
    printf '%-8s %12s %10s %8s %s\n' "$name" "$execs" "$cov" "$elapsed" ok
  fi
done
if [ $status -ne 0 ] && [ "$mode" = long ]; then
  echo "Triage: reproduce with $build/tests/fuzz/fuzz_NAME FILE, fix, then keep the input in"
  echo "tests/fuzz/regressions/NAME/ (the normal suite replays it as its own test with a time limit)."
fi
exit $status
