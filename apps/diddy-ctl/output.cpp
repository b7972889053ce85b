#include "output.hpp"

#include "component_json.hpp"
#include "program_name.hpp"
#include "wall_clock.hpp"

#include <diddy/component_states.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <sstream>

namespace diddy::ctl {

namespace {

using diddy::component_state_name;
using host_client::component_json;
using host_client::refusals_json;

// "3 s", "4 min", "2 h": how long ago a wall-clock utime was.
std::string age(int64_t since_utime) {
    const int64_t seconds = std::max<int64_t>(0, (runtime::wall_utime() - since_utime) / 1000000);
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

std::string refusal_text(const channel_refusals_t& refused) {
    std::string text = "refused on " + refused.channel + ": ";
    if (refused.malformed > 0) text += std::to_string(refused.malformed) + " malformed";
    if (refused.malformed > 0 && refused.implausible > 0) text += ", ";
    if (refused.implausible > 0) text += std::to_string(refused.implausible) + " implausible";
    return text + "; last: " + refused.last;
}

// The ISOLATED column: "-" in the host's process; "pid 4431", or "no child" between a crash
// and its restart; ", restarts 2" after crashes, so that a component that keeps crashing shows.
std::string isolation_cell(const component_status_t& component) {
    if (!component.isolated) return "-";
    std::string text = component.child_pid > 0 ? "pid " + std::to_string(component.child_pid) : "no child";
    if (component.restarts > 0) text += ", restarts " + std::to_string(component.restarts);
    return text;
}

// status: "yes (child host pid 4431), restarts 2" or "no".
std::string isolation_text(const component_status_t& component) {
    if (!component.isolated) return "no";
    const std::string child = component.child_pid > 0 ? "child host pid " + std::to_string(component.child_pid)
                                                      : "no child host runs now";
    return "yes (" + child + "), restarts: " + std::to_string(component.restarts);
}

nlohmann::json dbwriter_json(const dbwriter_status_t& writer) {
    return {{"kind", "dbwriter"},
            {"name", writer.name},
            {"pid", writer.pid},
            {"database", writer.database},
            {"whiteboard_id", writer.whiteboard_id},
            {"measurements", writer.measurements},
            {"rate_per_s", writer.rate},
            {"lost_total", writer.lost_total},
            {"dropped", writer.dropped},
            {"last_measurement_id", writer.last_measurement_id},
            {"last_commit_wall_utime", writer.last_commit_utime},
            {"deleted", writer.deleted},
            {"keep_rows", writer.keep_rows},
            {"keep_seconds", writer.keep_seconds},
            {"refused", refusals_json(writer.refused)},
            {"components", nlohmann::json::array()}};
}

std::string last_commit_text(const dbwriter_status_t& writer) {
    if (writer.last_commit_utime <= 0) return "none yet";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s ago", (runtime::wall_utime() - writer.last_commit_utime) / 1e6);
    return text;
}

std::string rate_text(double rate) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f/s", rate);
    return text;
}

std::string retention_text(const dbwriter_status_t& writer) {
    std::vector<std::string> kept;
    if (writer.keep_rows > 0) kept.push_back("the newest " + std::to_string(writer.keep_rows) + " rows");
    if (writer.keep_seconds > 0) kept.push_back("the last " + std::to_string(writer.keep_seconds) + " s");
    if (kept.empty()) return "keeps everything";
    std::string text = "keep " + kept.front();
    if (kept.size() > 1) text += " and " + kept.back();
    return text + ", deleted " + std::to_string(writer.deleted);
}

void print_writers(std::ostream& out, const host_client::BusDirectory& directory) {
    if (directory.dbwriters.empty()) return;
    std::size_t name_width = 6, database_width = 8;
    for (const auto& [name, writer] : directory.dbwriters) {
        name_width = std::max(name_width, name.size());
        database_width = std::max(database_width, writer.database.size());
    }
    auto row = [&](const std::string& name, const std::string& database, const std::string& rows,
                   const std::string& rate, const std::string& lost, const std::string& last) {
        out << std::left << std::setw(static_cast<int>(name_width) + 2) << name
            << std::setw(static_cast<int>(database_width) + 2) << database << std::setw(12) << rows << std::setw(11)
            << rate << std::setw(8) << lost << last << "\n";
    };
    out << "\n";
    row("WRITER", "DATABASE", "WRITTEN", "RATE", "LOST", "LAST COMMIT");
    for (const auto& [name, writer] : directory.dbwriters) {
        row(name, writer.database, std::to_string(writer.measurements), rate_text(writer.rate),
            std::to_string(writer.lost_total), last_commit_text(writer));
        for (const auto& refused : writer.refused) out << "    " << name << ": " << refusal_text(refused) << "\n";
    }
}

}  // namespace

nlohmann::json to_json(const host_client::BusDirectory& directory, const std::string& only) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& [name, host] : directory.hosts) {
        nlohmann::json components = nlohmann::json::array();
        for (const auto& component : host.components) {
            if (only.empty() || component.name == only) components.push_back(component_json(component));
        }
        all.push_back({{"kind", "host"},
                       {"host", host.host},
                       {"pid", host.pid},
                       {"clock", host.sim_time ? "sim" : "wall"},
                       {"utime", host.utime},
                       {"problem", host.problem},
                       {"refused", refusals_json(host.refused)},
                       {"components", components}});
    }
    if (only.empty()) {
        for (const auto& [name, writer] : directory.dbwriters) all.push_back(dbwriter_json(writer));
    }
    return all;
}

