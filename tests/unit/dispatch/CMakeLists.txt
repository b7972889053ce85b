# Unit tests of the dispatcher's logic (components/dispatcher): assignment, the write-ahead of
# every step, failures, cancels, a restart from what the whiteboard stored, and charging.
include(Catch)
add_executable(dispatch_tests test_dispatcher.cpp test_charging.cpp)
target_link_libraries(dispatch_tests PRIVATE dispatcher_logic catch_main)
catch_discover_tests(dispatch_tests TEST_PREFIX "dispatch: ")
