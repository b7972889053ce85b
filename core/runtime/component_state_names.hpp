#pragma once
// The names of component_status_t's states (the OSGi bundle states plus FAILED), as the
// host logs them and diddy-ctl shows them.

#include <diddy/component_status_t.hpp>

#include <cstdint>

namespace diddy::runtime {

inline const char* component_state_name(int8_t state) {
    switch (state) {
        case component_status_t::INSTALLED: return "INSTALLED";
        case component_status_t::RESOLVED: return "RESOLVED";
        case component_status_t::STARTING: return "STARTING";
        case component_status_t::ACTIVE: return "ACTIVE";
        case component_status_t::STOPPING: return "STOPPING";
        case component_status_t::UNINSTALLED: return "UNINSTALLED";
        case component_status_t::FAILED: return "FAILED";
    }
    return "UNKNOWN";
}

}  // namespace diddy::runtime
