# Compiles through ccache (Debian's ccache; scripts/bootstrap.sh installs it) when it is there
# and DIDDY_CCACHE is on. The cache lives outside the build folder (ccache's own default,
# ~/.cache/ccache, or CCACHE_DIR), so a build folder made anew, or a fresh clone elsewhere on
# the same machine, compiles only what changed since the cache last saw it (docs/ci.md):
#   base_dir  = the source tree: paths under it are hashed relative to the build folder, so a
#               clone in another folder finds the same entries;
#   hash_dir  = false: the working directory is left out of the hash, though -g names it
#               (a cached object's debug info names the folder it was first compiled in).
# Another launcher given on the command line (-DCMAKE_CXX_COMPILER_LAUNCHER=...) wins.
option(DIDDY_CCACHE "Compile through ccache when it is installed" ON)
find_program(DIDDY_CCACHE_PROGRAM ccache DOC "ccache (Debian: ccache)")
if(DIDDY_CCACHE AND DIDDY_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(diddy_compiler_launcher env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=true
    ${DIDDY_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${diddy_compiler_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${diddy_compiler_launcher})
  message(STATUS "Compiling through ${DIDDY_CCACHE_PROGRAM} (-DDIDDY_CCACHE=OFF does without)")
endif()
