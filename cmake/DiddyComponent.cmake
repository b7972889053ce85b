# diddy_add_component(NAME SOURCES file... [LIBRARIES lib...] [HARDWARE] [OUTPUT_DIRECTORY dir])
#
# Builds a component library NAME.so into build/components/ (build/components/hw/ for a
# HARDWARE driver). -fno-gnu-unique is what lets the host really unload it: without it,
# LCM's generated types make g++ emit STB_GNU_UNIQUE symbols that pin the library in
# memory for good, and a reload would keep running the old code.
function(diddy_add_component name)
  cmake_parse_arguments(ARG "HARDWARE;ALLOW_GNU_UNIQUE" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/components)
    if(ARG_HARDWARE)
      set(ARG_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/components/hw)
    endif()
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE diddy::sdk ${ARG_LIBRARIES})
  if(NOT ARG_ALLOW_GNU_UNIQUE)  # only the test that shows what goes wrong without it
    target_compile_options(${name} PRIVATE -fno-gnu-unique)
  endif()
  # -z defs: a missing symbol fails the build, not the host's dlopen.
  target_link_options(${name} PRIVATE -Wl,-z,defs)
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()
