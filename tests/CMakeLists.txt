# Real test components, loaded for real by the unit and end-to-end tests.
set(TEST_COMPONENT_DIR ${CMAKE_CURRENT_BINARY_DIR}/components)
foreach(behaviour 1 2)
  diddy_add_component(echo_v${behaviour} SOURCES components/echo_component.cpp OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR})
  target_compile_definitions(echo_v${behaviour} PRIVATE ECHO_BEHAVIOUR=${behaviour} ECHO_VERSION="1.${behaviour}")
endforeach()
# The same component without -fno-gnu-unique: the library that can never be unloaded.
diddy_add_component(echo_pinned SOURCES components/echo_component.cpp OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR}
  ALLOW_GNU_UNIQUE)
diddy_add_component(throws_in_start SOURCES components/throws_in_start.cpp OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR})
diddy_add_component(slow SOURCES components/slow_component.cpp OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR})
diddy_add_component(crasher SOURCES components/crash_component.cpp OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR})
diddy_add_component(sequence_counter SOURCES components/sequence_counter.cpp OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR})
diddy_add_component(burst_sender SOURCES components/burst_sender.cpp OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR})
diddy_add_component(wrong_abi SOURCES components/wrong_abi.cpp OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR})
add_library(not_a_component MODULE components/not_a_component.cpp)
set_target_properties(not_a_component PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR})
# A component whose RUNPATH finds a library relative to itself, as an installed driver's does:
# origin/needs_neighbour.so and origin/neighbour/libdiddy_test_neighbour.so.
add_library(diddy_test_neighbour SHARED components/origin_neighbour.cpp)
set_target_properties(diddy_test_neighbour PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR}/origin/neighbour)
diddy_add_component(needs_neighbour SOURCES components/needs_neighbour.cpp LIBRARIES diddy_test_neighbour
  OUTPUT_DIRECTORY ${TEST_COMPONENT_DIR}/origin)
# Only the $ORIGIN entry (not the build tree's absolute one CMake would add): as installed.
set_target_properties(needs_neighbour PROPERTIES BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "\$ORIGIN/neighbour")
set(test_components echo_v1 echo_v2 echo_pinned slow throws_in_start wrong_abi not_a_component crasher
  sequence_counter burst_sender needs_neighbour)

add_subdirectory(unit)
# The end-to-end tests and their tools run real processes in network namespaces of their own:
# the cross-build for the Pi leaves them out (-DDIDDY_BUILD_E2E_TESTS=OFF), qemu-user runs
# only the unit tests (docs/cross-build.md).
if(DIDDY_BUILD_E2E_TESTS)
  add_subdirectory(tools)
  add_subdirectory(e2e)
endif()

# The documents point only at what the repository holds (no shared/, no missing files).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME "docs: every path and link of the documents leads into the repository"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.py)
add_test(NAME "docs: the front door is short and indexed"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.py --front-door)
add_test(NAME "docs: every config key is listed once in its table"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_config_tables.py)

# A program's --help shows every option's default (only the help is run, not the benchmark).
if(DIDDY_BUILD_BENCHMARKS)
  add_test(NAME "cli: diddy-nav-bench --help shows every option's default"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/help_shows_defaults.py
            $<TARGET_FILE:diddy-nav-bench> "--runs INT:INT in [1 - 100000]=100")
endif()
