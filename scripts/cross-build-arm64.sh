#!/usr/bin/env bash
# Cross-builds diddy for arm64 (the Raspberry Pi's 64-bit OS) on an x86-64 Debian 12 PC into
# build-arm64/ (or $DIDDY_ARM64_BUILD_DIR), and runs the unit tests there under qemu-user.
# docs/cross-build.md tells how, what runs under qemu, and how to copy the result to the Pi.
#
#   cross-build-arm64.sh              install what is missing, build, run the unit tests
#   cross-build-arm64.sh --no-tests   build only (everything but the tests)
#
# 1. Installs the host's tools: Debian's cross compiler (crossbuild-essential-arm64),
#    qemu-user-static, and the native lcm-gen, cmake, ninja and python3 the build runs.
# 2. Makes the sysroot build-arm64/sysroot: the arm64 .debs of every library the build links
#    and what those need at link and run time, fetched with `apt-get download NAME:arm64`
#    (after `dpkg --add-architecture arm64`) into build-arm64/debs and unpacked with dpkg -x.
#    They are never installed: Debian's liblcm-dev and liblcm1 cannot be installed for two
#    architectures at once, and the native ones must stay. The sysroot is made again only when
#    Debian's versions change.
# 3. Configures with cmake/toolchain-arm64.cmake and builds what runs on the robot (programs,
#    components, drivers) and the unit tests; not the benchmarks nor the end-to-end tests'
#    tools, which run on neither the Pi nor qemu (lcm-gen and the Python generators run natively).
# 4. Runs every unit test (not the end-to-end ones, nor the two Python checks, which the native
#    run has done) with ctest; each arm64 test program runs under qemu-aarch64-static -L sysroot.
#    Without qemu the tests are not built, and the script says so; in CI (CI set) that is an error.
# Each stage prints how long it took (scripts/stage-lib.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/stage-lib.sh"
build=${DIDDY_ARM64_BUILD_DIR:-$root/build-arm64}
sysroot=$build/sysroot
debs=$build/debs
started=$SECONDS

run_tests=yes
case "${1:-}" in
  "") ;;
  --no-tests) run_tests=no ;;
  *) echo "usage: $0 [--no-tests]" >&2; exit 2 ;;
esac

say() { echo "cross-build-arm64: $*"; }

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi

# --- 1. The host's tools -------------------------------------------------------------------
install_tools() {
  host_packages=(crossbuild-essential-arm64 cmake ninja-build python3 liblcm-bin)
  if [ "$run_tests" = yes ] && ! command -v qemu-aarch64-static >/dev/null && ! command -v qemu-aarch64 >/dev/null; then
    host_packages+=(qemu-user-static)
  fi
  # bootstrap.sh installs only what is missing (apt-get update first), and needs root only then.
  if ! "$root/scripts/bootstrap.sh" "${host_packages[@]}"; then
    # Only qemu may be missing from a registry without it: build anyway, and say so below.
    "$root/scripts/bootstrap.sh" crossbuild-essential-arm64 cmake ninja-build python3 liblcm-bin
  fi
}
stage_begin "arm64: tools"; install_tools; stage_end

qemu=""
if [ "$run_tests" = yes ]; then
  qemu=$(command -v qemu-aarch64-static || command -v qemu-aarch64 || true)
  if [ -z "$qemu" ] && [ -n "${CI:-}" ]; then
    echo "cross-build-arm64: no qemu-aarch64-static (Debian: qemu-user-static): in CI (CI is set) the" \
      "arm64 unit tests must run, not be skipped" >&2
    exit 1
  fi
fi

# --- 2. The sysroot ------------------------------------------------------------------------
# What the build links, with everything their libraries need (apt-cache resolves it):
# the C and C++ runtime, which qemu loads the test programs with, and the kernel's headers
# (linux-libc-dev: linux/i2c-dev.h for the hardware drivers).
with_dependencies=(
  liblcm1 libglib2.0-0                        # LCM and what liblcm.so needs
  libsqlite3-dev libspdlog-dev libfmt-dev libtomlplusplus-dev catch2
  libcpp-httplib-dev                          # the control panel (and OpenSSL, zlib, Brotli, which it links)
  libyaml-cpp-dev libpng-dev                  # maps (core/map/): yaml-cpp, and libpng with zlib
  libc6-dev linux-libc-dev libstdc++6 libgcc-s1
)
# liblcm-dev alone: it depends on liblcm-bin, the arm64 lcm-gen, which cannot run here (the
# host's /usr/bin/lcm-gen does). Header-only libraries are Architecture: all packages; they go
# into the sysroot too, so that every CMake package is found in one place.
alone=(liblcm-dev)
architecture_all=(libeigen3-dev nlohmann-json3-dev libcli11-dev)

