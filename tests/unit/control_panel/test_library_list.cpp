// The component libraries the page offers to install.

#include "library_list.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace diddy::panel;
namespace fs = std::filesystem;

TEST_CASE("library list: the .so files of the directories and one level below, sorted", "[libraries]") {
    const fs::path root = fs::temp_directory_path() / ("diddy-libraries-" + std::to_string(getpid()));
    fs::create_directories(root / "hw" / "deeper");
    for (const fs::path& file : {root / "robot.so", root / "adaptation.so", root / "notes.txt", root / "hw" / "xloborg.so",
                                 root / "hw" / "deeper" / "too_deep.so"}) {
        std::ofstream(file) << "x";
    }
    const auto libraries = component_libraries({root.string(), (root / "missing").string()});
    CHECK(std::vector<std::string>(libraries.begin(), libraries.end()) ==
          std::vector<std::string>{(root / "adaptation.so").string(), (root / "hw" / "xloborg.so").string(),
                                   (root / "robot.so").string()});
    fs::remove_all(root);
}

TEST_CASE("library list: in a simulation no hardware drivers and no fake world, and the page is told why",
          "[libraries]") {
    const std::set<std::string> all{"/b/components/adaptation.so", "/b/components/hw/thunderborg.so",
                                    "/b/components/hw/xloborg.so", "/b/components/fakes/fake_world.so",
                                    "/b/components/simulator.so"};
    const InstallList simulation = install_list(all, "host sim runs on simulated time");
    CHECK(simulation.libraries ==
          std::set<std::string>{"/b/components/adaptation.so", "/b/components/simulator.so"});
    CHECK_THAT(simulation.left_out, Catch::Matchers::Contains("thunderborg.so, xloborg.so") &&
                                        Catch::Matchers::Contains("fake_world.so") &&
                                        Catch::Matchers::Contains("host sim runs on simulated time"));
    // On the robot (or with the fake world on the wall clock) everything is offered.
    const InstallList robot = install_list(all, "");
    CHECK(robot.libraries == all);
    CHECK(robot.left_out.empty());
    // Nothing to leave out: nothing said.
    CHECK(install_list({"/b/components/robot.so"}, "host sim runs on simulated time").left_out.empty());
    CHECK_FALSE(drives_a_robot("/b/components/hwx/robot.so"));
    CHECK(drives_a_robot("/usr/lib/diddy/components/hw/picoborg_rev.so"));
}
