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
