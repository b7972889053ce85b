#include "calibration_setup.hpp"

#include "drive_control.hpp"
#include "exit_codes.hpp"
#include "output.hpp"
#include "program_name.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <iostream>
#include <unistd.h>

namespace diddy::ctl {

namespace fs = std::filesystem;

std::optional<host_client::BusDirectory> discover_hosts(host_client::HostClient& client, const runtime::Bus& bus,
                                                        const std::string& host, std::chrono::milliseconds timeout,
                                                        int& exit_code) {
    auto directory = client.discover(host, timeout, std::chrono::milliseconds(300));
    if (directory.hosts.empty()) {
        say_no_host(std::cerr, host, bus.url(), timeout);
        exit_code = kNoAnswer;
        return std::nullopt;
    }
    return directory;
}

std::optional<FoundInstance> find_robot(const host_client::BusDirectory& directory, const std::string& name) {
    const auto robots = find_instances(directory, "robot.so", name);
    if (robots.empty()) {
        std::cerr << program_name() << ": "
                  << (name.empty() ? "no robot component (robot.so) runs on any host"
                                   : "no component named '" + name + "' on any host")
                  << " (hosts: " << host_list(directory)
                  << "); calibrate stops the robot component while it drives the motors itself, so that the two do "
                     "not fight over DIDDY_ENGINE_POWER: load robot.so, or name the instance that drives them with "
                     "--robot NAME (`diddy-ctl list` shows what runs where)\n";
        return std::nullopt;
    }
    if (robots.size() > 1) {
        std::cerr << program_name() << ": several robot components run (" << instance_list(robots)
                  << "); say which drives the motors with --robot NAME\n";
        return std::nullopt;
    }
    return robots.front();
}

bool find_at_most_one(const host_client::BusDirectory& directory, const std::string& library, const std::string& name,
                      const std::string& option, const std::string& purpose, std::optional<FoundInstance>& found) {
    const auto instances = find_instances(directory, library, name);
    if (instances.size() > 1) {
        const std::string kind = fs::path(library).stem().string();
        std::cerr << program_name() << ": several " << kind << " components run (" << instance_list(instances)
                  << "); say which " << purpose << " with " << option << " NAME\n";
        return false;
    }
    if (!instances.empty()) found = instances.front();
    return true;
}

std::optional<CalibratedInstance> find_calibrated(const host_client::BusDirectory& directory,
                                                  const std::string& library, const std::string& name,
                                                  const std::string& option, const std::string& purpose) {
    CalibratedInstance calibrated{std::nullopt, name};
    if (!find_at_most_one(directory, library, name, option, purpose, calibrated.instance)) return std::nullopt;
    if (calibrated.instance) {
        calibrated.table = calibrated.instance->status.name;
    } else if (calibrated.table.empty()) {
        calibrated.table = fs::path(library).stem().string();
    }
    return calibrated;
}

void say_unreadable(const calibration::CalibrationFileError& error) {
    std::cerr << program_name() << ": " << error.what() << " (calibrate keeps the file's other tables, so it must be able to "
              << "read it; or give --file another path)\n";
}

std::string unwritable(const fs::path& path) {
    std::error_code error;
    if (fs::is_directory(path, error)) return path.string() + " is a directory";
    const fs::path directory = path.parent_path();
    if (!fs::is_directory(directory, error)) return "its directory " + directory.string() + " does not exist";
    if (::access(directory.c_str(), W_OK) != 0) {
        return "its directory " + directory.string() + " is not writable (" + std::strerror(errno) + ")";
    }
    if (fs::exists(path, error) && ::access(path.c_str(), W_OK) != 0) {
        return path.string() + " is not writable (" + std::strerror(errno) + ")";
    }
    return "";
}

bool writable_or_say(const fs::path& path) {
    const std::string why = unwritable(path);
    if (why.empty()) return true;
    std::cerr << program_name() << ": cannot write the calibration to " << path.string() << ": " << why
              << "; give --file a path in a writable directory (nothing was moved)\n";
    return false;
}

std::optional<int> stop_before_writing(bool dry_run, const sigset_t& signals, std::ostream& out) {
    if (dry_run) {
        out << "dry run: nothing written, nothing reloaded\n";
        return 0;
    }
    if (signal_pending(signals)) {
        std::cerr << program_name() << ": interrupted: nothing written\n";
        return kRefused;
    }
    return std::nullopt;
}

double rounded(double value, double step) { return std::round(value / step) * step + 0.0; }

toml::date_time utc_now() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm parts{};
    gmtime_r(&now, &parts);
    return toml::date_time{toml::date{parts.tm_year + 1900, parts.tm_mon + 1, parts.tm_mday},
                           toml::time{parts.tm_hour, parts.tm_min, parts.tm_sec}, toml::time_offset{}};
}

}  // namespace diddy::ctl
