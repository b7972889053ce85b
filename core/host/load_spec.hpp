#pragma once
// What to load: "PATH" (the instance takes the component's own name) or "NAME=PATH".

#include <filesystem>
#include <string>

namespace diddy::host {

struct LoadSpec {
    std::string name;  // "" = the component's own name
    std::filesystem::path path;
    // Where a relative path is looked for first (then in the component directories,
    // ComponentDirectories::locate): the working directory for --load, the config file's
    // folder for [host] load. Empty: the working directory.
    std::filesystem::path base = {};
};

LoadSpec parse_load_spec(const std::string& text, const std::filesystem::path& base = {});

}  // namespace diddy::host
