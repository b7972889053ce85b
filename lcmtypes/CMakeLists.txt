# Every type is written once, in lcmtypes/*.lcm (package diddy, one struct per file named
# after it), and generated at build time for C++ (components and tools), Java (the jar
# lcm-spy decodes with) and Python (scripts and tests).
file(GLOB lcm_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(out ${CMAKE_BINARY_DIR}/lcmtypes)

set(cpp_headers "")
set(java_sources "")
set(python_modules "")
foreach(file ${lcm_files})
  get_filename_component(type ${file} NAME_WE)
  list(APPEND cpp_headers ${out}/cpp/diddy/${type}.hpp)
  list(APPEND java_sources ${out}/java/diddy/${type}.java)
  list(APPEND python_modules ${out}/python/diddy/${type}.py)
endforeach()

add_custom_command(OUTPUT ${cpp_headers}
  COMMAND ${LCM_GEN} -x --cpp-hpath ${out}/cpp ${lcm_files}
  DEPENDS ${lcm_files} COMMENT "lcm-gen: C++ types")
add_custom_command(OUTPUT ${python_modules}
  COMMAND ${LCM_GEN} -p --ppath ${out}/python ${lcm_files}
  DEPENDS ${lcm_files} COMMENT "lcm-gen: Python types")
set(jar "")
if(DIDDY_WITH_SPY)  # cmake/LcmSpySupport.cmake: javac and lcm.jar are there
  set(jar ${out}/diddy_lcmtypes.jar)
  add_custom_command(OUTPUT ${jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${out}/java ${out}/classes
    COMMAND ${LCM_GEN} -j --jpath ${out}/java ${lcm_files}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -source 8 -target 8 -cp ${LCM_JAR} -d ${out}/classes ${java_sources}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${jar} -C ${out}/classes .
    DEPENDS ${lcm_files} COMMENT "lcm-gen + javac: diddy_lcmtypes.jar for lcm-spy")
  install(FILES ${jar} DESTINATION ${DIDDY_INSTALL_JAVA_DIR})
endif()

# diddy/wire_check.hpp: diddy::wire::well_formed<T>() refuses the bytes that would make LCM's
# generated decode throw or allocate without bound, before it runs (see wire_check_gen.py).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(wire_check_header ${out}/cpp/diddy/wire_check.hpp)
add_custom_command(OUTPUT ${wire_check_header}
  COMMAND Python3::Interpreter -B ${CMAKE_CURRENT_SOURCE_DIR}/wire_check_gen.py
    --template ${CMAKE_CURRENT_SOURCE_DIR}/wire_check.hpp.in --output ${wire_check_header} ${lcm_files}
  DEPENDS ${lcm_files} ${CMAKE_CURRENT_SOURCE_DIR}/wire_check_gen.py ${CMAKE_CURRENT_SOURCE_DIR}/lcm_grammar.py
    ${CMAKE_CURRENT_SOURCE_DIR}/wire_check.hpp.in
  COMMENT "wire_check_gen: diddy/wire_check.hpp")

add_custom_target(diddy_lcmtypes_generated ALL
  DEPENDS ${cpp_headers} ${python_modules} ${jar} ${wire_check_header})

add_library(diddy_lcmtypes_cpp INTERFACE)
add_dependencies(diddy_lcmtypes_cpp diddy_lcmtypes_generated)
# The generated headers, #include <diddy/TYPE.hpp>: installed into include/diddy/ beside the
# SDK's own (cmake/DiddyPackage.cmake installs the file set and exports the target).
target_sources(diddy_lcmtypes_cpp INTERFACE
  FILE_SET HEADERS BASE_DIRS ${out}/cpp FILES ${cpp_headers} ${wire_check_header})
target_link_libraries(diddy_lcmtypes_cpp INTERFACE lcm::headers)
# LCM 1.3.1's lcm_coretypes.h decodes a double by writing it through an int64_t pointer.
# Under strict aliasing g++ -O2 may then read the double's old value: decoded fields come
# out as 0 (seen in diddy-trace). Everything that includes the generated types opts out.
target_compile_options(diddy_lcmtypes_cpp INTERFACE -fno-strict-aliasing)
set_target_properties(diddy_lcmtypes_cpp PROPERTIES EXPORT_NAME lcmtypes)
add_library(diddy::lcmtypes ALIAS diddy_lcmtypes_cpp)

# For Python scripts: PYTHONPATH=PREFIX/share/diddy/python (they need PyPI's lcm package).
install(DIRECTORY ${out}/python/ DESTINATION share/diddy/python
  FILES_MATCHING PATTERN "*.py" PATTERN __pycache__ EXCLUDE)

list(LENGTH lcm_files DIDDY_LCM_TYPE_COUNT)
set(DIDDY_LCM_TYPE_COUNT ${DIDDY_LCM_TYPE_COUNT} PARENT_SCOPE)
set(DIDDY_LCMTYPES_JAR ${jar} PARENT_SCOPE)
set(DIDDY_LCMTYPES_PYTHON ${out}/python PARENT_SCOPE)
