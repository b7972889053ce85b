# diddy::wire (lcmtypes/wire_check_gen.py): every encoding that would make LCM's generated
# decode throw or allocate without bound is refused before decode runs, for every type.
include(Catch)
add_executable(wire_tests
  allocation_counter.cpp
  test_valid_messages.cpp
  test_truncated_and_trailing.cpp
  test_lying_strings.cpp
  test_lying_counts.cpp
  test_fuzzer_killers.cpp
  test_random_mutations.cpp
  test_bus_fuzzer_packets.cpp
  test_with_encoded.cpp)
# tests/support: the types' fields written out by hand, and samples built from them;
# tests/tools: bus-fuzzer's packet makers (header-only), checked here without a bus.
target_include_directories(wire_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/tools)
target_link_libraries(wire_tests PRIVATE diddy::lcmtypes diddy::sdk catch_main)
target_compile_definitions(wire_tests PRIVATE LCMTYPES_DIR="${PROJECT_SOURCE_DIR}/lcmtypes")
catch_discover_tests(wire_tests TEST_PREFIX "wire: ")

# The generator itself: what it refuses (with file and line) and the sizes it computes.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME "wire: wire_check_gen.py" COMMAND Python3::Interpreter -B ${CMAKE_CURRENT_SOURCE_DIR}/test_wire_check_gen.py
  ${PROJECT_SOURCE_DIR}/lcmtypes)
