#pragma once
// The libraries a component finds relative to itself. A component's RUNPATH may name folders
// relative to where it lies ($ORIGIN): an installed driver's is $ORIGIN/../../.., the prefix's
// lib/ wherever the prefix was installed, moved or copied to (cmake/DiddyComponent.cmake). But
// the host opens a private copy of each library (component_library.hpp), and the dynamic loader
// would expand $ORIGIN to the copy's folder. So the host first opens what the original's $ORIGIN
// entries find, from there; the loader then takes them for the copy's needs by their soname, as
// it takes any library already loaded.

#include <filesystem>
#include <vector>

namespace diddy::host {

// The files the dynamic loader would open for `library`'s DT_NEEDED entries from the $ORIGIN
// entries of its DT_RUNPATH (DT_RPATH without one), $ORIGIN being `library`'s folder. A need an
// earlier absolute entry meets, or none meets, is left to the loader. Nothing for a file that is
// not an ELF shared library of this host's class (dlopen then says what is wrong with it).
std::vector<std::filesystem::path> origin_dependencies(const std::filesystem::path& library);

// Opens `library`'s origin_dependencies (but those already loaded) for as long as it lives:
// made just before the copy of `library` is opened, which then holds them itself. Throws
// LoadError naming the library, the dependency and dlopen's reason when one cannot be opened.
class OriginDependencies {
public:
    explicit OriginDependencies(const std::filesystem::path& library);
    ~OriginDependencies();
    OriginDependencies(const OriginDependencies&) = delete;
    OriginDependencies& operator=(const OriginDependencies&) = delete;

private:
    void close_all();

    std::vector<void*> handles_;
};

}  // namespace diddy::host
