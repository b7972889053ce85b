#include "component_directories.hpp"

#include "component_library.hpp"

#include <algorithm>

namespace diddy::host {
namespace fs = std::filesystem;

namespace {

// Resolves symlinks and `..` as far as the path exists; the rest is normalised as text.
fs::path resolved(const fs::path& path) {
    std::error_code ignored;
    fs::path absolute = fs::absolute(path, ignored);
    fs::path real = fs::weakly_canonical(absolute, ignored);
    return (real.empty() ? absolute : real).lexically_normal();
}

bool inside(const fs::path& file, const fs::path& directory) {
    const auto mismatch = std::mismatch(directory.begin(), directory.end(), file.begin(), file.end());
    // Every part of the directory matched, and the file has more parts after it.
    return mismatch.first == directory.end() && mismatch.second != file.end();
}

}  // namespace

ComponentDirectories::ComponentDirectories(std::vector<fs::path> directories) {
    for (const fs::path& directory : directories) {
        if (directory.empty()) continue;  // not the working directory by accident
        fs::path clean = resolved(directory);
        if (!clean.empty() && clean.filename().empty()) clean = clean.parent_path();  // no trailing slash
        directories_.push_back(clean);
    }
}

std::vector<fs::path> ComponentDirectories::defaults_for(const fs::path& executable) {
    const fs::path prefix = resolved(executable).parent_path().parent_path();
    return {prefix / "components", prefix / "lib" / "diddy" / "components"};
}

fs::path ComponentDirectories::admit(const fs::path& file) const {
    const fs::path real = resolved(file);
    for (const fs::path& directory : directories_) {
        if (inside(real, directory)) return real;
    }
    const std::string shown = real == fs::absolute(file).lexically_normal() ? real.string()
                                                                            : file.string() + " (" + real.string() + ")";
    throw LoadError("cannot load " + shown + ": not in a component directory of this host (" +
                    (directories_.empty() ? std::string("it has none") : describe()) +
                    "); build or copy the component there, or add its directory to [host] component_dirs "
                    "(or diddy-host --component-dir DIR)");
}

fs::path ComponentDirectories::locate(const fs::path& path, const fs::path& base) const {
    if (path.is_absolute()) return path;
    std::error_code error;
    const fs::path working_directory = fs::current_path(error);
    const fs::path first = base.empty() ? working_directory : base;
    const fs::path beside = base.empty() ? path : base / path;
    const bool found_beside = fs::exists(first / path, error);
    const auto admitted = [this](const fs::path& file) {
        const fs::path real = resolved(file);
        return std::any_of(directories_.begin(), directories_.end(),
                           [&](const fs::path& directory) { return inside(real, directory); });
    };
    // A path is a path before it is a component's name, unless what it names could never load
    // (a stray copy beside the config, outside every component directory) and a component
    // directory has the library: then that one, rather than a refusal of the copy.
    if (found_beside && admitted(first / path)) return beside;
    for (const fs::path& directory : directories_) {
        if (fs::exists(directory / path, error)) return directory / path;
    }
    if (found_beside) return beside;  // admit() says why it cannot load, and the fix
    // With no base the path came from the command line or an install request: the host's own folder.
    const std::string where = base.empty() ? "the host's working directory " + first.string() : first.string();
    std::string message = "cannot load " + path.string() + ": no such file in " + where +
                          " nor in the component directories of this host (" +
                          (directories_.empty() ? std::string("it has none") : describe()) + ")";
    if (!base.empty() && resolved(base) != resolved(working_directory) && fs::exists(working_directory / path, error)) {
        // What a config that worked only from one folder meets when started from another.
        message += "; there is " + (working_directory / path).string() +
                   ", but a path in a config's [host] table is relative to the config file's folder";
    }
    throw LoadError(message + "; give its path in a component directory (e.g. hw/thunderborg.so), one relative to " +
                    where + ", or an absolute path");
}

std::string ComponentDirectories::describe() const {
    std::string text;
    for (const fs::path& directory : directories_) text += (text.empty() ? "" : ", ") + directory.string();
    return text;
}

}  // namespace diddy::host
