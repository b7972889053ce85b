#!/usr/bin/env bash
# Installs the Debian packages diddy needs to build, run and test, and nothing else.
# Does nothing (and needs no root) when every package is already there.
#   bootstrap.sh [PACKAGE...]   those packages instead (fuzz/run.sh installs clang so)
# The same package names exist on Raspberry Pi OS bookworm.
set -euo pipefail

packages=(
  build-essential cmake ninja-build python3 # the toolchain: g++ 12, CMake 3.25; python3 for test scripts
  ccache                                    # a compiler cache outside the build folder (docs/ci.md)
  liblcm-dev liblcm-bin liblcm-java         # LCM: library, lcm-gen, lcm-logger, lcm.jar with lcm-spy
  libjchart2d-java default-jdk-headless     # what lcm-spy needs beside lcm.jar, and javac for the type jar
  libeigen3-dev libsqlite3-dev sqlite3      # kinematics, the whiteboard (and its command line)
  libcli11-dev libtomlplusplus-dev libspdlog-dev nlohmann-json3-dev   # command lines, config, logs, JSON
  libcpp-httplib-dev                        # the control panel's HTTP server
  libyaml-cpp-dev libpng-dev                # maps: their YAML and PNG images (core/map/)
  catch2                                    # unit tests
  iproute2 util-linux xvfb                  # tests: private network namespaces, a display for lcm-spy
  chromium python3-venv                     # the control panel's browser test: Debian's chromium, driven
                                            # headless by Playwright from a venv (scripts/browser-test-env.sh)
)
if [ $# -gt 0 ]; then
  packages=("$@")
fi

missing=()
for package in "${packages[@]}"; do
  # dpkg-query prints "install ok installed" only for a package that is fully installed.
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "bootstrap: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if ! command -v sudo >/dev/null; then
    echo "bootstrap: missing packages (${missing[*]}) and not root; run this script as root or install sudo" >&2
    exit 1
  fi
  sudo="sudo"
fi
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
