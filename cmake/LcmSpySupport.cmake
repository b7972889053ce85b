# lcm-spy support is optional. The type jar lcm-spy decodes with (lcmtypes/) and diddy-spy
# (apps/) need javac and Debian's lcm.jar and jchart2d.jar; nothing else does, so a machine
# without them still builds and tests everything else. Sets DIDDY_WITH_SPY.
#
# In CI (the environment variable CI set, as CI services do) a missing piece is a configure
# error instead: CI must build and test all of it, never skip the spy silently.
#
# Off when cross-compiling (cmake/toolchain-arm64.cmake): the jar and diddy-spy run on a PC
# with Java, not on the robot, and the native build makes them; the sysroot has no lcm.jar.
if(CMAKE_CROSSCOMPILING)
  set(DIDDY_WITH_SPY OFF)
  message(STATUS "lcm-spy support is off: cross-compiling (the native build makes the type jar and diddy-spy)")
  return()
endif()

find_package(Java COMPONENTS Development)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java)
find_file(JCHART2D_JAR jchart2d.jar PATHS /usr/share/java)

block(PROPAGATE DIDDY_WITH_SPY)  # its helper variables stay in here
  set(missing "")
  if(NOT Java_Development_FOUND)
    list(APPEND missing "javac (Debian: default-jdk-headless)")
  endif()
  if(NOT LCM_JAR)
    list(APPEND missing "lcm.jar (Debian: liblcm-java)")
  endif()
  if(NOT JCHART2D_JAR)
    list(APPEND missing "jchart2d.jar (Debian: libjchart2d-java)")
  endif()

  if(missing STREQUAL "")
    set(DIDDY_WITH_SPY ON)
  else()
    set(DIDDY_WITH_SPY OFF)
    list(JOIN missing ", " missing_text)
    set(install_them "apt-get install default-jdk-headless liblcm-java libjchart2d-java "
      "(scripts/bootstrap.sh installs them), then configure again.")
    if(NOT "$ENV{CI}" STREQUAL "")
      message(FATAL_ERROR "lcm-spy support is missing ${missing_text}. In CI (the environment "
        "variable CI is set) the lcm-spy type jar, diddy-spy and their test must be built, not skipped: "
        ${install_them})
    endif()
    message(WARNING "lcm-spy support is off: missing ${missing_text}. The lcm-spy type jar "
      "(diddy_lcmtypes.jar), diddy-spy and the lcm_spy test are left out; everything else builds. "
      "To build them: " ${install_them})
  endif()
endblock()
