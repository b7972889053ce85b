#include "lane_drawings.hpp"

#include <fstream>
#include <random>

namespace diddy::traffic::testing {

LaneDrawing square_ring() {
    LaneDrawing drawing;
    drawing.source = "square ring";
    drawing.lanes = {{"south", {{1.0, 1.0}, {3.0, 1.0}}},
                     {"east", {{3.0, 1.0}, {3.0, 3.0}}},
                     {"north", {{3.0, 3.0}, {1.0, 3.0}}},
                     {"west", {{1.0, 3.0}, {1.0, 1.0}}}};
    return drawing;
}

std::filesystem::path write_file(const std::string& name, const std::string& text) {
    std::random_device seed;
    const auto folder = std::filesystem::temp_directory_path() / ("diddy-lanes-" + std::to_string(seed()));
    std::filesystem::create_directories(folder);
    const auto path = folder / name;
    std::ofstream(path) << text;
    return path;
}

}  // namespace diddy::traffic::testing
