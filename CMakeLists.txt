cmake_minimum_required(VERSION 3.25)
project(diddy VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# What a build makes beside the robot's programs, components and unit tests. The cross-build
# for the Pi (scripts/cross-build-arm64.sh) leaves both out: neither runs on the robot or
# under qemu (docs/ci.md).
option(DIDDY_BUILD_BENCHMARKS "Build the benchmarks in bench/ (bench/run.sh runs them)" ON)
option(DIDDY_BUILD_E2E_TESTS "Build the end-to-end tests' tools and register the end-to-end tests" ON)
# Compiles go through ccache when it is installed (docs/ci.md): its cache is outside the
# build folder, so a fresh clone on the same machine, as CI's, reuses what was compiled before.
include(cmake/CompilerCache.cmake)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Everything comes from Debian's packages (scripts/bootstrap.sh installs them).
find_package(Threads REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Catch2 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(CppHttplib REQUIRED)    # the control panel's HTTP server (cmake/FindCppHttplib.cmake)
# Debian's LCM ships a pkg-config file that needs glib's development files; LCM itself does not.
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
include(cmake/LcmHeaders.cmake)
if(NOT TARGET lcm::headers)
  message(FATAL_ERROR "${LCM_HEADERS_MISSING} (scripts/bootstrap.sh installs it)")
endif()
add_library(lcm::lcm UNKNOWN IMPORTED)
set_target_properties(lcm::lcm PROPERTIES IMPORTED_LOCATION ${LCM_LIBRARY} INTERFACE_LINK_LIBRARIES lcm::headers)
include(cmake/LcmSpySupport.cmake)

include(cmake/DiddyComponent.cmake)

# `cmake --install` uses fixed folders under the prefix, not GNUInstallDirs': an installed
# diddy-host finds its components from its own bin/ (core/host/component_directories.cpp),
# and the installed diddy-spy its jar.
set(DIDDY_INSTALL_JAVA_DIR share/diddy/java)

add_subdirectory(lcmtypes)
add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(apps)
add_subdirectory(components)
add_subdirectory(bench)
install(DIRECTORY config/ DESTINATION share/diddy/config FILES_MATCHING PATTERN "*.toml")
# The CMake package of the SDK: find_package(diddy) for components outside this tree.
include(cmake/DiddyPackage.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
