#include "bus_probe.hpp"
#include "component_library.hpp"
#include "origin_dependencies.hpp"

#include <catch2/catch.hpp>

#include <dlfcn.h>

#include <fstream>

using diddy::host::ComponentLibrary;
using diddy::host::LoadError;
using diddy::test::ScratchDirectory;
using diddy::test::test_component;

TEST_CASE("a good component opens from a private copy and leaves memory when closed") {
    ScratchDirectory scratch;
    auto library = ComponentLibrary::open(test_component("echo_v1"), scratch.path());
    CHECK(std::string(library->descriptor().name) == "echo");
    CHECK(std::string(library->descriptor().version) == "1.1");
    CHECK(library->descriptor().abi_version == DIDDY_COMPONENT_ABI_VERSION);
    // The host runs a copy, never the file the build overwrites.
    CHECK(dlopen(test_component("echo_v1").c_str(), RTLD_NOW | RTLD_NOLOAD) == nullptr);
    CHECK(std::distance(std::filesystem::directory_iterator(scratch.path()), {}) == 1);

    const auto unload = library->close();
    CHECK(unload.unmapped);
    CHECK(unload.message.empty());
    CHECK(std::filesystem::is_empty(scratch.path()));  // the private copy is gone too
}

TEST_CASE("a component finds the libraries its RUNPATH names relative to itself, from its private copy too") {
    // As an installed driver finds the prefix's libdiddy_hw_fakes.so through $ORIGIN/../../..,
    // wherever the prefix lies, while the host opens a copy in its private directory.
    ScratchDirectory scratch;
    const std::filesystem::path component = std::filesystem::path(TEST_COMPONENT_DIR) / "origin" / "needs_neighbour.so";
    const std::filesystem::path neighbour = component.parent_path() / "neighbour" / "libdiddy_test_neighbour.so";
    auto library = ComponentLibrary::open(component, scratch.path());
    CHECK(std::string(library->descriptor().name) == "needs_neighbour");
    CHECK(library->close().unmapped);
    CHECK(dlopen(neighbour.c_str(), RTLD_NOW | RTLD_NOLOAD) == nullptr);  // it left with the component
}

TEST_CASE("origin_dependencies are the needs that the RUNPATH's $ORIGIN entries find") {
    const std::filesystem::path component = std::filesystem::path(TEST_COMPONENT_DIR) / "origin" / "needs_neighbour.so";
    CHECK(diddy::host::origin_dependencies(component) ==
          std::vector<std::filesystem::path>{component.parent_path() / "neighbour" / "libdiddy_test_neighbour.so"});
    CHECK(diddy::host::origin_dependencies(test_component("echo_v1")).empty());  // no $ORIGIN in its RUNPATH
    CHECK(diddy::host::origin_dependencies(test_component("absent")).empty());   // open() says what is wrong
    CHECK(diddy::host::origin_dependencies(__FILE__).empty());                   // not ELF
}

TEST_CASE("a library built without -fno-gnu-unique cannot leave memory and and close() says so") {
    ScratchDirectory scratch;
    auto library = ComponentLibrary::open(test_component("echo_pinned"), scratch.path());
    const auto unload = library->close();
    CHECK_FALSE(unload.unmapped);
    CHECK_THAT(unload.message, Catch::Contains("still mapped") && Catch::Contains("-fno-gnu-unique"));
}

TEST_CASE("bad libraries are refused with a message naming the file and the fix") {
    ScratchDirectory scratch;
    const auto private_directory = scratch.path() / "private";
    auto refusal = [&](const std::filesystem::path& path) {
        try {
            ComponentLibrary::open(path, private_directory);
        } catch (const LoadError& error) {
            return std::string(error.what());
        }
        return std::string("(opened)");
    };
    SECTION("a path that does not exist") {
        CHECK_THAT(refusal("/no/such/component.so"), Catch::Contains("/no/such/component.so: no such file"));
    }
    SECTION("a file that is not a shared library") {
        std::ofstream(scratch.path() / "notes.so") << "just text\n";
        CHECK_THAT(refusal(scratch.path() / "notes.so"), Catch::Contains("not a shared library"));
    }
    SECTION("a directory") {
        CHECK_THAT(refusal(scratch.path()), Catch::Contains("not a regular file"));
    }
    SECTION("a shared library that is no diddy component") {
        CHECK_THAT(refusal(LIBM_PATH), Catch::Contains("not a diddy component (no symbol diddy_component_entry)"));
        CHECK_THAT(refusal(test_component("not_a_component")), Catch::Contains("not a diddy component"));
    }
    SECTION("a component built for another ABI version") {
        CHECK_THAT(refusal(test_component("wrong_abi")),
                   Catch::Contains("built for diddy component ABI " + std::to_string(DIDDY_COMPONENT_ABI_VERSION + 98) +
                                   ", this host speaks ABI " + std::to_string(DIDDY_COMPONENT_ABI_VERSION)));
    }
    // Whatever was refused, nothing is left in the private directory.
    CHECK((!std::filesystem::exists(private_directory) || std::filesystem::is_empty(private_directory)));
}
