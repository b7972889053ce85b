#pragma once
// Which buttons a component's row offers: the verbs its host would take in its state, by the
// host's own life-cycle table (core/host/lifecycle.hpp), so that the page never offers Start
// on an ACTIVE component or Stop on a RESOLVED one. Isolate is a reload into a child host,
// for a component in the host's own process. The panel's own row offers none: the panel
// does not stop, reload, isolate or uninstall itself (panel_requests.cpp refuses it).

#include <cstdint>
#include <string>
#include <vector>

namespace diddy::panel {

// In the page's order: start, stop, reload, isolate, uninstall. `state`: component_status_t's.
std::vector<std::string> component_actions(int8_t state, bool isolated, bool panel_itself);

}  // namespace diddy::panel
