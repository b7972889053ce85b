#include "component_host.hpp"

#include "instance_name.hpp"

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

ComponentHost::ComponentHost(runtime::Bus& bus, const Clock& clock, SimClock* sim_clock, ComponentHostSettings settings,
                             FailureReporter report_failure, ProblemReporter report_problem)
    : bus_(bus),
      clock_(clock),
      sim_clock_(sim_clock),
      settings_(std::move(settings)),
      report_failure_(std::move(report_failure)),
      report_problem_(std::move(report_problem)) {
    if (!report_problem_) {
        report_problem_ = [](const std::string&, uint64_t, const std::string&) {};
    }
    if (!settings_.config_for) {
        settings_.config_for = [](const std::string& name) { return Config(name, {}); };
    }
}

ComponentHost::~ComponentHost() {
    stop_all();
    // Instances unload their libraries as they are destroyed; a wedged one's code still runs
    // and uses it: it is never freed (as uninstall does).
    for (auto& [name, record] : records_) {
        if (record.instance && record.instance->wedged()) (void)record.instance.release();
    }
}

ComponentHost::Record* ComponentHost::find(const std::string& name) {
    auto found = records_.find(name);
    return found == records_.end() ? nullptr : &found->second;
}

ComponentHost::Record* ComponentHost::find_for(const std::string& name, Verb verb, Result& refused) {
    Record* record = find(name);
    if (record == nullptr) {
        refused = Result::failure(unknown_component(name));
    } else if (auto why = refusal(record->state, verb, name)) {
        refused = Result::failure(*why);
        record = nullptr;
    }
    return record;
}

std::string ComponentHost::unknown_component(const std::string& name) const {
    std::string installed;
    for (const auto& [known, record] : records_) {
        installed += (installed.empty() ? "" : ", ") + known;
    }
    return "no component named '" + name + "' on host " + settings_.host_name +
           (installed.empty() ? " (it has none)" : " (it has: " + installed + ")");
}

void ComponentHost::changed() {
    if (on_change_) on_change_();
}

void ComponentHost::enter(Record& record, State state, std::string error) {
    record.state = state;
    record.error = state == State::Failed ? std::move(error) : std::string();
    if (state != State::Active) record.problem.clear();
    record.since_utime = wall_clock_.now_utime();
    const auto& name = record.instance->name();
    if (state == State::Failed) {
        spdlog::error("{} is FAILED: {}", name, record.error);
    } else {
        spdlog::info("{} is {}", name, to_string(state));
    }
    changed();
}

void ComponentHost::set_warning(Record& record, std::string warning) {
    if (record.warning == warning) return;
    record.warning = std::move(warning);
    changed();
}

std::unique_ptr<ComponentInstance> ComponentHost::make_instance(const std::string& name, const fs::path& path) {
    auto logger = spdlog::default_logger()->clone(name);
    return std::make_unique<ComponentInstance>(name, path, bus_, clock_, sim_clock_, std::move(logger),
                                               settings_.instance, report_failure_, report_problem_);
}

Result ComponentHost::resolve(Record& record, std::unique_ptr<ComponentLibrary> opened) {
    auto& instance = *record.instance;
    std::unique_ptr<ComponentLibrary> library = std::move(opened);
    Config config;
    try {
        config = settings_.config_for(instance.name());
        if (!library) {
            library = ComponentLibrary::open(settings_.directories.admit(instance.path()), settings_.private_directory);
        }
    } catch (const std::exception& error) {
        enter(record, State::Failed, error.what());
        return Result::failure(error.what());
    }
    Result constructed = instance.construct(std::move(library), std::move(config));
    if (!constructed.ok) {
        enter(record, State::Failed, constructed.message);
        return Result::failure(instance.name() + ": " + constructed.message);
    }
    enter(record, State::Resolved);
    return Result::success(instance.name() + " resolved");
}

