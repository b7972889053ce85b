#include "component_library.hpp"

#include "origin_dependencies.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstring>
#include <fstream>
#include <unistd.h>
#include <system_error>

namespace diddy::host {
namespace fs = std::filesystem;

namespace {

std::string cannot_load(const fs::path& path, const std::string& why) {
    return "cannot load " + path.string() + ": " + why;
}

bool starts_like_elf(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    char magic[4] = {};
    file.read(magic, sizeof magic);
    return file.gcount() == 4 && std::memcmp(magic, "\x7f" "ELF", 4) == 0;
}

void check_is_loadable_file(const fs::path& path) {
    std::error_code error;
    const auto status = fs::status(path, error);
    if (!fs::exists(status)) {
        throw LoadError(cannot_load(path, "no such file; check the path (components are built into build/components/)"));
    }
    if (!fs::is_regular_file(status)) {
        throw LoadError(cannot_load(path, "not a regular file; give the path of a component's .so"));
    }
    if (!starts_like_elf(path)) {
        throw LoadError(cannot_load(path, "not a shared library (no ELF header); give the path of a component's .so"));
    }
}

fs::path private_copy_of(const fs::path& path, const fs::path& private_directory) {
    static std::atomic<unsigned> loads{0};
    fs::create_directories(private_directory);
    // The pid too: the child hosts of isolated instances copy into the host's directory, and
    // overwriting a copy another process has mapped would change its code under it.
    const fs::path copy = private_directory / (path.stem().string() + "." + std::to_string(getpid()) + "." +
                                               std::to_string(++loads) + ".so");
    std::error_code error;
    fs::copy_file(path, copy, fs::copy_options::overwrite_existing, error);
    if (error) {
        throw LoadError(cannot_load(path, "cannot copy it to " + copy.string() + ": " + error.message()));
    }
    return copy;
}

bool mapped_in_this_process(const fs::path& file) {
    std::ifstream maps("/proc/self/maps");
    std::string line;
    const std::string name = file.string();
    while (std::getline(maps, line)) {
        if (line.size() >= name.size() && line.compare(line.size() - name.size(), name.size(), name) == 0) {
            return true;
        }
    }
    return false;
}

}  // namespace

std::unique_ptr<ComponentLibrary> ComponentLibrary::open(const fs::path& path, const fs::path& private_directory) {
    check_is_loadable_file(path);
    const OriginDependencies dependencies(path);  // found from the original: the copy's $ORIGIN is elsewhere
    const fs::path copy = private_copy_of(path, private_directory);
    auto discard_copy = [&] { std::error_code ignored; fs::remove(copy, ignored); };

    void* handle = dlopen(copy.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* why = dlerror();
        discard_copy();
        throw LoadError(cannot_load(path, std::string("dlopen failed: ") + (why ? why : "unknown error")));
    }
    auto fail = [&](const std::string& why) {
        dlclose(handle);
        discard_copy();
        throw LoadError(cannot_load(path, why));
    };

    dlerror();
    void* symbol = dlsym(handle, DIDDY_COMPONENT_ENTRY_SYMBOL);
    if (symbol == nullptr) {
        fail("not a diddy component (no symbol " DIDDY_COMPONENT_ENTRY_SYMBOL "); a component registers itself with "
             "DIDDY_REGISTER_COMPONENT");
    }
    auto entry = reinterpret_cast<diddy_component_entry_function>(symbol);
    const diddy_component_descriptor* descriptor = entry();
    if (descriptor == nullptr) {
        fail(DIDDY_COMPONENT_ENTRY_SYMBOL " returned no descriptor");
    }
    // The ABI version is the only field that may be read before it is checked.
    if (descriptor->abi_version != DIDDY_COMPONENT_ABI_VERSION) {
        fail("built for diddy component ABI " + std::to_string(descriptor->abi_version) + ", this host speaks ABI " +
             std::to_string(DIDDY_COMPONENT_ABI_VERSION) + "; rebuild the component against this diddy");
    }
    if (descriptor->name == nullptr || descriptor->name[0] == '\0' || descriptor->create == nullptr ||
        descriptor->destroy == nullptr) {
        fail("its descriptor lacks a name, create or destroy; register it with DIDDY_REGISTER_COMPONENT");
    }
    return std::unique_ptr<ComponentLibrary>(new ComponentLibrary(path, copy, handle, descriptor));
}

ComponentLibrary::ComponentLibrary(fs::path path, fs::path copy, void* handle,
                                   const diddy_component_descriptor* descriptor)
    : path_(std::move(path)), copy_(std::move(copy)), handle_(handle), descriptor_(descriptor) {}

ComponentLibrary::~ComponentLibrary() {
    if (handle_ != nullptr) {
        close();
    }
}

ComponentLibrary::Unload ComponentLibrary::close() {
    if (handle_ == nullptr) {
        return {true, {}};
    }
    dlclose(handle_);
    handle_ = nullptr;
    descriptor_ = nullptr;

    Unload result{true, {}};
    if (void* still_there = dlopen(copy_.c_str(), RTLD_NOW | RTLD_NOLOAD)) {
        dlclose(still_there);  // drop the reference RTLD_NOLOAD just took
        result = {false, "the old code of " + path_.string() +
                             " is still mapped after dlclose (STB_GNU_UNIQUE symbols pin it, see `readelf -Ws " +
                             path_.filename().string() + " | grep UNIQUE`); build it with -fno-gnu-unique"};
    } else if (mapped_in_this_process(copy_)) {
        result = {false, "the old code of " + path_.string() + " is still mapped after dlclose (see /proc/" +
                             "self/maps); something still holds the library"};
    }
    std::error_code ignored;
    fs::remove(copy_, ignored);
    return result;
}

}  // namespace diddy::host
