# How diddy builds code that a host loads with dlopen and must be able to unload again.
# One definition for both kinds of component: this tree's own (CMakeLists.txt includes this
# file) and those built against the installed SDK (installed beside diddyConfig.cmake, which
# includes it). Either way a component links diddy::sdk: the target in this tree, the
# imported one from the installed package.
#
#   diddy_make_unloadable(TARGET)
#     -fno-gnu-unique, position-independent code, hidden symbols: without -fno-gnu-unique,
#     LCM's generated types make g++ emit STB_GNU_UNIQUE symbols that pin a library in memory
#     for good, and a reload would keep running the old code.
#
#   diddy_add_logic_library(NAME SOURCES file... [LIBRARIES lib...] [INCLUDE_DIRECTORY dir])
#     A static library of a component's logic, free of the bus so that unit tests link it
#     directly, and built to be linked into the component's .so (diddy_make_unloadable).
#     Its users include its headers from INCLUDE_DIRECTORY (default: its own folder).
#
#   diddy_add_component(NAME SOURCES file... [LIBRARIES lib...] [HARDWARE] [OUTPUT_DIRECTORY dir])
#     A component library NAME.so in the build's components/ (components/hw/ for a HARDWARE
#     driver), linked with -z defs so that a missing symbol fails the build, not the host's dlopen.
#     `cmake --install` puts it in PREFIX/lib/diddy/components/ (hw/), where an installed
#     diddy-host looks by default (core/host/component_directories.cpp), with a RUNPATH relative
#     to itself ($ORIGIN): the prefix can move. A component given an OUTPUT_DIRECTORY (a test's,
#     a benchmark's) is not installed.

function(diddy_make_unloadable target)
  target_compile_options(${target} PRIVATE -fno-gnu-unique)
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()

function(diddy_add_logic_library name)
  cmake_parse_arguments(ARG "" "INCLUDE_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_INCLUDE_DIRECTORY)
    set(ARG_INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${ARG_INCLUDE_DIRECTORY})
  target_link_libraries(${name} PUBLIC ${ARG_LIBRARIES})
  diddy_make_unloadable(${name})
endfunction()

function(diddy_add_component name)
  cmake_parse_arguments(ARG "HARDWARE;ALLOW_GNU_UNIQUE" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE diddy::sdk ${ARG_LIBRARIES})
  if(ARG_ALLOW_GNU_UNIQUE)  # only the test that shows what goes wrong without -fno-gnu-unique
    set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  else()
    diddy_make_unloadable(${name})
  endif()
  target_link_options(${name} PRIVATE -Wl,-z,defs)
  set(subdirectory "")
  if(ARG_HARDWARE)
    set(subdirectory /hw)
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/components${subdirectory})
    install(TARGETS ${name} LIBRARY DESTINATION lib/diddy/components${subdirectory})
    # The prefix's lib/ (a driver's libdiddy_hw_fakes.so) relative to where the component is
    # installed, so that the prefix works wherever it is moved or copied to. The host opens a
    # private copy of the .so from elsewhere; it finds what $ORIGIN names from the original
    # (core/host/origin_dependencies.hpp).
    file(RELATIVE_PATH lib_from_component /lib/diddy/components${subdirectory} /lib)
    string(REGEX REPLACE "/$" "" lib_from_component ${lib_from_component})
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "\$ORIGIN/${lib_from_component}")
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
endfunction()
