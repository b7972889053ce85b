#include "route_arrival_line.hpp"

#include "bench_setup.hpp"

#include <regex>
#include <sstream>

namespace diddy::bench {

namespace {

const char* const kShape = "\"arrived at WHAT in S s of robot time (W s wall)\"";

}  // namespace

RouteArrival parse_route_arrival(const std::string& output) {
    std::istringstream lines(output);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.rfind("arrived at ", 0) != 0) continue;
        static const std::regex shape(R"(^arrived at .+ in ([0-9]+(\.[0-9]+)?) s of robot time \(([0-9]+(\.[0-9]+)?) s wall\)$)");
        std::smatch found;
        if (!std::regex_match(line, found, shape)) {
            throw BenchError("the arrival line \"" + line + "\" is not " + kShape);
        }
        return RouteArrival{std::stod(found[1].str()), std::stod(found[3].str())};
    }
    throw BenchError(std::string("no arrival line (") + kShape + "): the route did not arrive");
}

}  // namespace diddy::bench
