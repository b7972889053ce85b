# Cross-compiling diddy for arm64 (64-bit Raspberry Pi OS / Debian 12 on the Pi) on an x86-64
# Debian 12 PC. scripts/cross-build-arm64.sh makes the sysroot and uses this file; see
# docs/cross-build.md. By hand:
#
#   cmake -S . -B build-arm64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-arm64.cmake \
#         -DDIDDY_ARM64_SYSROOT=/path/to/sysroot
#
# The compiler is Debian's cross g++ (crossbuild-essential-arm64). The sysroot holds the arm64
# Debian packages diddy links, unpacked with dpkg -x (not installed: Debian's liblcm-dev and
# liblcm1 cannot be installed for two architectures at once). Libraries, headers and CMake
# packages are looked for in the sysroot only; programs (lcm-gen, python3, the compilers) on
# the host only, so the code generators run natively.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# The sysroot: -DDIDDY_ARM64_SYSROOT=..., else $DIDDY_ARM64_SYSROOT, else the script's default
# build-arm64/sysroot. CMake reads this file again for each try_compile, where only the
# variables named in CMAKE_TRY_COMPILE_PLATFORM_VARIABLES are passed on.
if(NOT DIDDY_ARM64_SYSROOT)
  if(DEFINED ENV{DIDDY_ARM64_SYSROOT})
    set(DIDDY_ARM64_SYSROOT $ENV{DIDDY_ARM64_SYSROOT})
  else()
    get_filename_component(DIDDY_ARM64_SYSROOT ${CMAKE_CURRENT_LIST_DIR}/../build-arm64/sysroot ABSOLUTE)
  endif()
endif()
set(DIDDY_ARM64_SYSROOT ${DIDDY_ARM64_SYSROOT} CACHE PATH "The arm64 sysroot (scripts/cross-build-arm64.sh makes it)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES DIDDY_ARM64_SYSROOT)
if(NOT EXISTS ${DIDDY_ARM64_SYSROOT}/usr/include/lcm/lcm.h)
  message(FATAL_ERROR "No arm64 sysroot at ${DIDDY_ARM64_SYSROOT} (no usr/include/lcm/lcm.h): "
    "scripts/cross-build-arm64.sh makes one, or give -DDIDDY_ARM64_SYSROOT=DIR")
endif()

set(CMAKE_SYSROOT ${DIDDY_ARM64_SYSROOT})
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

set(CMAKE_FIND_ROOT_PATH ${DIDDY_ARM64_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)   # lcm-gen, python3, javac: the host's
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)    # liblcm.so, libsqlite3.so, ...: the sysroot's
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)    # spdlog, fmt, Catch2, Eigen3, ...: the sysroot's

# qemu-user runs the arm64 test programs on the PC: catch_discover_tests lists their test
# cases at build time, and ctest runs them. -L makes qemu load the dynamic linker and the
# libraries from the sysroot. Without qemu the tests cannot run here (the script then
# configures with -DBUILD_TESTING=OFF).
find_program(DIDDY_QEMU_AARCH64 NAMES qemu-aarch64-static qemu-aarch64 DOC "qemu-user for arm64 (Debian: qemu-user-static)")
if(DIDDY_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${DIDDY_QEMU_AARCH64} -L ${DIDDY_ARM64_SYSROOT})
endif()
