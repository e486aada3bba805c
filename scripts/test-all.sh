#!/usr/bin/env bash
# The README's test command (what CI runs): installs the dependencies, then
#   1. builds ShapeTF and runs every test (ctest; real-data tests skip without ../shared/data);
#   2. builds it again with clang, AddressSanitizer and UBSan and runs the whole suite there, with
#      LeakSanitizer on (Coin's own one-time allocations suppressed in tests/sanitizers/lsan.supp);
#   3. runs each fuzz harness from that build, deterministically: a fixed seed and a fixed number
#      of runs over the kept corpus and regression inputs (scripts/run-fuzzers.sh; open-ended
#      fuzzing is scripts/fuzz-long.sh, outside CI).
# `--quick` runs stage 1 only.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

# Both builds keep line tables only (-g1: function, file and line in backtraces and sanitizer
# reports, no local variables): sources compile about 30% faster than with -g (gcc), 10% (clang).
# Catch2's header is precompiled once per test layer (tests/CMakeLists.txt).
build_flags=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
             -DSHAPETF_PRECOMPILE_TEST_HEADERS=ON)

# Both builds through ccache where it is installed (scripts/install-deps.sh installs it): the
# library's, tools' and app's objects come from the cache when an earlier run compiled the same
# sources, in any clone (paths count relative to the clone's parent folder); the test sources,
# built against the precompiled Catch2 header, always compile.
parent="$(cd .. && pwd)"
if command -v ccache > /dev/null && [ "$parent" != "/" ]; then
  export CCACHE_BASEDIR="$parent" CCACHE_NOHASHDIR=1
  build_flags+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

echo "== stage 1: build and test"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo "${build_flags[@]}"
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
[ "${1:-}" = "--quick" ] && exit 0

echo "== stage 2: the suite under AddressSanitizer, UBSan and LeakSanitizer"
# Set before building too: test discovery runs the sanitized test executables.
export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer || echo /usr/lib/llvm-14/bin/llvm-symbolizer)"
# intercept_tls_get_addr=0: LeakSanitizer's tracking of dynamic TLS (the __tls_get_addr
# interceptor) guesses glibc's TLS block layout from an address and, where the guess is wrong,
# scans a garbage range and dies ("Tracer caught signal 11" in ScanRangeForPointers; "DTLS 10 at
# 0x2d74-0x1800003e76" with verbosity=1), depending only on where things happen to lie in memory:
# `shapetf render` with llvmpipe loaded hit it whenever the TF's path was long enough
# (google/sanitizers#1322). Without the interceptor dynamic TLS is not scanned; leaks are still
# found everywhere else.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:intercept_tls_get_addr=0
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
CC=clang CXX=clang++ cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo "${build_flags[@]}" \
  -DSHAPETF_SANITIZE=address,undefined -DSHAPETF_BUILD_FUZZERS=ON -DSHAPETF_BUILD_BENCH=OFF
cmake --build build-sanitize -j"$jobs"
# The soaks and the 512 x 512 x 1000 volume run in stage 1; under the sanitizers they would take
# most of the time budget. (The app's self-test runs here on pca.iv with trilinear samples, see
# tests/CMakeLists.txt; the long tests start first, see tests/TestCosts.cmake.)
ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -E "soak:|512 x 512 x 1000"

echo "== stage 3: fuzzing (deterministic)"
FUZZ_BUILD_DIR=build-sanitize bash scripts/run-fuzzers.sh
