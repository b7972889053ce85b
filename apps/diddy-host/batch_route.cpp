#include "batch_route.hpp"

#include "route_commands.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace diddy::host {

namespace {

// In one process every pathfinder answers within microseconds of the first: no 100 ms wait
// for answers from other machines.
constexpr auto kGatherInProcess = std::chrono::milliseconds(5);
constexpr auto kRequestTimeout = std::chrono::seconds(10);

ctl::RouteRequest waypoint_request(const BatchRoute& route, std::size_t index) {
    const auto& points = route.batch.route;
    ctl::RouteRequest request;
    request.x = points[index].x;
    request.y = points[index].y;
    request.append = index > 0;
    request.arrival = index + 1 == points.size();  // goto --wait for the last
    request.within = route.batch.within;
    request.within_robot = route.batch.within_robot;
    request.gather = kGatherInProcess;
    request.json = route.json;
    request.print_when_taken = !route.json;  // --json: one report, the last waypoint's
    return request;
}

}  // namespace

int run_batch_route(runtime::Bus& bus, host_client::HostClient& client, const BatchRoute& route) {
    const std::size_t last = route.batch.route.size() - 1;
    for (std::size_t i = 0; i < last; ++i) {
        if (const int code = ctl::run_route_command(bus, client, waypoint_request(route, i)); code != 0) return code;
    }
    ctl::RouteRequest request = waypoint_request(route, last);
    bool started = false;
    // The simulator starts once the whole route is taken: its first step then comes after the
    // goto in every run, and each run of a config is the same run.
    request.once_taken = [&]() -> std::string {
        if (route.loaded.empty()) return "";
        const auto reply = client.request(route.host, "start", route.loaded.back(), "", kRequestTimeout);
        started = reply && reply->ok;
        if (started) return "";
        return "the batch run could not start " + route.loaded.back() + " after its goto: " +
               (reply ? reply->message : std::string("the host did not answer"));
    };
    const int code = ctl::run_route_command(bus, client, request);
    // The simulator stops here rather than at the host's shut-down, which comes after the
    // report and the event log's flush: no robot time is simulated for nobody.
    if (started) {
        const auto reply = client.request(route.host, "stop", route.loaded.back(), "", kRequestTimeout);
        if (!reply || !reply->ok) {
            spdlog::warn("batch run: could not stop {} at the route's end ({}); the host's shut-down stops it",
                         route.loaded.back(), reply ? reply->message : std::string("the host did not answer"));
        }
    }
    return code;
}

}  // namespace diddy::host
