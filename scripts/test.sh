#!/usr/bin/env bash
# The whole test run, as the README gives it and .ci/run runs it: install the
# dependencies (if missing), build into build/ and run every CTest, then the sanitizer
# run (scripts/sanitize.sh: build-asan/, CTest label `sanitize`). Either failing fails it.
set -euo pipefail
cd "$(dirname "$0")/.."
# The fault tests SIGKILL Fast DDS processes, whose shared-memory segments stay in
# /dev/shm (2 GB after a few days of runs here); remove those of dead processes only.
trap 'fastdds shm clean >/dev/null 2>&1 || true' EXIT
./scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
./scripts/sanitize.sh
