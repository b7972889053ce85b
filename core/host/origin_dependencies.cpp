#include "origin_dependencies.hpp"

#include "component_library.hpp"

#include <dlfcn.h>
#include <elf.h>
#include <link.h>

#include <cstring>
#include <fstream>
#include <optional>
#include <string>

namespace diddy::host {
namespace fs = std::filesystem;

namespace {

// Reads structures of this host's ELF class out of a file, at file offsets.
class ElfFile {
public:
    explicit ElfFile(const fs::path& path) : in_(path, std::ios::binary) {}

    template <typename T>
    std::optional<T> read(uint64_t offset) {
        T value;
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(offset));
        if (!in_.read(reinterpret_cast<char*>(&value), sizeof value)) return std::nullopt;
        return value;
    }

    // The NUL-terminated string at `offset` (at most 4096 characters: a path).
    std::optional<std::string> string(uint64_t offset) {
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(offset));
        std::string text;
        for (char c; text.size() <= 4096 && in_.get(c);) {
            if (c == '\0') return text;
            text += c;
        }
        return std::nullopt;
    }

private:
    std::ifstream in_;
};

struct DynamicEntries {
    std::vector<std::string> needed;
    std::string search_path;  // DT_RUNPATH, else DT_RPATH
};

bool of_this_host(const ElfW(Ehdr)& header) {
    const unsigned char native_class = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
    const unsigned char native_data = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;
    return std::memcmp(header.e_ident, ELFMAG, SELFMAG) == 0 && header.e_ident[EI_CLASS] == native_class &&
           header.e_ident[EI_DATA] == native_data && header.e_phentsize == sizeof(ElfW(Phdr));
}

std::optional<DynamicEntries> dynamic_entries(const fs::path& library) {
    ElfFile file(library);
    const auto header = file.read<ElfW(Ehdr)>(0);
    if (!header || !of_this_host(*header)) return std::nullopt;
    std::vector<ElfW(Phdr)> segments;
    for (unsigned i = 0; i < header->e_phnum; ++i) {
        const auto segment = file.read<ElfW(Phdr)>(header->e_phoff + uint64_t{i} * sizeof(ElfW(Phdr)));
        if (!segment) return std::nullopt;
        segments.push_back(*segment);
    }
    // The string table is named by its address once loaded: its offset in the file is found
    // through the loadable segment that holds it.
    auto file_offset = [&](uint64_t address) -> std::optional<uint64_t> {
        for (const auto& segment : segments) {
            if (segment.p_type == PT_LOAD && address >= segment.p_vaddr && address < segment.p_vaddr + segment.p_filesz) {
                return address - segment.p_vaddr + segment.p_offset;
            }
        }
        return std::nullopt;
    };
    std::vector<uint64_t> needed;
    std::optional<uint64_t> runpath, rpath, strings_address;
    for (const auto& segment : segments) {
        if (segment.p_type != PT_DYNAMIC) continue;
        for (uint64_t at = segment.p_offset; at + sizeof(ElfW(Dyn)) <= segment.p_offset + segment.p_filesz;
             at += sizeof(ElfW(Dyn))) {
            const auto entry = file.read<ElfW(Dyn)>(at);
            if (!entry || entry->d_tag == DT_NULL) break;
            if (entry->d_tag == DT_NEEDED) needed.push_back(entry->d_un.d_val);
            if (entry->d_tag == DT_RUNPATH) runpath = entry->d_un.d_val;
            if (entry->d_tag == DT_RPATH) rpath = entry->d_un.d_val;
            if (entry->d_tag == DT_STRTAB) strings_address = entry->d_un.d_ptr;
        }
    }
    const auto strings = strings_address ? file_offset(*strings_address) : std::nullopt;
    if (!strings) return std::nullopt;
    DynamicEntries entries;
    for (const uint64_t name : needed) {
        if (auto text = file.string(*strings + name)) entries.needed.push_back(*text);
    }
    if (const auto path = runpath ? runpath : rpath) entries.search_path = file.string(*strings + *path).value_or("");
    return entries;
}

// `entry` with $ORIGIN and ${ORIGIN} replaced by `origin`; nullopt when it has neither.
std::optional<std::string> expand_origin(std::string entry, const std::string& origin) {
    bool expanded = false;
    for (const char* token : {"${ORIGIN}", "$ORIGIN"}) {
        for (auto at = entry.find(token); at != std::string::npos; at = entry.find(token, at + origin.size())) {
            entry.replace(at, std::strlen(token), origin);
            expanded = true;
        }
    }
    if (!expanded) return std::nullopt;
    return entry;
}

}  // namespace

std::vector<fs::path> origin_dependencies(const fs::path& library) {
    const auto entries = dynamic_entries(library);
    if (!entries) return {};
    const std::string origin = fs::absolute(library).parent_path().string();
    std::vector<std::string> directories;
    std::string rest = entries->search_path;
    while (!rest.empty()) {
        const auto colon = rest.find(':');
        directories.push_back(rest.substr(0, colon));
        rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    }
    std::vector<fs::path> found;
    for (const std::string& needed : entries->needed) {
        if (needed.find('/') != std::string::npos) continue;  // a path, not searched for
        for (const std::string& directory : directories) {
            std::error_code error;
            const auto expanded = expand_origin(directory, origin);
            const fs::path candidate = fs::path(expanded.value_or(directory)) / needed;
            if (!fs::exists(candidate, error)) continue;
            if (expanded) found.push_back(candidate.lexically_normal());
            break;  // the loader takes the first entry that has it
        }
    }
    return found;
}

OriginDependencies::OriginDependencies(const fs::path& library) {
    for (const fs::path& dependency : origin_dependencies(library)) {
        // One loaded already (by its soname) is what the loader takes for the copy too.
        if (void* loaded = dlopen(dependency.filename().c_str(), RTLD_NOW | RTLD_NOLOAD)) {
            dlclose(loaded);
            continue;
        }
        void* handle = dlopen(dependency.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            const char* why = dlerror();
            close_all();
            throw LoadError("cannot load " + library.string() + ": its dependency " + dependency.string() +
                            " (found through its RUNPATH's $ORIGIN) did not open: " + (why ? why : "unknown error"));
        }
        handles_.push_back(handle);
    }
}

OriginDependencies::~OriginDependencies() { close_all(); }

void OriginDependencies::close_all() {
    for (void* handle : handles_) dlclose(handle);
    handles_.clear();
}

}  // namespace diddy::host
