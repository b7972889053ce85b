#include "output.hpp"

#include "lifecycle.hpp"

#include <chrono>
#include <ctime>
#include <iomanip>
#include <sstream>

namespace diddy::ctl {

namespace {

int64_t now_utime() {
    using namespace std::chrono;
    return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

// "3 s", "4 min", "2 h": how long a component has been in its state.
std::string age(int64_t since_utime) {
    const int64_t seconds = std::max<int64_t>(0, (now_utime() - since_utime) / 1000000);
    if (seconds < 120) return std::to_string(seconds) + " s";
    if (seconds < 7200) return std::to_string(seconds / 60) + " min";
    return std::to_string(seconds / 3600) + " h";
}

std::string local_time(int64_t utime) {
    const std::time_t seconds = static_cast<std::time_t>(utime / 1000000);
    std::tm parts{};
    localtime_r(&seconds, &parts);
    std::ostringstream text;
    text << std::put_time(&parts, "%Y-%m-%d %H:%M:%S");
    return text.str();
}

}  // namespace

const char* state_name(int8_t state) { return host::to_string(static_cast<host::State>(state)); }

nlohmann::json to_json(const diddy::host_status_t& host) {
    nlohmann::json components = nlohmann::json::array();
    for (const auto& component : host.components) {
        components.push_back({{"name", component.name},
                              {"path", component.path},
                              {"version", component.version},
                              {"state", state_name(component.state)},
                              {"error", component.error},
                              {"since_utime", component.since_utime}});
    }
    return {{"host", host.host}, {"pid", host.pid}, {"utime", host.utime}, {"components", components}};
}

nlohmann::json to_json(const diddy::host_reply_t& reply) {
    return {{"host", reply.host}, {"ok", reply.ok}, {"message", reply.message}, {"request_id", reply.request_id}};
}

void print_list(std::ostream& out, const std::map<std::string, diddy::host_status_t>& hosts) {
    std::size_t host_width = 4, name_width = 9, version_width = 7;
    for (const auto& [name, host] : hosts) {
        host_width = std::max(host_width, name.size());
        for (const auto& component : host.components) {
            name_width = std::max(name_width, component.name.size());
            version_width = std::max(version_width, component.version.size());
        }
    }
    auto row = [&](const std::string& host, const std::string& name, const std::string& state,
                   const std::string& version, const std::string& since, const std::string& path) {
        out << std::left << std::setw(static_cast<int>(host_width) + 2) << host << std::setw(static_cast<int>(name_width) + 2)
            << name << std::setw(13) << state << std::setw(static_cast<int>(version_width) + 2) << version
            << std::setw(8) << since << path << "\n";
    };
    row("HOST", "COMPONENT", "STATE", "VERSION", "SINCE", "PATH");
    for (const auto& [name, host] : hosts) {
        if (host.components.empty()) {
            row(name, "-", "-", "-", "-", "(no components)");
        }
        for (const auto& component : host.components) {
            row(name, component.name, state_name(component.state), component.version, age(component.since_utime),
                component.path);
            if (!component.error.empty()) {
                out << "    " << component.name << ": " << component.error << "\n";
            }
        }
    }
}

void print_status(std::ostream& out, const std::map<std::string, diddy::host_status_t>& hosts,
                  const std::string& only) {
    for (const auto& [name, host] : hosts) {
        if (only.empty()) {
            out << "host " << name << " (pid " << host.pid << "), " << host.n_components << " components\n";
        }
        for (const auto& component : host.components) {
            if (!only.empty() && component.name != only) continue;
            out << (only.empty() ? "  " : "") << component.name << "\n";
            const std::string indent = only.empty() ? "    " : "  ";
            out << indent << "host:    " << name << "\n"
                << indent << "state:   " << state_name(component.state) << " since " << local_time(component.since_utime)
                << " (" << age(component.since_utime) << ")\n"
                << indent << "version: " << component.version << "\n"
                << indent << "path:    " << component.path << "\n"
                << indent << "error:   " << (component.error.empty() ? "none" : component.error) << "\n";
        }
    }
}

}  // namespace diddy::ctl
