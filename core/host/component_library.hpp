#pragma once
// One loaded component library: a private copy of the .so, opened with dlopen.
//
// Loading from a private copy means a rebuild in place is picked up by the next reload
// (the build may overwrite the original while the old code still runs), and that every
// load gets a file name of its own, so dlopen never hands back a library it still holds.

#include "diddy/component_abi.h"

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace diddy::host {

class LoadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ComponentLibrary {
public:
    // Copies `path` into `private_directory`, opens the copy with RTLD_NOW | RTLD_LOCAL and
    // checks that it is a diddy component of this host's ABI. Throws LoadError saying why not.
    static std::unique_ptr<ComponentLibrary> open(const std::filesystem::path& path,
                                                  const std::filesystem::path& private_directory);

    ~ComponentLibrary();
    ComponentLibrary(const ComponentLibrary&) = delete;
    ComponentLibrary& operator=(const ComponentLibrary&) = delete;

    const diddy_component_descriptor& descriptor() const { return *descriptor_; }
    const std::filesystem::path& path() const { return path_; }

    struct Unload {
        bool unmapped;        // the code has really left the process
        std::string message;  // why not, and what to do, when it has not
    };
    // dlclose, then checks that the library is gone. Every object made from its code
    // must have been destroyed first. Called once; the destructor calls it otherwise.
    Unload close();

private:
    ComponentLibrary(std::filesystem::path path, std::filesystem::path copy, void* handle,
                     const diddy_component_descriptor* descriptor);

    std::filesystem::path path_;
    std::filesystem::path copy_;
    void* handle_;
    const diddy_component_descriptor* descriptor_;
};

}  // namespace diddy::host
