// A row's buttons: the verbs the host's life-cycle allows in the component's state.

#include "component_actions.hpp"

#include <diddy/component_status_t.hpp>

#include <catch2/catch.hpp>

using namespace diddy::panel;
using diddy::component_status_t;
using Actions = std::vector<std::string>;

TEST_CASE("component actions: only what the state allows, isolate only in-process", "[actions]") {
    CHECK(component_actions(component_status_t::ACTIVE, false, false) == Actions{"stop", "reload", "isolate", "uninstall"});
    CHECK(component_actions(component_status_t::ACTIVE, true, false) == Actions{"stop", "reload", "uninstall"});
    CHECK(component_actions(component_status_t::RESOLVED, false, false) ==
          Actions{"start", "reload", "isolate", "uninstall"});
    CHECK(component_actions(component_status_t::INSTALLED, false, false) ==
          Actions{"start", "reload", "isolate", "uninstall"});
    CHECK(component_actions(component_status_t::FAILED, false, false) ==
          Actions{"start", "reload", "isolate", "uninstall"});
    // Between states nothing is taken: no button until it has settled.
    CHECK(component_actions(component_status_t::STARTING, false, false).empty());
    CHECK(component_actions(component_status_t::STOPPING, false, false).empty());
    CHECK(component_actions(component_status_t::UNINSTALLED, false, false).empty());
    CHECK(component_actions(0, false, false).empty());  // a state no host sends
}

TEST_CASE("component actions: the panel's own row offers none", "[actions]") {
    CHECK(component_actions(component_status_t::ACTIVE, false, true).empty());
    CHECK(component_actions(component_status_t::RESOLVED, true, true).empty());
}