nlohmann::json to_json(const host_reply_t& reply) {
    return {{"host", reply.host}, {"ok", reply.ok != 0}, {"message", reply.message}, {"request_id", reply.request_id}};
}

std::string json_text(const nlohmann::json& value) {
    return value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string seconds_text(std::chrono::milliseconds duration) { return fmt::format("{:g} s", duration.count() / 1000.0); }

void say_no_host(std::ostream& out, const std::string& host, const std::string& url, std::chrono::milliseconds timeout) {
    out << program_name() << ": no diddy host " << (host.empty() ? "" : "named '" + host + "' ") << "answered on " << url
        << " within " << seconds_text(timeout) << "; is diddy-host running with the same --lcm-url?\n";
}

void print_list(std::ostream& out, const host_client::BusDirectory& directory, const HardwareStatuses& hardware) {
    std::size_t host_width = 4, name_width = 9, version_width = 7, isolated_width = 8;
    std::size_t robot_width = 0;  // no ROBOT column while no component serves a named robot: the list as before
    for (const auto& [name, host] : directory.hosts) {
        host_width = std::max(host_width, name.size());
        for (const auto& component : host.components) {
            name_width = std::max(name_width, component.name.size());
            if (!component.robot.empty()) robot_width = std::max({robot_width, std::size_t{5}, component.robot.size()});
            version_width = std::max(version_width, component.version.size());
            isolated_width = std::max(isolated_width, isolation_cell(component).size());
        }
    }
    // The path last: it is the longest, and the columns before it stay aligned.
    auto row = [&](const std::string& host, const std::string& name, const std::string& robot,
                   const std::string& state, const std::string& version, const std::string& since,
                   const std::string& isolated, const std::string& path) {
        out << std::left << std::setw(static_cast<int>(host_width) + 2) << host << std::setw(static_cast<int>(name_width) + 2)
            << name;
        if (robot_width > 0) out << std::setw(static_cast<int>(robot_width) + 2) << (robot.empty() ? "-" : robot);
        out << std::setw(13) << state << std::setw(static_cast<int>(version_width) + 2) << version
            << std::setw(8) << since << std::setw(static_cast<int>(isolated_width) + 2) << isolated << path << "\n";
    };
    if (!directory.hosts.empty()) row("HOST", "COMPONENT", "ROBOT", "STATE", "VERSION", "SINCE", "ISOLATED", "PATH");
    for (const auto& [name, host] : directory.hosts) {
        if (host.components.empty()) {
            row(name, "-", "-", "-", "-", "-", "-", "(no components)");
        }
        for (const auto& component : host.components) {
            row(name, component.name, component.robot, component_state_name(component.state), component.version,
                age(component.since_utime), isolation_cell(component), component.path);
            if (auto driver = hardware.find(component.name); driver != hardware.end()) {
                out << "    " << component.name << ": " << hardware_line(driver->second) << "\n";
            }
            for (const std::string* text : {&component.error, &component.problem}) {
                if (!text->empty()) out << "    " << component.name << ": " << *text << "\n";
            }
            if (!component.warning.empty()) out << "    " << component.name << ": warning: " << component.warning << "\n";
            for (const auto& refused : component.refused) {
                out << "    " << component.name << ": " << refusal_text(refused) << "\n";
            }
        }
        if (!host.problem.empty()) out << "    host " << name << ": " << host.problem << "\n";
        for (const auto& refused : host.refused) out << "    host " << name << ": " << refusal_text(refused) << "\n";
    }
    print_writers(out, directory);
}

void print_status(std::ostream& out, const host_client::BusDirectory& directory, const std::string& only,
                  const HardwareStatuses& hardware) {
    for (const auto& [name, host] : directory.hosts) {
        if (only.empty()) {
            out << "host " << name << " (pid " << host.pid << "), " << host.n_components << " components, clock "
                << (host.sim_time ? "simulated (utime " + std::to_string(host.utime) + ")" : std::string("wall"))
                << "\n";
            if (!host.problem.empty()) out << "  problem: " << host.problem << "\n";
            for (const auto& refused : host.refused) out << "  " << refusal_text(refused) << "\n";
        }
        for (const auto& component : host.components) {
            if (!only.empty() && component.name != only) continue;
            out << (only.empty() ? "  " : "") << component.name << "\n";
            const std::string indent = only.empty() ? "    " : "  ";
            auto or_none = [](const std::string& text) { return text.empty() ? std::string("none") : text; };
            out << indent << "host:    " << name << "\n";
            if (!component.robot.empty()) out << indent << "robot:   " << component.robot << "\n";
            out << indent << "state:   " << component_state_name(component.state) << " since "
                << local_time(component.since_utime) << " (" << age(component.since_utime) << ", wall clock)\n"
                << indent << "version: " << component.version << "\n"
                << indent << "path:    " << component.path << "\n"
                << indent << "isolated: " << isolation_text(component) << "\n"
                << indent << "error:   " << or_none(component.error) << "\n"
                << indent << "problem: " << or_none(component.problem) << "\n"
                << indent << "warning: " << or_none(component.warning) << "\n";
            if (component.dropped > 0) {
                out << indent << "dropped: " << component.dropped
                    << " messages: its queue was full (the component is slower than its input)\n";
            }
            if (auto driver = hardware.find(component.name); driver != hardware.end()) {
                print_hardware(out, driver->second, indent);
            }
            for (const auto& refused : component.refused) out << indent << refusal_text(refused) << "\n";
        }
    }
    if (!only.empty()) return;
    for (const auto& [name, writer] : directory.dbwriters) {
        out << "dbwriter " << name << " (pid " << writer.pid << ")\n"
            << "  database:     " << writer.database << " (whiteboard " << writer.whiteboard_id << ")\n"
            << "  written:      " << writer.measurements << " measurements, " << rate_text(writer.rate) << "\n"
            << "  lost:         " << writer.lost_total << " (seq gaps), dropped " << writer.dropped << "\n"
            << "  last commit:  " << last_commit_text(writer) << ", id " << writer.last_measurement_id << "\n"
            << "  retention:    " << retention_text(writer) << "\n";
        for (const auto& refused : writer.refused) out << "  " << refusal_text(refused) << "\n";
    }
}

}  // namespace diddy::ctl
