# Unit tests of diddy-dbwriter's logic (apps/diddy-dbwriter), on temporary files, no bus.
include(Catch)
add_executable(dbwriter_tests
  test_loss_tracker.cpp
  test_whiteboard_writer.cpp
  test_commit_loop.cpp
  test_task_events.cpp
  test_task_reader.cpp
  test_writer_lock.cpp)
target_link_libraries(dbwriter_tests PRIVATE diddy_dbwriter_logic catch_main)
target_include_directories(dbwriter_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # temporary_directory.hpp
catch_discover_tests(dbwriter_tests TEST_PREFIX "dbwriter: ")

# Tools for the end-to-end tests (tests/e2e/dbwriter_*.sh), in build/bin.
if(DIDDY_BUILD_E2E_TESTS)
  add_executable(measurement-feeder measurement_feeder.cpp)
  target_link_libraries(measurement-feeder PRIVATE diddy::host_core CLI11::CLI11)
  add_executable(db-commit-listener db_commit_listener.cpp)
  target_link_libraries(db-commit-listener PRIVATE diddy::host_core CLI11::CLI11)
endif()
