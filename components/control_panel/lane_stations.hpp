#pragma once
// The places of the fleet's lane graph, for the page's task form and the map: the lanes file the
// traffic component names (traffic_status_t.lanes), read with core/traffic's reader relative to
// the host's working directory, once per name. A file that cannot be read is said, never a
// crash: the form then takes any name typed, and the dispatcher says which are stations.

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace diddy::panel {

struct LanePlace {
    std::string name;
    std::string kind;  // "station", "parking" or "charger"
    double x = 0.0;
    double y = 0.0;
};

class LaneStations {
public:
    // The traffic component's lanes file ("" before one is heard); each name is read once.
    void on_lanes_named(const std::string& file);

    const std::string& file() const { return file_; }
    // The places of the named file; empty before one is named or when it cannot be read.
    const std::vector<LanePlace>& places() const;
    // The stations' names (the places a task may name), in the file's order.
    std::vector<std::string> stations() const;
    // {"lanes", "problem", "places": [{"name", "kind", "x", "y"}]}.
    nlohmann::json to_json() const;

private:
    struct LanesFile {
        std::vector<LanePlace> places;
        std::string problem;  // why it could not be read, with the fix
    };
    std::map<std::string, LanesFile> files_;  // by name: read once
    std::string file_;
};

}  // namespace diddy::panel
