#include "component_host.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

namespace diddy::host {
namespace fs = std::filesystem;

namespace {

std::string milliseconds_since(std::chrono::steady_clock::time_point start) {
    const auto elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start);
    std::ostringstream text;
    text << std::fixed << std::setprecision(2) << elapsed.count() << " ms";
    return text.str();
}

}  // namespace

std::optional<std::string> invalid_instance_name(const std::string& name) {
    if (name.empty()) {
        return "an instance name may not be empty";
    }
    const bool allowed = std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!allowed) {
        return "instance name '" + name + "' has a character other than letters, digits, _ - and .";
    }
    if (name == "host") {
        return "instance name 'host' is taken by the host's own config section; choose another";
    }
    return std::nullopt;
}

ComponentHost::ComponentHost(Bus& bus, const Clock& clock, ComponentHostSettings settings,
                             FailureReporter report_failure, ProblemReporter report_problem)
    : bus_(bus),
      clock_(clock),
      settings_(std::move(settings)),
      report_failure_(std::move(report_failure)),
      report_problem_(std::move(report_problem)) {
    if (!report_problem_) {
        report_problem_ = [](const std::string&, const std::string&) {};
    }
    if (!settings_.config_for) {
        settings_.config_for = [](const std::string& name) { return Config(name, {}); };
    }
}

ComponentHost::~ComponentHost() {
    stop_all();
    // Instances unload their libraries as they are destroyed.
}

ComponentHost::Record* ComponentHost::find(const std::string& name) {
    auto found = records_.find(name);
    return found == records_.end() ? nullptr : &found->second;
}

std::string ComponentHost::unknown_component(const std::string& name) const {
    std::string installed;
    for (const auto& [known, record] : records_) {
        installed += (installed.empty() ? "" : ", ") + known;
    }
    return "no component named '" + name + "' on host " + settings_.host_name +
           (installed.empty() ? " (it has none)" : " (it has: " + installed + ")");
}

void ComponentHost::enter(Record& record, State state, std::string error) {
    record.state = state;
    record.error = std::move(error);
    record.since_utime = wall_clock_.now_utime();
    const auto& name = record.instance->name();
    if (state == State::Failed) {
        spdlog::error("{} is FAILED: {}", name, record.error);
    } else {
        spdlog::info("{} is {}", name, to_string(state));
    }
    if (on_change_) {
        on_change_();
    }
}

std::unique_ptr<ComponentInstance> ComponentHost::make_instance(const std::string& name, const fs::path& path) {
    auto logger = spdlog::default_logger()->clone(name);
    return std::make_unique<ComponentInstance>(name, path, bus_, clock_, std::move(logger), settings_.instance,
                                               report_failure_, report_problem_);
}

Reply ComponentHost::resolve(Record& record) {
    auto& instance = *record.instance;
    std::unique_ptr<ComponentLibrary> library;
    Config config;
    try {
        config = settings_.config_for(instance.name());
        library = ComponentLibrary::open(instance.path(), settings_.private_directory);
    } catch (const std::exception& error) {
        enter(record, State::Failed, error.what());
        return {false, error.what()};
    }
    Result constructed = instance.construct(std::move(library), std::move(config));
    if (!constructed.ok) {
        enter(record, State::Failed, constructed.message);
        return {false, instance.name() + ": " + constructed.message};
    }
    enter(record, State::Resolved);
    return {true, instance.name() + " resolved"};
}

Reply ComponentHost::activate(Record& record) {
    auto& instance = *record.instance;
    enter(record, State::Starting);
    Result started = instance.start();
    if (!started.ok) {
        enter(record, State::Failed, started.message);
        return {false, "failed to start: " + started.message};
    }
    record.start_order = ++starts_;
    enter(record, State::Active);
    return {true, "started " + instance.name()};
}