make_sysroot() {
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    say "adding the arm64 architecture to dpkg (for apt-get download; nothing arm64 is installed)"
    $sudo dpkg --add-architecture arm64
    $sudo apt-get update -q
  elif ! apt-cache show liblcm1:arm64 >/dev/null 2>&1; then
    $sudo apt-get update -q
  fi

  arm64() { local name; for name in "$@"; do echo "$name:arm64"; done; }
  mapfile -t wanted < <(
    {
      apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
          --no-replaces --no-enhances $(arm64 "${with_dependencies[@]}") |
        grep -E '^[a-z0-9][a-z0-9.+-]*:arm64$'   # real arm64 packages: no <virtual> ones, no host ones
      arm64 "${alone[@]}"
      printf '%s\n' "${architecture_all[@]}"
    } | sort -u)
  # apt-get download --print-uris: 'URI' FILE SIZE HASH, one line a package, for Debian's
  # current versions: the file names say which .debs the sysroot is made of.
  mapfile -t files < <(apt-get download --print-uris "${wanted[@]}" | awk '{ print $2 }' | sort)
  if [ ${#files[@]} -ne ${#wanted[@]} ]; then
    say "apt-get found ${#files[@]} .debs for the ${#wanted[@]} packages: ${wanted[*]}" >&2
    exit 1
  fi

  stamp=$sysroot/.diddy-sysroot-debs   # the .debs the sysroot was unpacked from
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$(printf '%s\n' "${files[@]}")" ]; then
    say "sysroot $sysroot is up to date (${#files[@]} packages)"
  else
    mkdir -p "$debs"
    missing=()
    for file in "${files[@]}"; do
      if [ ! -s "$debs/$file" ]; then
        name=${file%%_*}
        architecture=${file##*_}; architecture=${architecture%.deb}
        if [ "$architecture" = all ]; then missing+=("$name"); else missing+=("$name:$architecture"); fi
      fi
    done
    if [ ${#missing[@]} -gt 0 ]; then
      say "downloading ${#missing[@]} arm64 packages into $debs"
      sandbox=()
      if [ "$(id -u)" -eq 0 ]; then
        sandbox=(-o APT::Sandbox::User=root)  # _apt may not write into the build folder
      fi
      (cd "$debs" && apt-get download -q "${sandbox[@]}" "${missing[@]}")
    fi

    say "unpacking ${#files[@]} packages into $sysroot"
    rm -rf "$sysroot.new"
    mkdir -p "$sysroot.new"
    for file in "${files[@]}"; do
      dpkg -x "$debs/$file" "$sysroot.new"
    done
    # Absolute symlinks (libfoo.so -> /lib/aarch64-linux-gnu/libfoo.so.1) would point into the
    # PC's own / : make them relative, inside the sysroot, for the linker and for qemu -L.
    while IFS= read -r -d '' link; do
      target=$(readlink "$link")
      ln -sfn "$(realpath -s -m --relative-to="$(dirname "$link")" "$sysroot.new$target")" "$link"
    done < <(find "$sysroot.new" -type l -lname '/*' -print0)
    printf '%s\n' "${files[@]}" >"$sysroot.new/.diddy-sysroot-debs"
    rm -rf "$sysroot"
    mv "$sysroot.new" "$sysroot"
    # The cache keeps only the current versions.
    for file in "$debs"/*.deb; do
      if ! printf '%s\n' "${files[@]}" | grep -qxF "$(basename "$file")"; then rm -f "$file"; fi
    done
  fi
}
stage_begin "arm64: sysroot"; make_sysroot; stage_end

# --- 3. Configure and build ----------------------------------------------------------------
testing=OFF
if [ -n "$qemu" ]; then testing=ON; fi
generator=(-G Ninja)
if [ -f "$build/CMakeCache.txt" ]; then generator=(); fi
stage "arm64: configure" cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchain-arm64.cmake" -DDIDDY_ARM64_SYSROOT="$sysroot" \
  -DBUILD_TESTING=$testing -DDIDDY_BUILD_BENCHMARKS=OFF -DDIDDY_BUILD_E2E_TESTS=OFF
stage "arm64: build" cmake --build "$build" -j "$(nproc)"
say "built for arm64 in $((SECONDS - started)) s: $build/bin, $build/components" \
  "(cmake --install $build --prefix DIR stages it for the Pi)"

# --- 4. The unit tests under qemu ----------------------------------------------------------
if [ "$run_tests" = no ]; then
  stage_not_run "arm64: tests" "--no-tests"
  exit 0
fi
if [ -z "$qemu" ]; then
  stage_not_run "arm64: tests" "no qemu-aarch64-static (Debian: qemu-user-static)"
  say "WARNING: no qemu-aarch64-static (Debian: qemu-user-static): the arm64 build is done, but" \
    "the tests were NOT built and NOT run"
  exit 0
fi
say "running the unit tests under $qemu -L $sysroot (not the end-to-end tests)"
cd "$build"
# The end-to-end tests are not built here (real processes in network namespaces, and the
# isolated instances' test, which execs diddy-child-host: qemu-user cannot); docs: and *.py
# are Python checks, not arm64 code.
stage "arm64: tests" env -u DIDDY_STAGE_LOG ctest --output-on-failure -j "$(nproc)" -E '^(e2e|docs): |\.py$'
