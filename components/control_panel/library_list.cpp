#include "library_list.hpp"

#include <filesystem>

namespace diddy::panel {

namespace fs = std::filesystem;

namespace {

void add_libraries(const fs::path& directory, int depth, std::set<std::string>& libraries) {
    std::error_code error;
    for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
        const fs::path& path = it->path();
        if (it->is_directory(error)) {
            if (depth > 0) add_libraries(path, depth - 1, libraries);
        } else if (path.extension() == ".so" && it->is_regular_file(error)) {
            libraries.insert(fs::absolute(path, error).lexically_normal().string());
        }
    }
}

}  // namespace

std::set<std::string> component_libraries(const std::set<std::string>& directories) {
    std::set<std::string> libraries;
    for (const auto& directory : directories) add_libraries(directory, 1, libraries);
    return libraries;
}

bool drives_a_robot(const std::string& path) {
    const std::string directory = fs::path(path).parent_path().filename().string();
    return directory == "hw" || directory == "fakes";
}

InstallList install_list(const std::set<std::string>& libraries, const std::string& simulation) {
    if (simulation.empty()) return {libraries, ""};
    InstallList list;
    std::string names;
    for (const auto& path : libraries) {
        if (!drives_a_robot(path)) {
            list.libraries.insert(path);
        } else {
            names += (names.empty() ? "" : ", ") + fs::path(path).filename().string();
        }
    }
    if (!names.empty()) {
        list.left_out = "left out: " + names + ", the hardware drivers (hw/) and the fake world (fakes/), since " +
                        simulation + ": in a simulation the simulator plays the robot they would drive";
    }
    return list;
}

}  // namespace diddy::panel
