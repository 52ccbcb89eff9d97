#!/usr/bin/env bash
# Installs, from Debian 12's archive, everything lsnav's build, tests and tools need.
# Idempotent: when every package is already installed it touches nothing, not even
# `apt-get update`.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libfastrtps-dev fastddsgen fastdds-tools default-jre-headless
  libeigen3-dev
  libtorch-dev libopenblas0-openmp   # without OpenBLAS libtorch uses the ~9x slower reference BLAS
  libbox2d-dev
  libprotobuf-dev protobuf-compiler
  libspdlog-dev
  libgtest-dev
  libcli11-dev                       # subcommands, --help and flag errors for every executable
  libxml2-utils                      # xmllint: tests check that rendered SVGs parse as XML
  iproute2                           # ip netns: multi-host tests
  nftables                           # nft: the multi-host test blocks multicast inside its namespaces
  openssl                            # deploy/security/make-keys.sh: the DDS Security CA, identities and signed documents
  docker-compose                     # `docker-compose config` validates deploy/docker-compose.yml in the tests
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
# Only refresh the package index when apt has never fetched one on this machine.
if [ -z "$(ls -A /var/lib/apt/lists 2>/dev/null | grep -v -e lock -e partial)" ] || \
   ! $SUDO apt-get install -y --no-install-recommends --dry-run "${missing[@]}" >/dev/null 2>&1; then
  $SUDO apt-get update
fi
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
