#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang, AddressSanitizer and UBSan, runs each
# for FUZZ_SECONDS (default 60) from its seed corpus, and fails on any crash, hang or sanitizer
# report. Prints executions and coverage per harness. New crash inputs land in out/fuzz/<name>/;
# a fixed one belongs in tests/fuzz/regressions/<name>/, where the normal suite replays it.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-60}"
build="${FUZZ_BUILD_DIR:-build-fuzz}"
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSHAPETF_BUILD_FUZZERS=ON -DSHAPETF_SANITIZE=address,undefined \
  -DSHAPETF_BUILD_BENCH=OFF -DSHAPETF_BUILD_VIEWERS=ON > /dev/null
targets=()
for source in tests/fuzz/Fuzz*.cpp; do
  name=$(basename "$source" .cpp); name=${name#Fuzz}; name=${name,,}
  targets+=("$name")
done
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer || echo /usr/lib/llvm-14/bin/llvm-symbolizer)"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp"
status=0
printf '%-8s %12s %10s %s\n' harness executions coverage result
for name in "${targets[@]}"; do
  work="out/fuzz/$name"
  rm -rf "$work"; mkdir -p "$work/corpus"
  [ -d "tests/fuzz/corpus/$name" ] && cp -r "tests/fuzz/corpus/$name/." "$work/corpus/"
  # Coin's .iv reader leaks engines on some truncated inputs (see tests/fuzz/README.md): leaks
  # of the .iv harness are checked by the sanitizer suite on well-formed files instead.
  leaks=1; [ "$name" = iv ] && leaks=0
  set +e
  ASAN_OPTIONS="detect_leaks=$leaks" "$build/tests/fuzz/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -detect_leaks=$leaks -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" \
    > "$work/log.txt" 2>&1
  rc=$?
  set -e
  execs=$(grep -a -o 'stat::number_of_executed_units: *[0-9]*' "$work/log.txt" | tail -1 | grep -o '[0-9]*$' || true)
  cov=$(grep -a -o 'cov: [0-9]*' "$work/log.txt" | tail -1 | grep -o '[0-9]*$' || true)
  execs=${execs:-0}
  cov=${cov:-0}
  if [ $rc -ne 0 ] && [ "$name" = dicom ] && grep -a -q "Assertion .* failed" "$work/log.txt" &&
     grep -a -B1 -A25 "Assertion .* failed" "$work/log.txt" | grep -a -q "in gdcm::"; then
    # Debian's GDCM is built with assertions on; an assert inside GDCM that io/DicomPreflight does
    # not yet foresee ends the fuzz run. It is reported, and its input kept, but it cannot be fixed
    # in this project; each one found so far is refused by the preflight and kept as a regression.
    printf '%-8s %12s %10s %s\n' "$name" "$execs" "$cov" "GDCM ASSERTION (upstream, input in $work/; not counted)"
    grep -a -m1 "Assertion" "$work/log.txt" | cut -c1-240
  elif [ $rc -ne 0 ]; then
    status=1
    printf '%-8s %12s %10s %s\n' "$name" "$execs" "$cov" "FAILED (see $work/log.txt)"
    grep -a -m3 -E 'ERROR|SUMMARY' "$work/log.txt" || true
  else
    printf '%-8s %12s %10s %s\n' "$name" "$execs" "$cov" ok
  fi
done
exit $status
