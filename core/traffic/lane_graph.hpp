#pragma once
// The lane graph (docs/traffic.md): the one-way lanes the robots of a fleet drive on, cut into
// nodes about one robot apart. The traffic component grants each robot the nodes ahead of it,
// and never two robots nodes nearer each other than the graph's separation.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace diddy::traffic {

// How a lane graph is drawn (maps/*.lanes.toml, read by lane_file.hpp): lanes as polylines
// driven in the order of their points, and named places at points of lanes.
struct LaneDrawing {
    struct Lane {
        std::string name;
        std::vector<std::pair<double, double>> points;  // (x, y) m, in driving order
    };
    struct Place {
        std::string name;
        std::string kind;  // "station" (a goal of tasks), "parking" (where an idle robot waits) or "charger"
        double x = 0.0;
        double y = 0.0;
    };
    std::string source;          // the file it was read from, for messages
    std::string map;             // the map it is drawn on ("" when none was named)
    double spacing_m = 0.45;     // nodes along a lane at least this far apart (as near it as fits)
    double separation_m = 0.45;  // no two robots' centres nearer than this
    std::vector<Lane> lanes;
    std::vector<Place> places;
};

struct LaneNode {
    std::string name;   // its place's name, else LANE-K: the K-th node along the lane that drew it
    double x = 0.0;
    double y = 0.0;
    std::vector<int> next;       // the nodes one may drive to from here
    std::vector<int> previous;   // the nodes one drives here from
    std::vector<int> conflicts;  // the other nodes nearer than the separation: never held by two robots
    // A fork, a merge, a crossing, or a node in conflict with one: no robot's stop line is put
    // here, so that a waiting robot never blocks another lane (docs/traffic.md, deadlock).
    bool box = false;
    std::string place;  // "", "station", "parking" or "charger"
};

class LaneGraph {
public:
    LaneGraph() = default;
    LaneGraph(std::vector<LaneNode> nodes, double separation_m, std::string source);

    const std::vector<LaneNode>& nodes() const { return nodes_; }
    const LaneNode& node(int index) const { return nodes_.at(static_cast<std::size_t>(index)); }
    int size() const { return static_cast<int>(nodes_.size()); }
    std::optional<int> find(std::string_view name) const;
    // The node nearest (x, y); among those a robot may stop at, when stop_only.
    std::optional<int> nearest(double x, double y, bool stop_only = false) const;
    double distance(int a, int b) const;
    double distance_to(int node, double x, double y) const;
    double separation_m() const { return separation_m_; }
    const std::string& source() const { return source_; }
    // Of the names and places of every node: a saved state names the graph it was saved on.
    std::uint64_t fingerprint() const;

private:
    std::vector<LaneNode> nodes_;
    double separation_m_ = 0.45;
    std::string source_;
};

// Builds the graph: lanes cut into nodes at least spacing_m apart, a point shared by two lanes
// one node, each place named at its node. Throws LaneError (lane_file.hpp) for a drawing that
// is not a graph a fleet can drive: a lane of fewer than two points, two lanes that cross
// without a shared point, a lane that runs both ways, a place off every lane.
LaneGraph build_lane_graph(const LaneDrawing& drawing);

}  // namespace diddy::traffic
