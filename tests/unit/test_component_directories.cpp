// Where a load's relative path is found (ComponentDirectories::locate), and what the host says
// when it is nowhere: every directory looked in, and the fix.
#include "bus_probe.hpp"
#include "component_directories.hpp"
#include "component_library.hpp"
#include "host_config.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using diddy::host::ComponentDirectories;
using diddy::host::LoadError;
using diddy::test::ScratchDirectory;
namespace fs = std::filesystem;

namespace {

// Runs the test from another working directory, and goes back at its end.
class WorkingDirectory {
public:
    explicit WorkingDirectory(const fs::path& path) : before_(fs::current_path()) { fs::current_path(path); }
    ~WorkingDirectory() { fs::current_path(before_); }

private:
    fs::path before_;
};

void touch(const fs::path& file) {
    fs::create_directories(file.parent_path());
    std::ofstream{file};
}

std::string locate_error(const ComponentDirectories& directories, const fs::path& path, const fs::path& base) {
    try {
        directories.locate(path, base);
    } catch (const LoadError& error) {
        return error.what();
    }
    FAIL("locate found " << path);
    return "";
}

}  // namespace

TEST_CASE("a relative load is found in its base first, then in the component directories") {
    ScratchDirectory scratch;
    const fs::path config_folder = scratch.path() / "config";
    const fs::path components = scratch.path() / "prefix" / "lib" / "diddy" / "components";
    touch(components / "hw" / "thunderborg.so");
    touch(components / "magnetometer.so");
    touch(config_folder / "magnetometer.so");
    const ComponentDirectories directories({scratch.path() / "other", components});
    WorkingDirectory elsewhere(scratch.path());

    // What an installed config names: a component by its path in a component directory.
    CHECK(directories.locate("hw/thunderborg.so", config_folder) == components / "hw" / "thunderborg.so");
    // A stray copy beside the config, outside every component directory, could never load: the
    // component directory's library is taken instead of a refusal.
    CHECK(directories.locate("magnetometer.so", config_folder) == components / "magnetometer.so");
    // A file beside the config that is in a component directory wins: a path is a path before
    // it is a component's name.
    touch(components / "hw" / "magnetometer.so");
    CHECK(directories.locate("magnetometer.so", components / "hw") == components / "hw" / "magnetometer.so");
    // Beside the config and in no component directory, nor anywhere else: that file, which the
    // host then refuses with the fix (admit()).
    touch(config_folder / "only_here.so");
    CHECK(directories.locate("only_here.so", config_folder) == config_folder / "only_here.so");
    CHECK(directories.locate("/opt/x/absent.so", config_folder) == "/opt/x/absent.so");
    // --load's base is the working directory; the path stays as it was given.
    CHECK(directories.locate("config/magnetometer.so", {}) == "config/magnetometer.so");
    CHECK(directories.locate("hw/thunderborg.so", {}) == components / "hw" / "thunderborg.so");
}

TEST_CASE("a load found nowhere names every directory looked in and the fix") {
    ScratchDirectory scratch;
    const fs::path config_folder = scratch.path() / "config";
    const fs::path components = scratch.path() / "components";
    fs::create_directories(config_folder);
    fs::create_directories(components);
    const ComponentDirectories directories({components});
    WorkingDirectory elsewhere(scratch.path());

    const std::string missing = locate_error(directories, "hw/thunderborg.so", config_folder);
    CHECK_THAT(missing, Catch::Contains("cannot load hw/thunderborg.so: no such file in " + config_folder.string() +
                                        " nor in the component directories of this host (" + components.string() +
                                        ")"));
    CHECK_THAT(missing, Catch::Contains("give its path in a component directory (e.g. hw/thunderborg.so), one "
                                        "relative to " + config_folder.string() + ", or an absolute path"));
    CHECK_THAT(locate_error(directories, "x.so", {}),
               Catch::Contains("no such file in the host's working directory " + scratch.path().string()));
    CHECK_THAT(locate_error(ComponentDirectories(), "x.so", config_folder),
               Catch::Contains("component directories of this host (it has none)"));

    // A config that worked from the repository's root only: the file is there, relative to
    // the working directory, and the error says why it was not taken.
    touch(scratch.path() / "build" / "components" / "robot.so");
    CHECK_THAT(locate_error(directories, "build/components/robot.so", config_folder),
               Catch::Contains("there is " + (scratch.path() / "build/components/robot.so").string() +
                               ", but a path in a config's [host] table is relative to the config file's folder"));
}

TEST_CASE("a config's [host] paths are relative to the config file's folder, not the working directory") {
    ScratchDirectory scratch;
    const fs::path file = scratch.path() / "robot" / "robot.toml";
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "[host]\nload = ['hw/thunderborg.so', 'b=/opt/b.so']\n"
                           "component_dirs = ['../components', '/opt/robot/components']\n";
    fs::create_directories(scratch.path() / "elsewhere");
    WorkingDirectory elsewhere(scratch.path() / "elsewhere");
    // Given relative to the working directory, as `diddy-host --config robot/robot.toml` is.
    const auto host = diddy::host::read_host_config(fs::path("..") / "robot" / "robot.toml");
    REQUIRE(host.load.size() == 2);
    CHECK(host.load[0].path == "hw/thunderborg.so");
    CHECK(fs::equivalent(host.load[0].base, file.parent_path()));
    CHECK(host.load[0].base.is_absolute());
    CHECK(host.load[1].name == "b");
    REQUIRE(host.component_dirs.size() == 2);
    CHECK(host.component_dirs[0].lexically_normal() == (scratch.path() / "components").lexically_normal());
    CHECK(host.component_dirs[1] == "/opt/robot/components");
}
