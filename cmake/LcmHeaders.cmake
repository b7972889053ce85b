# lcm::headers: LCM's headers and nothing to link. The generated C++ types include
# lcm/lcm_coretypes.h, whose encode and decode are inline, so a component needs these
# headers but not liblcm (its host does the talking). Shared by the build (CMakeLists.txt)
# and the installed package (diddyConfig.cmake), so that both name the target alike.
# Without the headers there is no target, and LCM_HEADERS_MISSING says what to install.
find_path(LCM_INCLUDE_DIR lcm/lcm_coretypes.h DOC "LCM's headers (Debian: liblcm-dev)")
if(LCM_INCLUDE_DIR AND NOT TARGET lcm::headers)
  add_library(lcm::headers INTERFACE IMPORTED)
  set_target_properties(lcm::headers PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${LCM_INCLUDE_DIR})
endif()
set(LCM_HEADERS_MISSING "LCM's headers (lcm/lcm_coretypes.h) are not installed: install Debian's liblcm-dev")
