#pragma once
// Map files for the tests, written into a temporary directory: a YAML with map_saver's keys
// (any of them replaced or left out), and PGM images from rows of pixel values.

#include "temporary_directory.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace diddy::map::test {

// Keys of a map's YAML and their new values ("" leaves a key out).
using Changes = std::map<std::string, std::string>;

inline std::filesystem::path write_file(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream file(path, std::ios::binary);
    file << bytes;
    return path;
}

// map_saver's keys and values, in its order; `changes` replaces a key's value, "" leaves the
// key out.
inline std::string map_yaml(const Changes& changes = {}) {
    const std::vector<std::pair<std::string, std::string>> keys = {
        {"image", "map.pgm"},       {"mode", "trinary"}, {"resolution", "0.5"},
        {"origin", "[1.0, 2.0, 0.0]"}, {"negate", "0"},     {"occupied_thresh", "0.65"},
        {"free_thresh", "0.196"}};
    std::string text = "# a test map\n";
    for (const auto& [key, value] : keys) {
        const auto change = changes.find(key);
        const std::string written = change == changes.end() ? value : change->second;
        if (!written.empty()) text += key + ": " + written + "\n";
    }
    return text;
}

// A binary PGM (P5) of these rows, top row first.
inline std::string pgm_p5(const std::vector<std::vector<std::uint8_t>>& rows) {
    std::string bytes = "P5\n# made by a test\n" + std::to_string(rows.at(0).size()) + " " +
                        std::to_string(rows.size()) + "\n255\n";
    for (const auto& row : rows) bytes.append(row.begin(), row.end());
    return bytes;
}

// A 3 x 2 image, a black pixel in its top-left corner, a gray one at its bottom right.
inline const std::vector<std::vector<std::uint8_t>> kSmallImage = {{0, 254, 254}, {254, 254, 205}};

// A directory with map.yaml (map_yaml(changes)) and map.pgm (kSmallImage).
struct MapFolder {
    TemporaryDirectory directory;
    std::filesystem::path yaml;
    explicit MapFolder(const Changes& changes = {}) {
        write_file(directory.path / "map.pgm", pgm_p5(kSmallImage));
        yaml = write_file(directory.path / "map.yaml", map_yaml(changes));
    }
};

}  // namespace diddy::map::test