Reply ComponentHost::install(const std::string& requested_name, const fs::path& given_path, bool start) {
    std::error_code ignored;
    const fs::path path = fs::absolute(given_path, ignored).lexically_normal();
    std::string name = requested_name;
    std::unique_ptr<ComponentLibrary> library;
    if (name.empty()) {
        // The component's own name is in its library: open it once to read the name.
        try {
            library = ComponentLibrary::open(path, settings_.private_directory);
        } catch (const LoadError& error) {
            return {false, error.what()};
        }
        name = library->descriptor().name;
    }
    if (auto invalid = invalid_instance_name(name)) {
        return {false, "cannot install " + path.string() + ": " + *invalid};
    }
    if (Record* existing = find(name)) {
        return {false, "cannot install " + path.string() + ": a component named '" + name + "' is already installed (from " +
                           existing->instance->path().string() + "); give this instance its own name: " + name +
                           "_2=" + given_path.string()};
    }
    if (!library) {
        try {
            library = ComponentLibrary::open(path, settings_.private_directory);
        } catch (const LoadError& error) {
            return {false, error.what()};
        }
    }
    Config config;
    try {
        config = settings_.config_for(name);
    } catch (const std::exception& error) {
        return {false, "cannot install " + name + ": " + error.what()};
    }

    Record& record = records_[name];
    record.instance = make_instance(name, path);
    enter(record, State::Installed);
    Result constructed = record.instance->construct(std::move(library), std::move(config));
    if (!constructed.ok) {
        enter(record, State::Failed, constructed.message);
        return {false, "installed " + name + " but it FAILED: " + constructed.message};
    }
    enter(record, State::Resolved);
    if (!start) {
        return {true, "installed " + name + " from " + path.string() + " (" + to_string(record.state) + ")"};
    }
    Reply started = activate(record);
    if (!started.ok) {
        return {false, "installed " + name + " but it " + started.message};
    }
    return {true, "installed and started " + name + " " + record.instance->version() + " from " + path.string()};
}

Reply ComponentHost::start(const std::string& name) {
    Record* record = find(name);
    if (record == nullptr) {
        return {false, unknown_component(name)};
    }
    if (auto why = refusal(record->state, Verb::Start, name)) {
        return {false, *why};
    }
    if (record->instance->wedged()) {
        return {false, name + " is wedged: a handler or hook never returned; restart the host"};
    }
    if (!record->instance->loaded()) {
        Reply resolved = resolve(*record);
        if (!resolved.ok) {
            return resolved;
        }
    }
    Reply started = activate(*record);
    return started.ok ? started : Reply{false, name + " " + started.message};
}

Reply ComponentHost::stop(const std::string& name) {
    Record* record = find(name);
    if (record == nullptr) {
        return {false, unknown_component(name)};
    }
    if (auto why = refusal(record->state, Verb::Stop, name)) {
        return {false, *why};
    }
    enter(*record, State::Stopping);
    Result stopped = record->instance->stop();
    if (!stopped.ok) {
        enter(*record, State::Failed, stopped.message);
        return {false, "stopped " + name + ", but " + stopped.message};
    }
    enter(*record, State::Resolved);
    return {true, "stopped " + name};
}

