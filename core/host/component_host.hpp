#pragma once
// The life-cycle manager: installs, starts, stops, reloads and uninstalls component
// instances, and is the only place where a component's state changes (enter()).
// Not thread-safe by design: the host calls it from its one control thread.

#include "bus.hpp"
#include "component_directories.hpp"
#include "component_instance.hpp"
#include "isolation/child_connection.hpp"
#include "isolation/restart_policy.hpp"
#include "lifecycle.hpp"
#include "shared_thread.hpp"
#include "sim_clock.hpp"
#include "wall_clock.hpp"

#include "diddy/clock.hpp"
#include "diddy/config.hpp"
#include "diddy/refusals.hpp"
#include "diddy/result.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace diddy::host {

struct ComponentStatus {
    std::string name;
    std::string path;
    std::string version;
    State state;
    std::string error;    // why it is FAILED; "" otherwise
    std::string problem;  // what it reports while ACTIVE (report_problem)
    std::string warning;  // the host's, e.g. its old library stayed mapped after a reload
    int64_t since_utime;  // wall clock, also with sim time on
    std::vector<ChannelRefusals> refused;
    bool isolated = false;  // its code runs in a child host
    int child_pid = 0;      // that child's pid, 0 when none runs
    int restarts = 0;       // restarts after crashes, in its life
    uint64_t dropped = 0;   // messages dropped for it: its queue was full
    std::string robot;      // the robot it serves, "" for none
};

struct ComponentHostSettings {
    std::string host_name = "host";
    // [host] robot: the robot an instance serves when its table names none ("" for none).
    std::string robot;
    std::filesystem::path private_directory;  // where the private copies of libraries go
    ComponentDirectories directories;         // the only places libraries are loaded from
    InstanceSettings instance;
    // Its components' executors share one thread (shared_thread.hpp; [host] shared_thread),
    // and one of them that holds it longer than handoff_after gets a thread of its own.
    bool shared_thread = false;
    std::chrono::milliseconds handoff_after = kDefaultHandoffAfter;
    // The config section of an instance; read anew at every load, so a reload picks up edits.
    // Throws ConfigError when the config file cannot be read.
    std::function<Config(const std::string& instance_name)> config_for;
    // How the child hosts of isolated instances start.
    isolation::ChildLaunch child_launch;
    // Instances that run isolated whatever their table says (diddy-host --isolate NAME).
    std::set<std::string> isolate;
    // Runs `task` on the control thread `delay` from now: the restarts after a crash. Without
    // it a crashed isolated instance stays FAILED.
    std::function<void(std::chrono::milliseconds delay, std::function<void()> task)> schedule;
};

class ComponentHost {
public:
    // Called when the component reports a failure from its own thread; the receiver must
    // hand it back to the control thread (see HostService) and call fail() there.
    using FailureReporter = ComponentInstance::FailureReporter;
    using ProblemReporter = ComponentInstance::ProblemReporter;

    // sim_clock: the host's SimClock when sim time is on (then `clock` is it), else null.
    ComponentHost(runtime::Bus& bus, const Clock& clock, SimClock* sim_clock, ComponentHostSettings settings,
                  FailureReporter report_failure, ProblemReporter report_problem = nullptr);
    ~ComponentHost();

    // name "" = the component's own name. start: go on to ACTIVE after RESOLVED. isolated: run
    // it in a child host (also when --isolate names it or its table says isolated = true).
    Result install(const std::string& name, const std::filesystem::path& path, bool start = true,
                   bool isolated = false);
    Result start(const std::string& name);
    Result stop(const std::string& name);
    Result reload(const std::string& name);
    // Reloads an in-process instance into a child host: what to do when its old library
    // cannot be unmapped (the reload says so).
    Result isolate(const std::string& name);
    Result uninstall(const std::string& name);
    // Load `load` of `name` failed on its own (a handler threw, its child host died): stop it
    // and mark it FAILED with the reason; an isolated one is then restarted, with backoff.
    void fail(const std::string& name, uint64_t load, const std::string& why);
    // An ACTIVE component reports a problem it is handling (or "" when it is over).
    void note_problem(const std::string& name, uint64_t load, const std::string& problem);
    // Stops every active component, the last started first (at shutdown: no restarts after it).
    void stop_all();

