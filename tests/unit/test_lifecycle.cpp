#include "lifecycle.hpp"

#include <catch2/catch.hpp>

using diddy::host::refusal;
using diddy::host::State;
using diddy::host::Verb;

TEST_CASE("start is refused for an ACTIVE component and allowed where it can run") {
    CHECK(refusal(State::Active, Verb::Start, "mag")->find("mag is ACTIVE already") != std::string::npos);
    CHECK_FALSE(refusal(State::Resolved, Verb::Start, "mag"));
    CHECK_FALSE(refusal(State::Failed, Verb::Start, "mag"));
    CHECK_FALSE(refusal(State::Installed, Verb::Start, "mag"));
}

TEST_CASE("stop is allowed only for an ACTIVE component") {
    CHECK_FALSE(refusal(State::Active, Verb::Stop, "mag"));
    CHECK(refusal(State::Resolved, Verb::Stop, "mag")->find("mag is RESOLVED and not running") != std::string::npos);
    CHECK(refusal(State::Failed, Verb::Stop, "mag"));
    CHECK(refusal(State::Installed, Verb::Stop, "mag"));
}

TEST_CASE("nothing is allowed while a component is STARTING and STOPPING or UNINSTALLED") {
    for (Verb verb : {Verb::Start, Verb::Stop, Verb::Reload, Verb::Uninstall}) {
        CHECK(refusal(State::Starting, verb, "mag"));
        CHECK(refusal(State::Stopping, verb, "mag"));
        CHECK(refusal(State::Uninstalled, verb, "mag"));
    }
}

TEST_CASE("reload and uninstall are allowed from every settled state") {
    for (State state : {State::Installed, State::Resolved, State::Active, State::Failed}) {
        CHECK_FALSE(refusal(state, Verb::Reload, "mag"));
        CHECK_FALSE(refusal(state, Verb::Uninstall, "mag"));
    }
}

TEST_CASE("state numbers match component_status_t on the bus") {
    CHECK(static_cast<int>(State::Installed) == 1);
    CHECK(static_cast<int>(State::Active) == 4);
    CHECK(static_cast<int>(State::Failed) == 7);
    CHECK(std::string(to_string(State::Failed)) == "FAILED");
}
