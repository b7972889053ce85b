#pragma once
// A directory of its own per test, removed afterwards (the dbwriter's and the map's tests).

#include <cstdlib>
#include <filesystem>
#include <string>

struct TemporaryDirectory {
    std::filesystem::path path;
    TemporaryDirectory() {
        std::string pattern = (std::filesystem::temp_directory_path() / "diddy-test.XXXXXX").string();
        path = mkdtemp(pattern.data());
    }
    ~TemporaryDirectory() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};
