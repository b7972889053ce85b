#include "lane_routes.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <queue>

namespace diddy::traffic {

std::optional<LaneRoute> shortest_route(const LaneGraph& graph, int from, int to,
                                        const std::function<bool(int)>& closed) {
    const int n = graph.size();
    std::vector<double> best(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    std::vector<int> came_from(static_cast<std::size_t>(n), -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    best[static_cast<std::size_t>(from)] = 0.0;
    open.push({0.0, from});
    while (!open.empty()) {
        const auto [cost, node] = open.top();
        open.pop();
        if (cost > best[static_cast<std::size_t>(node)]) continue;
        if (node == to) break;
        for (int next : graph.node(node).next) {
            if (closed && closed(next)) continue;
            const double through = cost + graph.distance(node, next);
            if (through < best[static_cast<std::size_t>(next)]) {
                best[static_cast<std::size_t>(next)] = through;
                came_from[static_cast<std::size_t>(next)] = node;
                open.push({through, next});
            }
        }
    }
    if (from != to && came_from[static_cast<std::size_t>(to)] < 0) return std::nullopt;
    LaneRoute route;
    route.length_m = best[static_cast<std::size_t>(to)];
    for (int node = to; node != from; node = came_from[static_cast<std::size_t>(node)]) route.nodes.push_back(node);
    route.nodes.push_back(from);
    std::reverse(route.nodes.begin(), route.nodes.end());
    return route;
}

namespace {

std::vector<bool> reached_from(const LaneGraph& graph, int start, bool forward) {
    std::vector<bool> seen(static_cast<std::size_t>(graph.size()));
    std::deque<int> queue{start};
    seen[static_cast<std::size_t>(start)] = true;
    while (!queue.empty()) {
        const int node = queue.front();
        queue.pop_front();
        for (int other : forward ? graph.node(node).next : graph.node(node).previous) {
            if (!seen[static_cast<std::size_t>(other)]) {
                seen[static_cast<std::size_t>(other)] = true;
                queue.push_back(other);
            }
        }
    }
    return seen;
}

}  // namespace

std::vector<int> not_strongly_connected(const LaneGraph& graph) {
    std::vector<int> cut_off;
    if (graph.size() == 0) return cut_off;
    const auto forward = reached_from(graph, 0, true);
    const auto backward = reached_from(graph, 0, false);
    for (int i = 0; i < graph.size(); ++i) {
        if (!forward[static_cast<std::size_t>(i)] || !backward[static_cast<std::size_t>(i)]) cut_off.push_back(i);
    }
    return cut_off;
}

int fewest_stops_on_a_cycle(const LaneGraph& graph) {
    // From each stop node, a 0-1 search (entering a stop node costs 1) back to itself.
    const int n = graph.size();
    int fewest = std::numeric_limits<int>::max();
    for (int start = 0; start < n; ++start) {
        if (graph.node(start).box) continue;
        std::vector<int> cost(static_cast<std::size_t>(n), std::numeric_limits<int>::max());
        std::deque<int> queue{start};
        cost[static_cast<std::size_t>(start)] = 0;
        while (!queue.empty()) {
            const int node = queue.front();
            queue.pop_front();
            for (int next : graph.node(node).next) {
                const int step = graph.node(next).box ? 0 : 1;
                if (next == start) {
                    fewest = std::min(fewest, cost[static_cast<std::size_t>(node)] + 1);
                    continue;
                }
                const int through = cost[static_cast<std::size_t>(node)] + step;
                if (through < cost[static_cast<std::size_t>(next)]) {
                    cost[static_cast<std::size_t>(next)] = through;
                    step == 0 ? queue.push_front(next) : queue.push_back(next);
                }
            }
        }
    }
    return fewest == std::numeric_limits<int>::max() ? 0 : fewest;
}

}  // namespace diddy::traffic