Result ComponentHost::activate(Record& record) {
    auto& instance = *record.instance;
    enter(record, State::Starting);
    Result started = instance.start();
    if (!started.ok) {
        enter(record, State::Failed, started.message);
        return Result::failure("failed to start: " + started.message);
    }
    record.start_order = ++starts_;
    enter(record, State::Active);
    return Result::success("started " + instance.name());
}

Result ComponentHost::stop_if_active(Record& record, const std::optional<std::string>& failure) {
    if (record.state != State::Active) {
        return Result::success();
    }
    enter(record, State::Stopping);
    // on_stop runs also when it failed: a motor driver must get the chance to turn its motors off.
    Result stopped = record.instance->stop();
    if (failure) {
        enter(record, State::Failed, stopped.ok ? *failure : *failure + "; then " + stopped.message);
    } else if (!stopped.ok) {
        enter(record, State::Failed, stopped.message);
    } else {
        enter(record, State::Resolved);
    }
    return stopped;
}

Result ComponentHost::install(const std::string& requested_name, const fs::path& given_path, bool start) {
    std::error_code ignored;
    // Not normalised as text: `dir/link/../x.so` is where the link leads, and the component
    // directories judge the path as the file system resolves it.
    const fs::path path = fs::absolute(given_path, ignored);
    if (!requested_name.empty()) {
        if (auto invalid = invalid_instance_name(requested_name)) {
            return Result::failure("cannot install " + path.string() + ": " + *invalid);
        }
        // Before the library is opened: its constructors run at dlopen.
        if (Record* existing = find(requested_name)) {
            return Result::failure("cannot install " + path.string() + ": a component named '" + requested_name +
                                   "' is already installed (from " + existing->instance->path().string() +
                                   "); give this instance another name");
        }
    }
    std::unique_ptr<ComponentLibrary> library;
    try {
        library = ComponentLibrary::open(settings_.directories.admit(path), settings_.private_directory);
    } catch (const LoadError& error) {
        return Result::failure(error.what());
    }
    // Without a name, the instance takes the component's own, which is in its library.
    const std::string name = requested_name.empty() ? library->descriptor().name : requested_name;
    if (auto invalid = invalid_instance_name(name)) {
        return Result::failure("cannot install " + path.string() + ": " + *invalid);
    }
    if (Record* existing = find(name)) {
        return Result::failure("cannot install " + path.string() + ": a component named '" + name +
                               "' is already installed (from " + existing->instance->path().string() +
                               "); give this instance its own name: " + name + "_2=" + given_path.string());
    }

    Record& record = records_[name];
    record.instance = make_instance(name, path);
    enter(record, State::Installed);
    Result resolved = resolve(record, std::move(library));
    if (!resolved.ok) {
        return Result::failure("installed " + name + " but it FAILED: " + record.error);
    }
    if (!start) {
        return Result::success("installed " + name + " from " + path.string() + " (" + to_string(record.state) + ")");
    }
    Result started = activate(record);
    if (!started.ok) {
        return Result::failure("installed " + name + " but it " + started.message);
    }
    return Result::success("installed and started " + name + " " + record.instance->version() + " from " +
                           path.string());
}

Result ComponentHost::start(const std::string& name) {
    Result refused;
    Record* record = find_for(name, Verb::Start, refused);
    if (record == nullptr) {
        return refused;
    }
    if (record->instance->wedged()) {
        return Result::failure(name + " is wedged: a handler or hook never returned; restart the host");
    }
    if (!record->instance->loaded()) {
        Result resolved = resolve(*record);
        if (!resolved.ok) {
            return resolved;
        }
    }
    Result started = activate(*record);
    return started.ok ? started : Result::failure(name + " " + started.message);
}

Result ComponentHost::stop(const std::string& name) {
    Result refused;
    Record* record = find_for(name, Verb::Stop, refused);
    if (record == nullptr) {
        return refused;
    }
    Result stopped = stop_if_active(*record);
    if (!stopped.ok) {
        return Result::failure("stopped " + name + ", but " + stopped.message);
    }
    return Result::success("stopped " + name);
}

