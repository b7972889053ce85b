#include "lane_graph.hpp"

#include "lane_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace diddy::traffic {

namespace {

constexpr double same_point_m = 0.005;  // two points this near are one node

std::string point_text(double x, double y) { return fmt::format("({:.2f}, {:.2f})", x, y); }

// Whether segments ab and cd cross or touch at a point that is not an end they share.
bool cross_between_ends(const LaneNode& a, const LaneNode& b, const LaneNode& c, const LaneNode& d, double* x,
                        double* y) {
    const double rx = b.x - a.x, ry = b.y - a.y, sx = d.x - c.x, sy = d.y - c.y;
    const double denominator = rx * sy - ry * sx;
    if (std::abs(denominator) < 1e-12) return false;  // parallel: an overlap is caught as a shared node
    const double t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / denominator;
    const double u = ((c.x - a.x) * ry - (c.y - a.y) * rx) / denominator;
    const double end = 1e-6;
    if (t < -end || t > 1 + end || u < -end || u > 1 + end) return false;
    *x = a.x + t * rx;
    *y = a.y + t * ry;
    const bool at_end_of_ab = t < end || t > 1 - end;
    const bool at_end_of_cd = u < end || u > 1 - end;
    return !(at_end_of_ab && at_end_of_cd);
}

class Builder {
public:
    explicit Builder(const LaneDrawing& drawing) : drawing_(drawing) {}

    LaneGraph build() {
        if (!(drawing_.spacing_m > 0.0) || !(drawing_.separation_m > 0.0)) {
            fail("spacing_m and separation_m must be above 0");
        }
        if (drawing_.lanes.empty()) fail("no [[lanes]]: draw at least one lane");
        for (const auto& lane : drawing_.lanes) add_lane(lane);
        check_crossings();
        for (const auto& place : drawing_.places) name_place(place);
        find_conflicts_and_boxes();
        for (const auto& place : drawing_.places) {
            const LaneNode& node = nodes_[static_cast<std::size_t>(*node_at(place.x, place.y))];
            if (node.box) {
                fail(fmt::format("place {} at {} is at a fork, a merge or a crossing, or nearer one than "
                                 "separation_m {}: no robot may stop there; move it along its lane",
                                 place.name, point_text(place.x, place.y), drawing_.separation_m));
            }
        }
        return LaneGraph(std::move(nodes_), drawing_.separation_m, drawing_.source);
    }

private:
    [[noreturn]] void fail(const std::string& why) const { throw LaneError(drawing_.source + ": " + why); }

    std::optional<int> node_at(double x, double y) const {
        for (std::size_t i = 0; i < nodes_.size(); ++i) {
            if (std::hypot(nodes_[i].x - x, nodes_[i].y - y) <= same_point_m) return static_cast<int>(i);
        }
        return std::nullopt;
    }

    int node_for(double x, double y, const std::string& name) {
        if (auto existing = node_at(x, y)) return *existing;
        LaneNode node;
        node.name = name;
        node.x = x;
        node.y = y;
        nodes_.push_back(std::move(node));
        return static_cast<int>(nodes_.size()) - 1;
    }

    void link(int from, int to, const std::string& lane) {
        if (from == to) return;
        auto& next = nodes_[static_cast<std::size_t>(from)].next;
        if (std::find(next.begin(), next.end(), to) != next.end()) return;
        const auto& back = nodes_[static_cast<std::size_t>(to)].next;
        if (std::find(back.begin(), back.end(), from) != back.end()) {
            const LaneNode& a = nodes_[static_cast<std::size_t>(from)];
            const LaneNode& b = nodes_[static_cast<std::size_t>(to)];
            fail(fmt::format("lane {} runs from {} to {}, and another lane the other way: a lane is one-way "
                             "(two robots meeting head to head in it could never pass); draw a second lane "
                             "beside it, at least separation_m apart",
                             lane, point_text(a.x, a.y), point_text(b.x, b.y)));
        }
        next.push_back(to);
        nodes_[static_cast<std::size_t>(to)].previous.push_back(from);
        segments_.push_back({from, to});
    }

    void add_lane(const LaneDrawing::Lane& lane) {
        if (lane.points.size() < 2) fail("lane " + lane.name + " has fewer than two points: give it [x, y] pairs in driving order");
        int along = 0;
        int previous = node_for(lane.points[0].first, lane.points[0].second, lane.name + "-" + std::to_string(along++));
        for (std::size_t k = 1; k < lane.points.size(); ++k) {
            const auto [x0, y0] = lane.points[k - 1];
            const auto [x1, y1] = lane.points[k];
            const double length = std::hypot(x1 - x0, y1 - y0);
            if (length <= same_point_m) fail("lane " + lane.name + " repeats the point " + point_text(x1, y1));
            const int parts = std::max(1, static_cast<int>(std::floor(length / drawing_.spacing_m + 1e-9)));
            for (int i = 1; i <= parts; ++i) {
                const double t = static_cast<double>(i) / parts;
                const int node = node_for(x0 + t * (x1 - x0), y0 + t * (y1 - y0), lane.name + "-" + std::to_string(along++));
                link(previous, node, lane.name);
                previous = node;
            }
        }
    }

