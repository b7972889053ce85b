#pragma once
// The component life-cycle (OSGi's bundle states plus FAILED) and the one table that
// says which request is legal in which state. Only ComponentHost changes a state.

#include <cstdint>
#include <optional>
#include <string>

namespace diddy::host {

// Values are component_status_t's constants on the bus (lifecycle.cpp checks them).
enum class State : int8_t {
    Installed = 1,    // known to the host, library not loaded yet
    Resolved = 2,     // library loaded, ABI checked, component constructed
    Starting = 3,
    Active = 4,
    Stopping = 5,
    Uninstalled = 6,
    Failed = 7,       // with the reason in the component's error
};

enum class Verb { Start, Stop, Reload, Uninstall };

const char* to_string(State state);
const char* to_string(Verb verb);

// Why `verb` may not be applied to a component in `state`, or nullopt when it may.
std::optional<std::string> refusal(State state, Verb verb, const std::string& component_name);

}  // namespace diddy::host
