// diddy-fleet-picture: the robots' true routes of one fleet run on its map, as a PNG, each robot
// in a colour of its own (bench/README.md, "The fleet's picture"). It reads what diddy-trace
// --all-robots wrote: every DIDDY_GROUND_TRUTH line with its robot's name.
//
//   diddy-fleet-picture --map maps/warehouse.yaml --trace world.csv --output fleet.png

#include "route_picture.hpp"

#include "map_file.hpp"  // diddy::map's

#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using diddy::navigation::PictureRun;
using diddy::navigation::TruthPoint;

// Ten colours that tell robots apart on a white and dark-grey map.
constexpr std::array<std::array<std::uint8_t, 3>, 10> kPalette{{{31, 119, 180},
                                                                {214, 39, 40},
                                                                {44, 160, 44},
                                                                {148, 103, 189},
                                                                {255, 127, 14},
                                                                {23, 190, 207},
                                                                {227, 119, 194},
                                                                {140, 86, 75},
                                                                {188, 189, 34},
                                                                {127, 127, 127}}};

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream text(line);
    for (std::string field; std::getline(text, field, ',');) out.push_back(field);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

// Each robot's true positions, by name; a contact where its count rose.
std::map<std::string, PictureRun> read_trace(const std::string& path) {
    std::ifstream file(path);
    if (!file) throw std::runtime_error("cannot read " + path + ": give the CSV diddy-trace --all-robots wrote");
    std::string header;
    std::getline(file, header);
    const std::vector<std::string> names = fields(header);
    std::map<std::string, int> column;
    for (std::size_t i = 0; i < names.size(); ++i) column[names[i]] = static_cast<int>(i);
    for (const char* needed : {"channel", "x", "y", "contacts", "robot"}) {
        if (!column.count(needed)) {
            throw std::runtime_error(path + " has no column \"" + needed +
                                     "\": record the run with diddy-trace --all-robots (a fleet's trace)");
        }
    }
    std::map<std::string, PictureRun> runs;
    std::map<std::string, long long> contacts;
    for (std::string line; std::getline(file, line);) {
        const std::vector<std::string> row = fields(line);
        if (static_cast<int>(row.size()) <= column["robot"] || row[column["channel"]] != "DIDDY_GROUND_TRUTH") continue;
        const std::string& robot = row[column["robot"]];
        try {
            const TruthPoint point{std::stod(row[column["x"]]), std::stod(row[column["y"]])};
            const long long count = std::stoll(row[column["contacts"]]);
            PictureRun& run = runs[robot];
            if (count > contacts[robot]) run.contacts.push_back(point);
            contacts[robot] = count;
            run.route.push_back(point);
        } catch (const std::exception&) {
            continue;  // a line still being written when the run stopped
        }
    }
    if (runs.empty()) throw std::runtime_error(path + " has no robot's DIDDY_GROUND_TRUTH line");
    return runs;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"diddy-fleet-picture: a fleet run's true routes on its map, as a PNG"};
    std::string map_path, trace_path, output;
    int scale = 4;
    app.add_option("--map", map_path, "the map's YAML (e.g. maps/warehouse.yaml)")->required();
    app.add_option("--trace", trace_path, "the CSV diddy-trace --all-robots wrote")->required();
    app.add_option("--output", output, "the PNG to write")->required();
    app.add_option("--scale", scale, "image pixels per map cell (default 4)")->check(CLI::Range(1, 16));
    CLI11_PARSE(app, argc, argv);
    try {
        const diddy::map::OccupancyGrid grid = diddy::map::load_map(map_path);
        std::vector<PictureRun> pictured;
        std::size_t index = 0;
        for (auto& [robot, run] : read_trace(trace_path)) {
            run.colour = kPalette[index % kPalette.size()];
            run.goal = {run.route.back().x, run.route.back().y};  // where it stood at the end
            run.arrived = true;
            std::cout << robot << ": " << run.route.size() << " positions, " << run.contacts.size()
                      << " contacts, colour " << index % kPalette.size() << "\n";
            pictured.push_back(std::move(run));
            ++index;
        }
        diddy::navigation::write_route_picture(grid, pictured, output, scale);
        std::cout << "wrote " << output << "\n";
    } catch (const std::exception& error) {  // a map that does not load, a trace that does not read
        std::cerr << "diddy-fleet-picture: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
