#include "component_json.hpp"

#include <catch2/catch.hpp>

using nlohmann::json;

TEST_CASE("a component's JSON has the fields diddy-ctl and the panel read, its state by name") {
    diddy::component_status_t status{};
    status.name = "mag_b";
    status.path = "/c/magnetometer.so";
    status.version = "1.2.0";
    status.state = diddy::component_status_t::FAILED;
    status.error = "on_start: no device";
    status.since_utime = 1765800000000000;
    status.problem = "quiet";
    status.warning = "old library mapped";
    status.isolated = true;
    status.child_pid = 4431;
    status.restarts = 2;
    status.dropped = 7;
    status.robot = "r2";
    diddy::channel_refusals_t refused{};
    refused.channel = "DIDDY_RAW_MAGNETOMETER";
    refused.malformed = 3;
    refused.implausible = 1;
    refused.last = "stamped 5 s ahead";
    status.refused = {refused};
    status.n_refused = 1;

    const json row = diddy::host_client::component_json(status);
    const json expected = {{"name", "mag_b"},
                           {"path", "/c/magnetometer.so"},
                           {"version", "1.2.0"},
                           {"state", "FAILED"},
                           {"error", "on_start: no device"},
                           {"problem", "quiet"},
                           {"warning", "old library mapped"},
                           {"since_wall_utime", 1765800000000000},
                           {"refused", json::array({{{"channel", "DIDDY_RAW_MAGNETOMETER"},
                                                     {"malformed", 3},
                                                     {"implausible", 1},
                                                     {"last", "stamped 5 s ahead"}}})},
                           {"isolated", true},
                           {"child_pid", 4431},
                           {"restarts", 2},
                           {"dropped", 7},
                           {"robot", "r2"}};
    CHECK(row == expected);
}

TEST_CASE("a component that refused nothing has an empty refused list, not null") {
    diddy::component_status_t status{};
    status.state = diddy::component_status_t::ACTIVE;
    const json row = diddy::host_client::component_json(status);
    CHECK(row.at("refused") == json::array());
    CHECK(row.at("state") == "ACTIVE");
    CHECK(row.at("isolated") == false);
}
