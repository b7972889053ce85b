#include "load_spec.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <stdexcept>

namespace diddy::host {

LoadSpec parse_load_spec(const std::string& text, const std::filesystem::path& base) {
    const auto equals = text.find('=');
    // An '=' after a '/' belongs to the path, not to a name.
    if (equals == std::string::npos || text.find('/') < equals) {
        return {"", text, base};
    }
    return {text.substr(0, equals), text.substr(equals + 1), base};
}

std::string load_name(const LoadSpec& spec) {
    if (!spec.name.empty()) return spec.name;
    const std::filesystem::path file = spec.path.filename();
    return file.extension() == ".so" ? file.stem().string() : file.string();
}

std::vector<LoadSpec> only_matching(const std::vector<LoadSpec>& loads, const std::vector<std::string>& globs) {
    const auto matches = [](const std::string& glob, const LoadSpec& spec) {
        return fnmatch(glob.c_str(), load_name(spec).c_str(), 0) == 0;
    };
    for (const std::string& glob : globs) {
        if (std::any_of(loads.begin(), loads.end(), [&](const LoadSpec& spec) { return matches(glob, spec); })) continue;
        std::string names;
        for (const LoadSpec& spec : loads) names += (names.empty() ? "" : ", ") + load_name(spec);
        throw std::invalid_argument("--only '" + glob + "' matches none of the loads (" +
                                    (names.empty() ? std::string("there are none") : names) +
                                    "): give an instance's name, or a pattern such as 'r1-*'");
    }
    std::vector<LoadSpec> kept;
    for (const LoadSpec& spec : loads) {
        if (std::any_of(globs.begin(), globs.end(), [&](const std::string& glob) { return matches(glob, spec); })) {
            kept.push_back(spec);
        }
    }
    return kept;
}

}  // namespace diddy::host
