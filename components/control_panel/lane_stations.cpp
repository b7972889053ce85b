#include "lane_stations.hpp"

#include "lane_file.hpp"

namespace diddy::panel {

namespace {

const std::vector<LanePlace> kNoPlaces;

}  // namespace

void LaneStations::on_lanes_named(const std::string& file) {
    file_ = file;
    if (file.empty() || files_.count(file) != 0) return;
    LanesFile& read = files_[file];
    try {
        for (const auto& place : traffic::read_lane_drawing(file).places) {
            read.places.push_back({place.name, place.kind, place.x, place.y});
        }
    } catch (const std::exception& error) {
        // A missing file's error names the working directory it was looked for in (read_lane_drawing).
        read.problem = "cannot read the lane graph " + file + " that traffic names (" + error.what() +
                       "): start the panel's host where traffic's is started, or type the stations' names";
    }
}

const std::vector<LanePlace>& LaneStations::places() const {
    const auto found = files_.find(file_);
    return found == files_.end() ? kNoPlaces : found->second.places;
}

std::vector<std::string> LaneStations::stations() const {
    std::vector<std::string> names;
    for (const LanePlace& place : places()) {
        if (place.kind == "station") names.push_back(place.name);
    }
    return names;
}

nlohmann::json LaneStations::to_json() const {
    nlohmann::json places = nlohmann::json::array();
    for (const LanePlace& place : this->places()) {
        places.push_back({{"name", place.name}, {"kind", place.kind}, {"x", place.x}, {"y", place.y}});
    }
    const auto found = files_.find(file_);
    return {{"lanes", file_}, {"problem", found == files_.end() ? "" : found->second.problem}, {"places", places}};
}

}  // namespace diddy::panel
