# The benchmark's components, built beside the others' but into build/bench/components/,
# so that `diddy-host --load build/components/*.so` never picks them up.
set(BENCH_COMPONENT_DIR ${CMAKE_BINARY_DIR}/bench/components)
foreach(component bench_sender bench_receiver)
  diddy_add_component(${component} SOURCES ${component}/${component}.cpp OUTPUT_DIRECTORY ${BENCH_COMPONENT_DIR})
  target_include_directories(${component} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
endforeach()
# The isolation scenario's crasher: the tests' own (tests/components/crash_component.cpp), built
# here as well, as bench/components/crasher.so, since run.sh builds without the tests.
diddy_add_component(bench_crasher SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/components/crash_component.cpp
  OUTPUT_DIRECTORY ${BENCH_COMPONENT_DIR})
set_target_properties(bench_crasher PROPERTIES OUTPUT_NAME crasher)
