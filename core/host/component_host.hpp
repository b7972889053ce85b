#pragma once
// The life-cycle manager: installs, starts, stops, reloads and uninstalls component
// instances, and is the only place where a component's state changes.
// Not thread-safe by design: the host calls it from its one control thread.

#include "bus.hpp"
#include "component_instance.hpp"
#include "lifecycle.hpp"
#include "wall_clock.hpp"

#include "diddy/clock.hpp"
#include "diddy/config.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace diddy::host {

struct Reply {
    bool ok;
    std::string message;
};

struct ComponentStatus {
    std::string name;
    std::string path;
    std::string version;
    State state;
    std::string error;
    int64_t since_utime;  // wall clock, also with sim time on
};

struct ComponentHostSettings {
    std::string host_name = "host";
    std::filesystem::path private_directory;  // where the private copies of libraries go
    InstanceSettings instance;
    // The config section of an instance; read anew at every load, so a reload picks up edits.
    // Throws ConfigError when the config file cannot be read.
    std::function<Config(const std::string& instance_name)> config_for;
};

class ComponentHost {
public:
    // Called when the component reports a failure from its own thread; the receiver must
    // hand it back to the control thread (see HostService) and call fail() there.
    using FailureReporter = ComponentInstance::FailureReporter;
    using ProblemReporter = ComponentInstance::ProblemReporter;

    ComponentHost(Bus& bus, const Clock& clock, ComponentHostSettings settings, FailureReporter report_failure,
                  ProblemReporter report_problem = nullptr);
    ~ComponentHost();

    // name "" = the component's own name. start: go on to ACTIVE after RESOLVED.
    Reply install(const std::string& name, const std::filesystem::path& path, bool start = true);
    Reply start(const std::string& name);
    Reply stop(const std::string& name);
    Reply reload(const std::string& name);
    Reply uninstall(const std::string& name);
    // A handler of `name` threw: stop it and mark it FAILED with the reason.
    void fail(const std::string& name, const std::string& why);
    // An ACTIVE component reports a problem it is handling (or "" when it is over).
    void note_problem(const std::string& name, const std::string& problem);
    // Stops every active component, the last started first.
    void stop_all();

    std::vector<ComponentStatus> status() const;
    // Called after every state change.
    void on_change(std::function<void()> listener) { on_change_ = std::move(listener); }

private:
    struct Record {
        std::unique_ptr<ComponentInstance> instance;
        State state = State::Installed;
        std::string error;
        int64_t since_utime = 0;
        uint64_t start_order = 0;
    };

    Record* find(const std::string& name);
    std::string unknown_component(const std::string& name) const;
    void enter(Record& record, State state, std::string error = {});
    // Opens the library and constructs the component: RESOLVED, or FAILED with the reason.
    Reply resolve(Record& record);
    Reply activate(Record& record);
    std::unique_ptr<ComponentInstance> make_instance(const std::string& name, const std::filesystem::path& path);

    Bus& bus_;
    const Clock& clock_;       // the components' clock (sim time with sim time on)
    WallClock wall_clock_;     // when a state was entered: a fact about the host, not the simulation
    ComponentHostSettings settings_;
    FailureReporter report_failure_;
    ProblemReporter report_problem_;
    std::map<std::string, Record> records_;
    uint64_t starts_ = 0;
    std::function<void()> on_change_;
};

// Instance names are config section names and command-line words: letters, digits, _ - .
std::optional<std::string> invalid_instance_name(const std::string& name);

}  // namespace diddy::host