Reply ComponentHost::reload(const std::string& name) {
    Record* record = find(name);
    if (record == nullptr) {
        return {false, unknown_component(name)};
    }
    if (auto why = refusal(record->state, Verb::Reload, name)) {
        return {false, *why};
    }
    auto& instance = *record->instance;
    if (instance.wedged()) {
        return {false, name + " is wedged: a handler or hook never returned, so its code cannot be unloaded; "
                              "restart the host"};
    }
    const auto began = std::chrono::steady_clock::now();
    // A RESOLVED component stays RESOLVED; an ACTIVE or FAILED one is meant to run.
    const bool run_after = record->state != State::Resolved && record->state != State::Installed;

    if (record->state == State::Active) {
        enter(*record, State::Stopping);
        Result stopped = instance.stop();
        if (!stopped.ok) {
            spdlog::warn("{}: {} (reloading anyway)", name, stopped.message);
        }
    }
    std::optional<std::string> saved;
    if (instance.loaded()) {
        std::string save_error;
        saved = instance.save_state(save_error);
        if (!save_error.empty()) {
            spdlog::warn("{}: {}; the new code starts fresh", name, save_error);
        }
    }
    const ComponentLibrary::Unload unloaded = instance.unload();
    enter(*record, State::Installed, unloaded.unmapped ? "" : unloaded.message);

    Reply resolved = resolve(*record);
    if (!resolved.ok) {
        return {false, "reload of " + name + " failed: " + resolved.message};
    }
    if (saved) {
        Result restored = instance.restore_state(*saved);
        if (!restored.ok) {
            enter(*record, State::Failed, restored.message);
            return {false, "reloaded " + name + " but " + restored.message +
                               "; uninstall and install it to start fresh"};
        }
    }
    if (run_after) {
        Reply started = activate(*record);
        if (!started.ok) {
            return {false, "reloaded " + name + " but it " + started.message};
        }
    }
    std::string message = "reloaded " + name + " " + instance.version() + " from " + instance.path().string() +
                          " in " + milliseconds_since(began) +
                          (saved ? " (state handed over, " + std::to_string(saved->size()) + " bytes)" : " (fresh state)");
    if (!unloaded.unmapped) {
        record->error = unloaded.message;  // keep the warning in the status too
        if (on_change_) on_change_();
        return {true, message + "; WARNING: " + unloaded.message};
    }
    return {true, message + "; old library unmapped"};
}

Reply ComponentHost::uninstall(const std::string& name) {
    Record* record = find(name);
    if (record == nullptr) {
        return {false, unknown_component(name)};
    }
    if (auto why = refusal(record->state, Verb::Uninstall, name)) {
        return {false, *why};
    }
    std::string note;
    if (record->state == State::Active) {
        enter(*record, State::Stopping);
        Result stopped = record->instance->stop();
        if (!stopped.ok) {
            note = " (" + stopped.message + ")";
        }
    }
    const ComponentLibrary::Unload unloaded = record->instance->unload();
    enter(*record, State::Uninstalled, unloaded.unmapped ? "" : unloaded.message);
    if (record->instance->wedged()) {
        (void)record->instance.release();  // its code still runs: never free what it uses
    }
    records_.erase(name);
    if (on_change_) {
        on_change_();
    }
    if (!unloaded.unmapped) {
        return {true, "uninstalled " + name + note + "; WARNING: " + unloaded.message};
    }
    return {true, "uninstalled " + name + note + "; library unmapped"};
}

void ComponentHost::fail(const std::string& name, const std::string& why) {
    Record* record = find(name);
    if (record == nullptr || record->state != State::Active) {
        return;  // already stopped, or gone: the failure is moot
    }
    enter(*record, State::Stopping);
    // on_stop still runs: a motor driver must get the chance to turn its motors off.
    Result stopped = record->instance->stop();
    enter(*record, State::Failed, stopped.ok ? why : why + "; then " + stopped.message);
}

void ComponentHost::note_problem(const std::string& name, const std::string& problem) {
    Record* record = find(name);
    if (record == nullptr || record->state != State::Active || record->error == problem) {
        return;
    }
    if (problem.empty()) {
        spdlog::info("{}: problem over ({})", name, record->error);
    } else {
        spdlog::warn("{}: {}", name, problem);
    }
    record->error = problem;
    if (on_change_) {
        on_change_();
    }
}

void ComponentHost::stop_all() {
    std::vector<Record*> active;
    for (auto& [name, record] : records_) {
        if (record.state == State::Active) {
            active.push_back(&record);
        }
    }
    std::sort(active.begin(), active.end(), [](Record* a, Record* b) { return a->start_order > b->start_order; });
    for (Record* record : active) {
        stop(record->instance->name());
    }
}

std::vector<ComponentStatus> ComponentHost::status() const {
    std::vector<ComponentStatus> statuses;
    for (const auto& [name, record] : records_) {
        statuses.push_back({name, record.instance->path().string(), record.instance->version(), record.state,
                            record.error, record.since_utime});
    }
    return statuses;
}

}  // namespace diddy::host
