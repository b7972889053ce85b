#include "batch_run.hpp"
#include "bus_probe.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using diddy::host::batch_refusal;
using diddy::host::LoadSpec;
using diddy::host::read_batch_config;

namespace {

std::filesystem::path write(diddy::test::ScratchDirectory& scratch, const std::string& text) {
    const auto file = scratch.path() / "run.toml";
    std::ofstream(file) << text;
    return file;
}

std::vector<LoadSpec> loads(std::initializer_list<const char*> texts) {
    std::vector<LoadSpec> specs;
    for (const char* text : texts) specs.push_back(diddy::host::parse_load_spec(text));
    return specs;
}

}  // namespace

TEST_CASE("a batch run's [batch] table gives the destination and the time it may take") {
    diddy::test::ScratchDirectory scratch;
    auto config = read_batch_config(write(scratch, "[batch]\ngoto = [2.5, 3]\nwithin_s = 30\n"));
    REQUIRE(config.route.size() == 1);
    CHECK(config.route[0].x == 2.5);
    CHECK(config.route[0].y == 3.0);
    CHECK(config.within == std::chrono::seconds(30));
    CHECK_FALSE(config.within_robot.has_value());
    config = read_batch_config(write(scratch, "[batch]\ngoto = [1, 1]\n"));
    CHECK(config.within == std::chrono::seconds(120));
}

TEST_CASE("a batch run's [batch] route gives waypoints in order, and within_robot_s a limit of robot time") {
    diddy::test::ScratchDirectory scratch;
    const auto config =
        read_batch_config(write(scratch, "[batch]\nroute = [[1.5, 1], [1.5, 2], [2.5, 3.5]]\nwithin_robot_s = 90.5\n"));
    REQUIRE(config.route.size() == 3);
    CHECK(config.route[1].x == 1.5);
    CHECK(config.route[1].y == 2.0);
    CHECK(config.route[2].x == 2.5);
    CHECK(config.within_robot == std::chrono::microseconds(90'500'000));
}

TEST_CASE("a batch run's [batch] table without a goto, a bad one or an unknown key is refused with the fix") {
    diddy::test::ScratchDirectory scratch;
    CHECK_THROWS_WITH(read_batch_config(write(scratch, "[host]\nname = 'x'\n")),
                      Catch::Contains("add [batch] goto = [2.5, 3.5] (one destination) or [batch] route = "));
    CHECK_THROWS_WITH(read_batch_config(write(scratch, "[batch]\ngoto = [1, 2]\nroute = [[1, 2]]\n")),
                      Catch::Contains("[batch] has both goto and route"));
    CHECK_THROWS_WITH(read_batch_config(write(scratch, "[batch]\nroute = [[1, 2], [3]]\n")),
                      Catch::Contains("[batch] route: entry 2 is not a list of 2 numbers"));
    CHECK_THROWS_WITH(read_batch_config(write(scratch, "[batch]\ngoto = [1, 2]\nwithin_robot_s = 0\n")),
                      Catch::Contains("[batch] within_robot_s = 0: must be above 0"));
    CHECK_THROWS_WITH(read_batch_config(write(scratch, "[batch]\ngoto = [2.5]\n")),
                      Catch::Contains("[batch] goto: expected a list of 2 numbers"));
    CHECK_THROWS_WITH(read_batch_config(write(scratch, "[batch]\ngoto = [2.5, nan]\n")),
                      Catch::Contains("[batch] goto = nan: must be a finite number"));
    CHECK_THROWS_WITH(read_batch_config(write(scratch, "[batch]\ngoto = [1, 2]\nwithin_s = 0\n")),
                      Catch::Contains("within_s"));
    CHECK_THROWS_WITH(read_batch_config(write(scratch, "[batch]\ngoto = [1, 2]\nwithn_s = 5\n")),
                      Catch::Contains("withn_s"));
}

TEST_CASE("a batch run is refused when the config needs the wire, naming the key and the fix") {
    diddy::test::ScratchDirectory scratch;
    const auto direct = write(scratch, "[pathfinder]\nsource = 'direct'\n");
    CHECK(batch_refusal(direct, loads({"magnetometer.so", "pathfinder.so", "simulator.so"}), {}, true).empty());
    // The whiteboard: set, and by default.
    const auto whiteboard = write(scratch, "[pathfinder]\nsource = 'whiteboard'\n");
    CHECK_THAT(batch_refusal(whiteboard, loads({"pathfinder.so"}), {}, true),
               Catch::Contains("[pathfinder] source = \"whiteboard\" reads the measurements through diddy-dbwriter") &&
                   Catch::Contains("set source = \"direct\" in [pathfinder]"));
    const auto by_default = write(scratch, "[nav]\nstart_x = 1.0\n");
    CHECK_THAT(batch_refusal(by_default, loads({"nav=pathfinder.so"}), {}, true),
               Catch::Contains("[nav] source = \"whiteboard\" (its default)"));
    // Isolated instances, by the table and by --isolate.
    const auto isolated = write(scratch, "[pathfinder]\nsource = 'direct'\n[magnetometer]\nisolated = true\n");
    CHECK_THAT(batch_refusal(isolated, loads({"magnetometer.so", "pathfinder.so"}), {}, true),
               Catch::Contains("the instance 'magnetometer' is isolated"));
    CHECK_THAT(batch_refusal(direct, loads({"robot.so", "pathfinder.so"}), {"robot"}, true),
               Catch::Contains("the instance 'robot' is isolated"));
    CHECK_THAT(batch_refusal(direct, loads({"pathfinder.so"}), {}, false),
               Catch::Contains("[host] in_host_delivery = false"));
}
