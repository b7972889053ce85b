// The dispatcher's part in the battery: a robot below low_battery_volts charges at the nearest free
// charger before its next task, until charged_volts, and the cost of a task counts that time.
#include "fleet_fixture.hpp"

#include <catch2/catch.hpp>

using Catch::Matchers::Contains;

namespace {

std::vector<std::string> places(const std::vector<MoveOrder>& moves) {
    std::vector<std::string> names;
    for (const MoveOrder& move : moves) names.push_back(move.place);
    return names;
}

RobotView view(const Fleet& fleet, const std::string& name) {
    for (const RobotView& robot : fleet.dispatcher.robots()) {
        if (robot.name == name) return robot;
    }
    return {};
}

}  // namespace

TEST_CASE("a robot low on battery charges at the nearest charger before its task, then delivers it", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.dispatcher.battery("r1", 10.5, fleet.now);
    fleet.add(1, "a", "b");
    fleet.run(2);
    // plug-1 is 9 m from the bay along the ring, plug-2 13 m.
    CHECK(places(fleet.moves) == std::vector<std::string>{"plug-1"});
    CHECK(fleet.task(1).state == TaskState::assigned);
    CHECK_THAT(fleet.task(1).detail, Contains("after charging at plug-1 (10.50 V)"));
    CHECK(view(fleet, "r1").charging);
    CHECK_THAT(view(fleet, "r1").detail, Contains("charging at plug-1"));
    // Above low_battery_volts, but short of charged_volts: it stays.
    fleet.dispatcher.battery("r1", 11.5, fleet.now);
    fleet.run(5);
    CHECK(places(fleet.moves) == std::vector<std::string>{"plug-1"});
    fleet.dispatcher.battery("r1", 11.8, fleet.now);
    fleet.run(20);
    CHECK(places(fleet.moves) == std::vector<std::string>{"plug-1", "a", "b"});
    CHECK(fleet.steps(1) == kDelivery);  // charging is no step of the task
    CHECK_FALSE(view(fleet, "r1").charging);
}

TEST_CASE("the cost of a task counts the charge: a full robot further away gets it", "[dispatch]") {
    // From the bay a is 4 m; from c, 8 m.
    SECTION("both full: the nearer robot") {
        Fleet fleet({{"r1", "bay"}, {"r2", "c"}});
        fleet.dispatcher.battery("r1", 12.0, fleet.now);
        fleet.dispatcher.battery("r2", 12.0, fleet.now);
        fleet.add(1, "a", "b");
        fleet.run(0.4);
        CHECK(fleet.task(1).robot == "r1");
    }
    SECTION("the nearer one low: the other") {
        Fleet fleet({{"r1", "bay"}, {"r2", "c"}});
        fleet.dispatcher.battery("r1", 10.5, fleet.now);
        fleet.dispatcher.battery("r2", 12.0, fleet.now);
        fleet.add(1, "a", "b");
        fleet.run(0.4);
        CHECK(fleet.task(1).robot == "r2");
        // With nothing to do, the low one charges all the same.
        CHECK(places(fleet.moves) == std::vector<std::string>{"plug-1", "a"});
    }
}

TEST_CASE("two low robots charge at two chargers; a deadline counts the charge", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}, {"r2", "c"}});
    fleet.dispatcher.battery("r1", 10.0, fleet.now);
    fleet.dispatcher.battery("r2", 10.0, fleet.now);
    fleet.run(1);
    std::vector<std::string> to = places(fleet.moves);
    std::sort(to.begin(), to.end());
    CHECK(to == std::vector<std::string>{"plug-1", "plug-2"});
    CHECK(view(fleet, "r1").charger != view(fleet, "r2").charger);
    // Charging from 10 V to 11.8 V at 0.02 V/s takes 90 s: no robot delivers within 60 s.
    fleet.add(1, "a", "b", 60.0);
    REQUIRE(fleet.answers.size() == 1);
    CHECK_FALSE(fleet.answers[0].accepted);
    CHECK_THAT(fleet.answers[0].message, Contains("needs about"));
}

TEST_CASE("a dispatcher started again keeps a robot at a charger charging until charged_volts", "[dispatch]") {
    Fleet fleet({{"r1", "plug-1"}});  // as a dispatcher that has just started sees it
    fleet.dispatcher.battery("r1", 11.3, fleet.now);
    fleet.add(1, "a", "b");
    fleet.run(3);
    CHECK(fleet.moves.empty());  // it stands there already, and goes nowhere before it is charged
    CHECK(view(fleet, "r1").charging);
    // Off the charger's contacts, it would wait for ever: the status says so.
    CHECK_THAT(view(fleet, "r1").detail, !Contains("no rise"));
    fleet.run(31);
    CHECK_THAT(view(fleet, "r1").detail, Contains("no rise in 30 s") && Contains("move plug-1"));
    fleet.dispatcher.battery("r1", 11.9, fleet.now);
    fleet.run(20);
    CHECK(fleet.steps(1) == kDelivery);
}

TEST_CASE("a charged robot whose battery sags at the charger goes to work all the same", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.dispatcher.battery("r1", 10.5, fleet.now);
    fleet.run(1);
    REQUIRE(places(fleet.moves) == std::vector<std::string>{"plug-1"});
    fleet.dispatcher.battery("r1", 11.8, fleet.now);
    fleet.run(1);
    CHECK_FALSE(view(fleet, "r1").charging);
    fleet.dispatcher.battery("r1", 11.7, fleet.now);  // above low_battery_volts, short of charged_volts
    fleet.add(1, "a", "b");
    fleet.run(20);
    CHECK(fleet.steps(1) == kDelivery);
}

TEST_CASE("without a battery reading, or above low_battery_volts, a robot does not charge", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}, {"r2", "c"}});
    fleet.dispatcher.battery("r2", 11.2, fleet.now);
    fleet.run(2);
    CHECK(fleet.moves.empty());
    CHECK_FALSE(view(fleet, "r1").volts.has_value());
    CHECK_FALSE(view(fleet, "r2").charging);
}