Result ComponentHost::reload(const std::string& name) {
    Result refused;
    Record* record = find_for(name, Verb::Reload, refused);
    if (record == nullptr) {
        return refused;
    }
    auto& instance = *record->instance;
    if (instance.wedged()) {
        return Result::failure(name + " is wedged: a handler or hook never returned, so its code cannot be unloaded; "
                                      "restart the host");
    }
    const auto began = std::chrono::steady_clock::now();
    // A RESOLVED component stays RESOLVED; an ACTIVE or FAILED one is meant to run.
    const bool run_after = record->state != State::Resolved && record->state != State::Installed;

    Result stopped = stop_if_active(*record);
    if (!stopped.ok) {
        spdlog::warn("{}: {} (reloading anyway)", name, stopped.message);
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
    set_warning(*record, unloaded.unmapped ? "" : unloaded.message);
    enter(*record, State::Installed);

    Result resolved = resolve(*record);
    if (!resolved.ok) {
        return Result::failure("reload of " + name + " failed: " + resolved.message);
    }
    if (saved) {
        Result restored = instance.restore_state(*saved);
        if (!restored.ok) {
            enter(*record, State::Failed, restored.message);
            return Result::failure("reloaded " + name + " but " + restored.message +
                                   "; uninstall and install it to start fresh");
        }
    }
    if (run_after) {
        Result started = activate(*record);
        if (!started.ok) {
            return Result::failure("reloaded " + name + " but it " + started.message);
        }
    }
    const std::string message =
        "reloaded " + name + " " + instance.version() + " from " + instance.path().string() + " in " +
        milliseconds_since(began) +
        (saved ? " (state handed over, " + std::to_string(saved->size()) + " bytes)" : " (fresh state)");
    if (!unloaded.unmapped) {
        return Result::success(message + "; WARNING: " + unloaded.message);
    }
    return Result::success(message + "; old library unmapped");
}

Result ComponentHost::uninstall(const std::string& name) {
    Result refused;
    Record* record = find_for(name, Verb::Uninstall, refused);
    if (record == nullptr) {
        return refused;
    }
    Result stopped = stop_if_active(*record);
    const std::string note = stopped.ok ? "" : " (" + stopped.message + ")";
    const ComponentLibrary::Unload unloaded = record->instance->unload();
    enter(*record, State::Uninstalled);
    if (record->instance->wedged()) {
        (void)record->instance.release();  // its code still runs: never free what it uses
    }
    records_.erase(name);
    changed();
    if (!unloaded.unmapped) {
        return Result::success("uninstalled " + name + note + "; WARNING: " + unloaded.message);
    }
    return Result::success("uninstalled " + name + note + "; library unmapped");
}

ComponentHost::Record* ComponentHost::find_load(const std::string& name, uint64_t load) {
    Record* record = find(name);
    return record != nullptr && record->instance->load() == load ? record : nullptr;
}

void ComponentHost::fail(const std::string& name, uint64_t load, const std::string& why) {
    Record* record = find_load(name, load);
    if (record == nullptr) {
        return;  // gone or reloaded: the failure is of code that no longer runs
    }
    stop_if_active(*record, why);  // not ACTIVE: already stopped, the failure is moot
}

void ComponentHost::note_problem(const std::string& name, uint64_t load, const std::string& problem) {
    Record* record = find_load(name, load);
    if (record == nullptr || record->state != State::Active || record->problem == problem) {
        return;
    }
    if (problem.empty()) {
        spdlog::info("{}: problem over ({})", name, record->problem);
    } else {
        spdlog::warn("{}: {}", name, problem);
    }
    record->problem = problem;
    changed();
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
        stop_if_active(*record);
    }
}

std::vector<ComponentStatus> ComponentHost::status() const {
    std::vector<ComponentStatus> statuses;
    for (const auto& [name, record] : records_) {
        statuses.push_back({name, record.instance->path().string(), record.instance->version(), record.state,
                            record.error, record.problem, record.warning, record.since_utime,
                            record.instance->refusals()});
    }
    return statuses;
}

}  // namespace diddy::host
