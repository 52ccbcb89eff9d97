#!/usr/bin/env bash
# Installs the Debian dependencies (if missing), configures and builds lsnav into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
