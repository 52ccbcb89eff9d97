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
cmake --build build-asan -j"$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for t in "${targets[@]}"; do
  echo "sanitize: $t"
  (cd . && "build-asan/bin/$t" --gtest_brief=1)
done
echo "sanitize: all ${#targets[@]} test binaries clean"
