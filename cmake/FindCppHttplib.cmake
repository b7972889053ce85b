# cpp-httplib as Debian ships it (libcpp-httplib-dev): the header declares, libcpp-httplib.so
# defines. Debian builds the library with OpenSSL, zlib and Brotli support, and the header's
# classes depend on those macros: whoever includes it must define them the same way (the
# package's cpp-httplib.pc says so; this finds the same without pkg-config, also in the arm64
# sysroot). Defines CppHttplib::CppHttplib.
find_path(CppHttplib_INCLUDE_DIR httplib.h)
find_library(CppHttplib_LIBRARY cpp-httplib)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CppHttplib
  REQUIRED_VARS CppHttplib_LIBRARY CppHttplib_INCLUDE_DIR
  REASON_FAILURE_MESSAGE "install Debian's libcpp-httplib-dev (scripts/bootstrap.sh does)")
if(CppHttplib_FOUND AND NOT TARGET CppHttplib::CppHttplib)
  add_library(CppHttplib::CppHttplib UNKNOWN IMPORTED)
  set_target_properties(CppHttplib::CppHttplib PROPERTIES
    IMPORTED_LOCATION ${CppHttplib_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${CppHttplib_INCLUDE_DIR}
    INTERFACE_COMPILE_DEFINITIONS "CPPHTTPLIB_OPENSSL_SUPPORT;CPPHTTPLIB_ZLIB_SUPPORT;CPPHTTPLIB_BROTLI_SUPPORT")
endif()
mark_as_advanced(CppHttplib_INCLUDE_DIR CppHttplib_LIBRARY)
