#pragma once
// What to load: "PATH" (the instance takes the component's own name) or "NAME=PATH".

#include <filesystem>
#include <string>
#include <vector>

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

// The name a load is matched by: its NAME, else its file's name without ".so" (the component's
// own name, as every shipped component has it).
std::string load_name(const LoadSpec& spec);

// diddy-host --only: the loads whose load_name() matches one of `globs` (fnmatch: * ? [...]), in
// their order. One host per machine runs the one config file of a whole fleet this way. Throws
// std::invalid_argument naming a glob that matches none, with the names there are.
std::vector<LoadSpec> only_matching(const std::vector<LoadSpec>& loads, const std::vector<std::string>& globs);

}  // namespace diddy::host
