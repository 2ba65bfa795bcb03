#!/usr/bin/env bash
# Installs Umbra's build and test dependencies from Debian 12 packages.
# Idempotent: packages already present are skipped, and apt is not touched
# when nothing is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libcgal-dev libboost-dev libgmp-dev libmpfr-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libssl-dev openssl
  pybind11-dev python3-dev python3-numpy
)
# Extra packages for the optional suites: sanitizers/fuzzing, browser, netns,
# the Python package's tests and example, the ROS 2 bridge's fake robots (Cyclone DDS).
if [[ "${UMBRA_EXTRA_DEPS:-0}" == 1 ]]; then
  PACKAGES+=(clang clang-format nodejs libclang-rt-14-dev chromium iproute2 nftables iputils-ping procps python3 python3-yaml
             python3-pytest python3-matplotlib cyclonedds-dev cyclonedds-tools)
fi
# Container tools for the opt-in container test (scripts/container-test.sh,
# docs/containers.md); dnsname lets containers on a podman network resolve
# each other by name.
if [[ "${UMBRA_CONTAINER_DEPS:-0}" == 1 ]]; then
  PACKAGES+=(podman runc podman-compose debootstrap golang-github-containernetworking-plugin-dnsname)
fi

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
