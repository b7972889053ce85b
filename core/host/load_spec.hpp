#pragma once
// What to load: "PATH" (the instance takes the component's own name) or "NAME=PATH".

#include <filesystem>
#include <string>

namespace diddy::host {

struct LoadSpec {
    std::string name;  // "" = the component's own name
    std::filesystem::path path;
};

LoadSpec parse_load_spec(const std::string& text);

}  // namespace diddy::host
