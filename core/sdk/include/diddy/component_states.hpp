#pragma once
// The names of component_status_t's states (the OSGi bundle states plus FAILED), as the
// host logs them, diddy-ctl shows them and adaptation rules name them.

#include <diddy/component_status_t.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace diddy {

inline constexpr std::array<std::pair<const char*, int8_t>, 7> kComponentStates{{
    {"INSTALLED", component_status_t::INSTALLED},
    {"RESOLVED", component_status_t::RESOLVED},
    {"STARTING", component_status_t::STARTING},
    {"ACTIVE", component_status_t::ACTIVE},
    {"STOPPING", component_status_t::STOPPING},
    {"UNINSTALLED", component_status_t::UNINSTALLED},
    {"FAILED", component_status_t::FAILED},
}};

inline const char* component_state_name(int8_t state) {
    for (const auto& [name, value] : kComponentStates) {
        if (value == state) return name;
    }
    return "UNKNOWN";
}

// "failed" or "FAILED" -> component_status_t::FAILED; nullopt for no state of that name.
inline std::optional<int8_t> component_state_from_name(std::string name) {
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
    for (const auto& [state_name, value] : kComponentStates) {
        if (name == state_name) return value;
    }
    return std::nullopt;
}

}  // namespace diddy
