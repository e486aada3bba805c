#!/usr/bin/env bash
# Open-ended fuzzing, apart from CI: every harness of tests/fuzz for SECONDS (first argument,
# default 600) from a random seed, the grown corpus kept in out/fuzz-long/<name>/corpus, so that
# runs build on each other. A finding (crash-*, timeout-*, oom-* in out/fuzz-long/<name>/) is
# reproduced, fixed, and its input kept in tests/fuzz/regressions/<name>/ (docs/hardening.md).
# CI's deterministic stage is `bash scripts/run-fuzzers.sh` without arguments.
set -euo pipefail
exec bash "$(dirname "$0")/run-fuzzers.sh" --long "${1:-600}"
