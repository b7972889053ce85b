#include "lane_file.hpp"

#include "costmap.hpp"
#include "lane_error.hpp"
#include "lane_routes.hpp"
#include "map_error.hpp"
#include "map_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <set>

namespace diddy::traffic {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& why) { throw LaneError(source + ": " + why); }

void only_keys(const std::string& source, const toml::table& table, const std::string& where,
               const std::set<std::string>& known) {
    for (const auto& [key, value] : table) {
        if (!known.contains(std::string(key.str()))) {
            std::string list;
            for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
            fail(source, fmt::format("{}unknown key \"{}\": the keys are {}", where, key.str(), list));
        }
    }
}

std::pair<double, double> point_of(const std::string& source, const toml::node& node, const std::string& where) {
    const auto* pair = node.as_array();
    if (!pair || pair->size() != 2 || !(*pair)[0].is_number() || !(*pair)[1].is_number()) {
        fail(source, where + " must be a point [x, y] in metres, e.g. [3.35, 1.70]");
    }
    return {(*pair)[0].value<double>().value(), (*pair)[1].value<double>().value()};
}

std::string text_of(const std::string& source, const toml::table& table, const std::string& key,
                    const std::string& where) {
    const auto value = table[key].value<std::string>();
    if (!value || value->empty()) fail(source, where + " needs " + key + " = \"...\"");
    return *value;
}

// Refused here rather than left to toml++ ("File could not be opened for reading", at line 0), so
// that every reader (simulator, traffic, dispatcher, panel) says it the same way. A relative path
// read by a host started in another folder is the usual cause: name the folder it was looked for in.
void check_exists(const std::filesystem::path& file, const std::string& source) {
    std::error_code error;
    if (std::filesystem::exists(file, error)) return;
    if (error) fail(source, "cannot be read (" + error.message() + "); check the path and its folders' permissions");
    const std::string where =
        file.is_absolute() ? "" : " in the working directory " + std::filesystem::current_path(error).string();
    fail(source, "no such file" + where + "; give the lane drawing's path, relative to the working directory or "
                 "absolute (maps/warehouse.lanes.toml is the shipped warehouse's)");
}

}  // namespace

LaneDrawing read_lane_drawing(const std::filesystem::path& file) {
    LaneDrawing drawing;
    drawing.source = file.string();
    check_exists(file, drawing.source);
    toml::table root;
    try {
        root = toml::parse_file(file.string());
    } catch (const toml::parse_error& error) {
        const auto& where = error.source().begin;
        fail(drawing.source, fmt::format("line {}, column {}: {}", where.line, where.column, error.description()));
    }
    only_keys(drawing.source, root, "", {"map", "spacing_m", "separation_m", "lanes", "places"});
    if (const auto* map = root.get("map")) {
        if (!map->is_string()) fail(drawing.source, "map must be a file name in quotes, e.g. map = \"warehouse.yaml\"");
        drawing.map = map->value<std::string>().value();
    }
    for (const auto& [key, value] : {std::pair{"spacing_m", &drawing.spacing_m}, {"separation_m", &drawing.separation_m}}) {
        if (const auto* node = root.get(key)) {
            if (!node->is_number() || !(node->value<double>().value() > 0.0) || node->value<double>().value() > 10.0) {
                fail(drawing.source, std::string(key) + " must be a number of metres above 0 and at most 10, e.g. " +
                                         key + " = 0.45");
            }
            *value = node->value<double>().value();
        }
    }
    const auto* lanes = root["lanes"].as_array();
    if (!lanes) fail(drawing.source, "no [[lanes]]: draw each lane as [[lanes]] with a name and points");
    for (std::size_t i = 0; i < lanes->size(); ++i) {
        const auto* table = (*lanes)[i].as_table();
        const std::string where = fmt::format("[[lanes]] number {}: ", i + 1);
        if (!table) fail(drawing.source, where + "must be a table");
        only_keys(drawing.source, *table, where, {"name", "points"});
        LaneDrawing::Lane lane;
        lane.name = text_of(drawing.source, *table, "name", where);
        const auto* points = (*table)["points"].as_array();
        if (!points) fail(drawing.source, where + "needs points = [[x, y], ...] in driving order");
        for (std::size_t k = 0; k < points->size(); ++k) {
            lane.points.push_back(point_of(drawing.source, (*points)[k], fmt::format("lane {} point {}", lane.name, k + 1)));
        }
        drawing.lanes.push_back(std::move(lane));
    }
    if (const auto* places = root["places"].as_array()) {
        for (std::size_t i = 0; i < places->size(); ++i) {
            const auto* table = (*places)[i].as_table();
            const std::string where = fmt::format("[[places]] number {}: ", i + 1);
            if (!table) fail(drawing.source, where + "must be a table");
            only_keys(drawing.source, *table, where, {"name", "kind", "at"});
            LaneDrawing::Place place;
            place.name = text_of(drawing.source, *table, "name", where);
            place.kind = text_of(drawing.source, *table, "kind", where);
            if (!(*table)["at"]) fail(drawing.source, where + "needs at = [x, y]");
            std::tie(place.x, place.y) = point_of(drawing.source, *(*table)["at"].node(), "place " + place.name + " at");
            drawing.places.push_back(std::move(place));
        }
    }
    return drawing;
}

