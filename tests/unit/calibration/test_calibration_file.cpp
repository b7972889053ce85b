#include "calibration_file.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace diddy::calibration;
namespace fs = std::filesystem;

namespace {

// A directory of its own for each test, removed at its end.
struct Scratch {
    fs::path directory;
    Scratch() {
        std::string pattern = (fs::temp_directory_path() / "diddy-calibration-test.XXXXXX").string();
        directory = mkdtemp(pattern.data());
    }
    ~Scratch() { fs::remove_all(directory); }
    fs::path operator/(const std::string& name) const { return directory / name; }
};

std::string text_of(const fs::path& path) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

toml::table offsets(double x) { return toml::table{{"offset_ut", toml::array{x, 0.0, 0.0}}}; }

}  // namespace

TEST_CASE("a missing calibration file is no file, not an error") {
    Scratch scratch;
    CHECK_FALSE(read_calibration_file(scratch / "calibration.toml"));
}

TEST_CASE("writing a table makes the file, with the header, and keeps the other tables") {
    Scratch scratch;
    const fs::path path = scratch / "calibration.toml";
    write_calibration_table(path, "magnetometer", offsets(12.0));
    CHECK(text_of(path).rfind("# The robot's calibration, written by `diddy-ctl calibrate`", 0) == 0);
    write_calibration_table(path, "estimator", toml::table{{"turn_dps_per_percent", 0.46}});
    write_calibration_table(path, "magnetometer", offsets(11.5));
    const auto root = read_calibration_file(path);
    REQUIRE(root);
    CHECK(root->at_path("magnetometer.offset_ut[0]").value<double>() == 11.5);
    CHECK(root->at_path("estimator.turn_dps_per_percent").value<double>() == 0.46);
    CHECK(std::distance(fs::directory_iterator(scratch.directory), fs::directory_iterator{}) == 1);  // no temp file left
}

TEST_CASE("a malformed file names its line, and is not overwritten") {
    Scratch scratch;
    const fs::path path = scratch / "calibration.toml";
    const std::string broken = "[estimator]\nturn_dps_per_percent = 0.46\noffset_ut = [1.0, 2.0\n";
    write_text(path, broken);
    CHECK_THROWS_WITH(read_calibration_file(path), Catch::Contains(path.string()) && Catch::Contains("(line 3") &&
                                                       Catch::Contains("fix that line"));
    CHECK_THROWS_WITH(write_calibration_table(path, "magnetometer", offsets(12.0)), Catch::Contains("not overwritten"));
    CHECK(text_of(path) == broken);
}

TEST_CASE("a file in a directory that does not exist cannot be written, and the error names it") {
    Scratch scratch;
    const fs::path path = scratch / "no-such-directory" / "calibration.toml";
    CHECK_THROWS_WITH(write_calibration_table(path, "magnetometer", offsets(12.0)),
                      Catch::Contains("cannot create " + path.string()) && Catch::Contains("No such file"));
}

TEST_CASE("a symlinked calibration file stays a symlink: the file it points at is replaced") {
    Scratch scratch;
    const fs::path real = scratch / "robot-7.toml";
    const fs::path link = scratch / "calibration.toml";
    write_calibration_table(real, "estimator", toml::table{{"turn_dps_per_percent", 0.46}});
    fs::create_symlink(real, link);
    write_calibration_table(link, "magnetometer", offsets(12.0));
    CHECK(fs::is_symlink(link));
    const auto root = read_calibration_file(real);
    REQUIRE(root);
    CHECK(root->contains("magnetometer"));
    CHECK(root->contains("estimator"));
}
