#include "instance_name.hpp"

#include <algorithm>
#include <cctype>

namespace diddy::host {

std::optional<std::string> invalid_instance_name(const std::string& name) {
    if (name.empty()) {
        return "an instance name may not be empty";
    }
    if (name.size() > kMaxInstanceNameLength) {
        return "an instance name has at most " + std::to_string(kMaxInstanceNameLength) + " characters, this one " +
               std::to_string(name.size()) + " ('" + name.substr(0, 20) + "...')";
    }
    const bool allowed = std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!allowed) {
        return "instance name '" + name + "' has a character other than letters, digits, _ - and .";
    }
    if (!std::isalnum(static_cast<unsigned char>(name.front()))) {
        return "instance name '" + name + "' must begin with a letter or a digit";
    }
    if (name == "host") {
        return "instance name 'host' is taken by the host's own config section; choose another";
    }
    return std::nullopt;
}

}  // namespace diddy::host
