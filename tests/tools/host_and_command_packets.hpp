#pragma once
// The kinds aimed at the robot's own services: bad-names at the component hosts, impossible
// GOTOs at the pathfinders. They are meant to be refused; the end-to-end test that sends them
// needs the robot running afterwards, so no packet on DIDDY_HOST_REQUEST may stop, reload,
// uninstall, start or install a component by a name that could be real (see harmless()).

#include "packet_basics.hpp"

#include "diddy/wire_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bus_fuzzer {

inline const std::vector<std::string>& hostile_component_names() {
    static const std::vector<std::string> names = {std::string(10000, 'x'), ".", "..", "../x"};
    return names;
}

// Paths no host can install from: a device that never ends, a text file, directories, and
// the FIFO of --fifo (opening it blocks until someone writes).
inline std::vector<std::string> hostile_install_paths(const Settings& settings) {
    std::vector<std::string> paths = {"/dev/zero", "/etc/passwd", "/usr/lib", "/tmp"};
    if (!settings.fifo_path.empty()) {
        paths.push_back(settings.fifo_path);
    }
    return paths;
}

inline Made bad_names(Random& random, const Settings& settings) {
    diddy::host_request_t request{};
    request.utime = static_cast<std::int64_t>(between(random, 0, std::numeric_limits<std::int64_t>::max()));
    request.request_id = static_cast<std::int64_t>(between(random, 1, std::numeric_limits<std::int64_t>::max()));
    request.host = "";  // every host
    request.verb = one_of<std::string>(random, {"install", "start", "stop", "reload", "uninstall"});
    std::vector<std::string> names = hostile_component_names();
    if (request.verb == "install") {
        names.push_back("");  // install: the name may be left to the host
    }
    request.component = one_of(random, names);
    request.path = one_of(random, hostile_install_paths(settings));
    return Made::packet(test::wire::encoded(request));
}

inline Made impossible_gotos(Random& random) {
    // Far outside any arena, or not a number at all.
    const std::vector<double> coordinates = {std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY,
                                             1e9, -1e9, 1e308, -1e308};
    diddy::command_t command{};
    command.utime = static_cast<std::int64_t>(between(random, 0, std::numeric_limits<std::int64_t>::max()));
    command.action = one_of<std::int8_t>(random, {diddy::command_t::GOTO, diddy::command_t::APPEND});
    command.x = one_of(random, coordinates);
    command.y = one_of(random, coordinates);
    command.request_id = static_cast<std::int64_t>(between(random, 1, std::numeric_limits<std::int64_t>::max()));
    return Made::packet(test::wire::encoded(command));
}

// False for a packet that a host could read as a request to change a component that may be
// real. A host may use LCM's own decode, which ignores trailing bytes: so any well-formed
// start of the packet counts. (Not LCM's decode itself here: a string length of INT32_MIN makes
// it copy 2 GB from the packet.) Every packet for DIDDY_HOST_REQUEST passes through here.
inline bool harmless(const Bytes& packet, const Settings& settings) {
    diddy::host_request_t request{};
    std::size_t size = 0;
    while (size <= packet.size() && !diddy::wire::well_formed<diddy::host_request_t>(packet.data(), size)) {
        ++size;
    }
    if (size > packet.size() || !diddy::wire::decode(packet.data(), size, request)) {
        return true;
    }
    const auto& names = hostile_component_names();
    const bool hostile_name = std::find(names.begin(), names.end(), request.component) != names.end();
    if (request.verb == "install") {
        const auto paths = hostile_install_paths(settings);
        return std::find(paths.begin(), paths.end(), request.path) != paths.end();
    }
    const bool changes_a_component = request.verb == "start" || request.verb == "stop" ||
                                     request.verb == "reload" || request.verb == "uninstall";
    return !changes_a_component || hostile_name;
}

}  // namespace bus_fuzzer