LoadedLanes load_lanes(const std::filesystem::path& file) {
    const LaneDrawing drawing = read_lane_drawing(file);
    LoadedLanes loaded;
    loaded.graph = build_lane_graph(drawing);
    const LaneGraph& graph = loaded.graph;
    if (const auto cut_off = not_strongly_connected(graph); !cut_off.empty()) {
        int worst = cut_off.front();  // a dead end says most: name one when there is one
        for (int index : cut_off) {
            if (graph.node(index).next.empty() || graph.node(index).previous.empty()) {
                worst = index;
                break;
            }
        }
        const LaneNode& node = graph.node(worst);
        fail(drawing.source, fmt::format("node {} at ({:.2f}, {:.2f}) {} (and {} more): every node must reach every "
                                         "other, or a robot sent there could never leave; join its lane to the others",
                                         node.name, node.x, node.y,
                                         node.next.empty()       ? "leads nowhere"
                                         : node.previous.empty() ? "cannot be reached"
                                                                 : "is cut off from the rest",
                                         cut_off.size() - 1));
    }
    loaded.deadlock_free_up_to = std::max(0, fewest_stops_on_a_cycle(graph) - 1);
    if (drawing.map.empty()) return loaded;
    const std::filesystem::path map_file = file.parent_path() / drawing.map;
    loaded.map = map_file.string();
    planning::Costmap costmap = [&] {
        try {
            return planning::Costmap(map::load_map(map_file), map::Footprint{0.24, 0.20});
        } catch (const map::MapError& error) {
            fail(drawing.source, "map = \"" + drawing.map + "\": " + error.what());
        }
    }();
    for (const LaneNode& node : graph.nodes()) {
        for (int next_index : node.next) {
            const LaneNode& next = graph.node(next_index);
            const double length = std::hypot(next.x - node.x, next.y - node.y);
            const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.02)));
            for (int i = 0; i <= steps; ++i) {
                const double t = static_cast<double>(i) / steps;
                const map::WorldPoint at{node.x + t * (next.x - node.x), node.y + t * (next.y - node.y)};
                if (costmap.lethal_at(at)) {
                    fail(drawing.source,
                         fmt::format("the lane from {} to {} passes ({:.2f}, {:.2f}), nearer a wall of {} than the "
                                     "robot's centre may come ({:.3f} m): move the lane away from the wall",
                                     node.name, next.name, at.x, at.y, drawing.map, costmap.lethal_radius_m()));
                }
            }
        }
    }
    return loaded;
}

}  // namespace diddy::traffic
