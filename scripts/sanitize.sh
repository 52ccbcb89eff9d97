#!/usr/bin/env bash
# Builds the unit tests of the pure parts (common, sim, slam, env) with AddressSanitizer,
# UndefinedBehaviorSanitizer and LeakSanitizer into build-asan/ and runs them; any report
# fails the run. The Fast DDS and libtorch tests are left to the main build: their
# libraries are not built with the sanitizers and report their own allocations.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" >/dev/null
targets=(common_test sim_test slam_test env_test)
cmake --build build-asan -j"$(nproc)" --target "${targets[@]}" asan_canary
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# The canary's planted out-of-bounds read must be caught, or the sanitizer is not on.
if build-asan/bin/asan_canary > build-asan/canary.log 2>&1 || ! grep -q "heap-buffer-overflow" build-asan/canary.log; then
  echo "sanitize: the canary's out-of-bounds read was not reported: AddressSanitizer is not on" >&2
  exit 1
fi
echo "sanitize: canary caught (heap-buffer-overflow)"
for t in "${targets[@]}"; do
  echo "sanitize: $t"
  (cd . && "build-asan/bin/$t" --gtest_brief=1)
done
echo "sanitize: all ${#targets[@]} test binaries clean"
