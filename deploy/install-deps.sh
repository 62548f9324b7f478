#!/usr/bin/env bash
# Installs every build and test dependency of radbias from Debian 12's archive.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libgeographiclib-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libspdlog-dev libgtest-dev libgmock-dev libbenchmark-dev libcpp-httplib-dev
  python3-matplotlib python3-numpy python3-yaml
  libfastrtps-dev fastddsgen fastdds-tools default-jre-headless
  # tinyxml2 (Fast DDS's XML parser): the service checks its participant profile with it.
  libtinyxml2-dev
  # clang with its sanitizer and libFuzzer runtimes builds tests/fuzz.
  clang libclang-rt-14-dev
  # clang-format and clang-tidy keep every C/C++ file as .clang-format and
  # .clang-tidy say (ctest Format.*, Lint.*).
  clang-format clang-tidy
  # openssl makes the DDS Security material (deploy/security/).
  openssl
  # libpcap reads ASTERIX recordings (pcap, pcapng); tshark's ASTERIX dissector
  # is the independent oracle of the decoder's tests.
  libpcap-dev tshark
  # lintian checks the Debian package (ctest Package.deb); help2man makes
  # the installed programs' manual pages.
  lintian help2man
  # chromium renders the service's live view headless (ctest LiveView.*);
  # iproute2 makes the network namespaces of the several-host tests.
  chromium iproute2
  # Cyclone DDS, a second vendor: its subscriber (tests/interop/) reads what
  # radbias-service publishes (ctest Interop.*).
  cyclonedds-dev cyclonedds-tools
)
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
if ! "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${packages[@]}"; then
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${packages[@]}"
fi
