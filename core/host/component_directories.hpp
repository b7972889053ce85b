#pragma once
// Where a host may load components from. A library's constructors run at dlopen, and any
// process on the bus may send an install request, so a host loads only files under its
// component directories ([host] component_dirs, --component-dir), judged after symlinks and
// `..` are resolved. The default: the components/ folder beside the host's own bin/ (the
// build tree's build/components/) and the installed prefix's lib/diddy/components/.
// A load list may name a component by its path in them ("hw/thunderborg.so"): then one config
// serves a build tree and an installed prefix, wherever either lies (locate()).

#include <filesystem>
#include <string>
#include <vector>

namespace diddy::host {

class ComponentDirectories {
public:
    // Directories that do not exist (yet) are kept: a build may create them later.
    explicit ComponentDirectories(std::vector<std::filesystem::path> directories = {});

    // The defaults for a host whose executable is `executable`.
    static std::vector<std::filesystem::path> defaults_for(const std::filesystem::path& executable);

    // The file to open: `file` with symlinks and `..` resolved. Throws LoadError naming the
    // file, the directories and the setting to change when it lies outside all of them.
    std::filesystem::path admit(const std::filesystem::path& file) const;

    // Where the file of a load is. An absolute `path` as it is; a relative one in `base` (the
    // working directory when empty) if it is there, else in the first component directory that
    // has it. Throws LoadError naming the path, every directory looked in and the fix when
    // none has it.
    std::filesystem::path locate(const std::filesystem::path& path, const std::filesystem::path& base) const;

    // "/a/components, /b/lib/diddy/components"
    std::string describe() const;

private:
    std::vector<std::filesystem::path> directories_;  // absolute, resolved as far as they exist
};

}  // namespace diddy::host