    std::vector<ComponentStatus> status() const;
    bool has(const std::string& name) const { return records_.count(name) > 0; }
    // The names --isolate gave: each should be one of the loaded instances.
    const std::set<std::string>& isolate_requested() const { return settings_.isolate; }
    const ComponentDirectories& directories() const { return settings_.directories; }
    // Called after every change of a state or of what the status shows.
    void on_change(std::function<void()> listener) { on_change_ = std::move(listener); }

private:
    struct Record {
        std::unique_ptr<Instance> instance;
        State state = State::Installed;
        std::string error;
        std::string problem;
        std::string warning;
        int64_t since_utime = 0;
        uint64_t start_order = 0;
        bool isolated = false;
        bool meant_to_run = false;          // started, and not stopped since by a request
        isolation::RestartPolicy restarts;  // isolated only
        uint64_t restart_ticket = 0;        // the restart scheduled last; any request voids it
        std::optional<uint64_t> restart_pending_for;  // the load whose failure was dealt with (restart due, or given up)
    };

    Record* find(const std::string& name);
    // The record of `name` while it still runs load `load` of its code; else null.
    Record* find_load(const std::string& name, uint64_t load);
    // The record of `name` when `verb` may be applied to it now; else null, and why not in `refused`.
    Record* find_for(const std::string& name, Verb verb, Result& refused);
    std::string unknown_component(const std::string& name) const;
    // The one place a state changes: the state, its FAILED reason and since when, then the
    // log line and the listener. Leaving ACTIVE ends a reported problem.
    void enter(Record& record, State state, std::string error = {});
    void set_warning(Record& record, std::string warning);
    // INSTALLED -> RESOLVED, or FAILED with the reason: opens the library (or takes `opened`)
    // and constructs the component with its config.
    Result resolve(Record& record, std::unique_ptr<ComponentLibrary> opened = nullptr);
    // RESOLVED -> STARTING -> ACTIVE, or FAILED.
    Result activate(Record& record);
    // ACTIVE -> STOPPING -> RESOLVED (FAILED when on_stop fails, or when `failure` is given:
    // the reason it is being stopped). Nothing when it is not ACTIVE.
    Result stop_if_active(Record& record, const std::optional<std::string>& failure = std::nullopt);
    std::unique_ptr<Instance> make_instance(const std::string& name, const std::filesystem::path& path, bool isolated,
                                            uint64_t loads_before = 0);
    // Whether `name` runs isolated by --isolate or by its table. Throws ConfigError when the
    // config file cannot be read.
    bool wants_isolation(const std::string& name) const;
    // Stops, saves, unloads and loads it anew (isolated from now on when `into_child`).
    Result reload_record(Record& record, bool into_child);
    // After a crash of an isolated instance: its next restart, or FAILED for good past the limit.
    void schedule_restart(Record& record, const std::string& why);
    // A request takes over: the restart that is due, if any, does not happen.
    void cancel_restart(Record& record);
    void restart(const std::string& name, uint64_t ticket);
    void changed();

    runtime::Bus& bus_;
    const Clock& clock_;       // the components' clock (sim time with sim time on)
    SimClock* sim_clock_;
    runtime::WallClock wall_clock_;  // when a state was entered: a fact about the host, not the simulation
    ComponentHostSettings settings_;
    FailureReporter report_failure_;
    ProblemReporter report_problem_;
    std::unique_ptr<SharedThread> shared_thread_;  // before records_: it outlives every instance
    std::map<std::string, Record> records_;
    uint64_t starts_ = 0;
    uint64_t tickets_ = 0;
    bool stopped_all_ = false;
    std::function<void()> on_change_;
};

}  // namespace diddy::host
