// The main() of every unit test program, linked from the catch_main library (CMakeLists.txt).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