    void check_crossings() const {
        for (std::size_t i = 0; i < segments_.size(); ++i) {
            for (std::size_t j = i + 1; j < segments_.size(); ++j) {
                const auto [a, b] = segments_[i];
                const auto [c, d] = segments_[j];
                double x = 0.0, y = 0.0;
                if (cross_between_ends(nodes_[a], nodes_[b], nodes_[c], nodes_[d], &x, &y)) {
                    fail(fmt::format("the lanes through {} and {} cross at {} without a node there: a crossing "
                                     "must be a point of both lanes (add [{:.2f}, {:.2f}] to both)",
                                     nodes_[a].name, nodes_[c].name, point_text(x, y), x, y));
                }
            }
        }
    }

    void name_place(const LaneDrawing::Place& place) {
        if (place.kind != "station" && place.kind != "parking" && place.kind != "charger") {
            fail("place " + place.name + " has kind \"" + place.kind +
                 "\": use \"station\", \"parking\" or \"charger\"");
        }
        const auto at = node_at(place.x, place.y);
        if (!at) {
            int nearest = 0;
            for (std::size_t i = 1; i < nodes_.size(); ++i) {
                if (std::hypot(nodes_[i].x - place.x, nodes_[i].y - place.y) <
                    std::hypot(nodes_[nearest].x - place.x, nodes_[nearest].y - place.y))
                    nearest = static_cast<int>(i);
            }
            const LaneNode& near = nodes_[static_cast<std::size_t>(nearest)];
            fail(fmt::format("place {} at {} is on no lane's point: the nearest is {} at {}, {:.2f} m away; "
                             "put it at a point of a lane (add the point to the lane)",
                             place.name, point_text(place.x, place.y), near.name, point_text(near.x, near.y),
                             std::hypot(near.x - place.x, near.y - place.y)));
        }
        LaneNode& node = nodes_[static_cast<std::size_t>(*at)];
        for (const LaneNode& other : nodes_) {
            if (other.name == place.name && &other != &node) fail("two places are named " + place.name);
        }
        node.name = place.name;
        node.place = place.kind;
    }

    void find_conflicts_and_boxes() {
        const double separation = drawing_.separation_m - 1e-6;
        for (std::size_t i = 0; i < nodes_.size(); ++i) {
            for (std::size_t j = 0; j < nodes_.size(); ++j) {
                if (i != j && std::hypot(nodes_[i].x - nodes_[j].x, nodes_[i].y - nodes_[j].y) < separation) {
                    nodes_[i].conflicts.push_back(static_cast<int>(j));
                }
            }
        }
        const auto adjacent = [&](const LaneNode& node, int other) {
            return std::find(node.next.begin(), node.next.end(), other) != node.next.end() ||
                   std::find(node.previous.begin(), node.previous.end(), other) != node.previous.end();
        };
        std::vector<bool> junction(nodes_.size());
        for (std::size_t i = 0; i < nodes_.size(); ++i) {
            junction[i] = nodes_[i].next.size() > 1 || nodes_[i].previous.size() > 1;
        }
        for (std::size_t i = 0; i < nodes_.size(); ++i) {
            LaneNode& node = nodes_[i];
            node.box = junction[i];
            for (int other : node.conflicts) {
                if (junction[static_cast<std::size_t>(other)] || !adjacent(node, other)) node.box = true;
            }
        }
    }

    const LaneDrawing& drawing_;
    std::vector<LaneNode> nodes_;
    std::vector<std::pair<int, int>> segments_;
};

}  // namespace

LaneGraph::LaneGraph(std::vector<LaneNode> nodes, double separation_m, std::string source)
    : nodes_(std::move(nodes)), separation_m_(separation_m), source_(std::move(source)) {}

std::optional<int> LaneGraph::find(std::string_view name) const {
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        if (nodes_[i].name == name) return static_cast<int>(i);
    }
    return std::nullopt;
}

std::optional<int> LaneGraph::nearest(double x, double y, bool stop_only) const {
    std::optional<int> best;
    double best_m = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        if (stop_only && nodes_[i].box) continue;
        const double d = std::hypot(nodes_[i].x - x, nodes_[i].y - y);
        if (d < best_m) {
            best_m = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

double LaneGraph::distance(int a, int b) const { return distance_to(a, node(b).x, node(b).y); }

double LaneGraph::distance_to(int index, double x, double y) const {
    return std::hypot(node(index).x - x, node(index).y - y);
}

std::uint64_t LaneGraph::fingerprint() const {
    std::uint64_t hash = 1469598103934665603ull;  // FNV-1a
    const auto mix = [&](std::string_view text) {
        for (unsigned char c : text) {
            hash ^= c;
            hash *= 1099511628211ull;
        }
    };
    mix(fmt::format("separation {:.3f};", separation_m_));
    for (const LaneNode& node : nodes_) {
        mix(node.name);
        mix(fmt::format("{:.3f},{:.3f};", node.x, node.y));
        for (int next : node.next) mix(std::to_string(next) + ",");
    }
    return hash;
}

LaneGraph build_lane_graph(const LaneDrawing& drawing) { return Builder(drawing).build(); }

}  // namespace diddy::traffic
