# The installed SDK as a CMake package: a component outside this tree builds with
#
#     find_package(diddy REQUIRED)          # CMAKE_PREFIX_PATH=PREFIX
#     diddy_add_component(NAME SOURCES ...)
#
# diddy::sdk and diddy::lcmtypes are exported with their headers (install(EXPORT)), so the
# package holds paths relative to its prefix only and can move with it.
block()  # its helper variables stay in here
  include(CMakePackageConfigHelpers)

  set(package_dir lib/cmake/diddy)

  install(TARGETS diddy_sdk diddy_lcmtypes_cpp EXPORT diddyTargets FILE_SET HEADERS DESTINATION include)
  install(EXPORT diddyTargets NAMESPACE diddy:: DESTINATION ${package_dir})

  configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/diddyConfig.cmake.in
    ${CMAKE_BINARY_DIR}/package/diddyConfig.cmake INSTALL_DESTINATION ${package_dir})
  # 0.x: a minor release may change the component ABI (DIDDY_COMPONENT_ABI_VERSION).
  write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/diddyConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)

  # The same files this tree builds its own components with.
  install(FILES
    ${CMAKE_BINARY_DIR}/package/diddyConfig.cmake
    ${CMAKE_BINARY_DIR}/package/diddyConfigVersion.cmake
    ${CMAKE_CURRENT_LIST_DIR}/DiddyComponent.cmake
    ${CMAKE_CURRENT_LIST_DIR}/LcmHeaders.cmake
    DESTINATION ${package_dir})
endblock()
