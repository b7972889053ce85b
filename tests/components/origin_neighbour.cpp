// A shared library a test component finds beside itself through RUNPATH $ORIGIN/neighbour,
// as an installed driver finds the prefix's libdiddy_hw_fakes.so (core/host/origin_dependencies.hpp).
extern "C" __attribute__((visibility("default"))) const char* diddy_test_neighbour_greeting() {
    return "hello from beside the original";
}
