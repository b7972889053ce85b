#include "component_host.hpp"

#include "instance_name.hpp"
#include "isolation/isolated_instance.hpp"
#include "isolation/isolation_settings.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

namespace diddy::host {
namespace fs = std::filesystem;

namespace {

std::string clock_time_now() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    std::ostringstream text;
    text << std::put_time(&local, "%H:%M:%S");
    return text.str();
}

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
    if (settings_.shared_thread) shared_thread_ = std::make_unique<SharedThread>(settings_.handoff_after);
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
    records_.clear();
    // A thread it gave away to a component that still blocks comes back to it when that
    // component's work ends: leak it, as the wedged component itself.
    if (shared_thread_ && !shared_thread_->safe_to_destroy()) (void)shared_thread_.release();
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

std::unique_ptr<Instance> ComponentHost::make_instance(const std::string& name, const fs::path& path, bool isolated,
                                                       uint64_t loads_before) {
    if (isolated) {
        return std::make_unique<isolation::IsolatedInstance>(name, path, settings_.child_launch, report_failure_,
                                                             report_problem_, loads_before);
    }
    auto logger = spdlog::default_logger()->clone(name);
    InstanceSettings instance = settings_.instance;
    instance.shared_thread = shared_thread_.get();
    return std::make_unique<ComponentInstance>(name, path, bus_, clock_, sim_clock_, std::move(logger), instance,
                                               report_failure_, report_problem_, settings_.private_directory);
}

bool ComponentHost::wants_isolation(const std::string& name) const {
    if (settings_.isolate.count(name) > 0) return true;
    // Only the flag: a mistake in the rest of the table makes the instance FAILED at its load,
    // with the reason, as a mistake in the component's own keys does.
    const Config table = settings_.config_for(name);
    const toml::node* flag = table.table().get("isolated");
    return flag != nullptr && flag->value_or(false);
}

Result ComponentHost::resolve(Record& record, std::unique_ptr<ComponentLibrary> opened) {
    auto& instance = *record.instance;
    std::unique_ptr<ComponentLibrary> library = std::move(opened);
    isolation::InstanceConfig config;
    try {
        // Read anew at every load, the isolation's table too: a reload picks up edits.
        config = isolation::split_instance_config(settings_.config_for(instance.name()));
        const fs::path admitted = settings_.directories.admit(instance.path());
        if (auto* isolated = dynamic_cast<isolation::IsolatedInstance*>(&instance)) {
            isolated->prepare(config.isolation, admitted);
            record.restarts.set_settings(config.isolation.restart);
        } else if (!library) {
            library = ComponentLibrary::open(admitted, settings_.private_directory);
        }
    } catch (const std::exception& error) {
        enter(record, State::Failed, error.what());
        return Result::failure(error.what());
    }
    Result constructed =
        instance.construct(std::move(library), std::move(config.component), config.robot.value_or(settings_.robot));
    if (!constructed.ok) {
        enter(record, State::Failed, constructed.message);
        return Result::failure(instance.name() + ": " + constructed.message);
    }
    enter(record, State::Resolved);
    return Result::success(instance.name() + " resolved");
}

Result ComponentHost::activate(Record& record) {
    auto& instance = *record.instance;
    record.meant_to_run = true;
    enter(record, State::Starting);
    Result started = instance.start();
    if (!started.ok) {
        enter(record, State::Failed, started.message);
        return Result::failure("failed to start: " + started.message);
    }
    record.start_order = ++starts_;
    record.restarts.started(std::chrono::steady_clock::now());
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

Result ComponentHost::install(const std::string& requested_name, const fs::path& given_path, bool start,
                              bool isolated) {
    std::error_code ignored;
    // A relative path (an install request's "hw/thunderborg.so") is looked for as a load
    // list's is: in the working directory, then in the component directories.
    fs::path located;
    try {
        located = settings_.directories.locate(given_path, {});
    } catch (const LoadError& error) {
        return Result::failure(error.what());
    }
    // Not normalised as text: `dir/link/../x.so` is where the link leads, and the component
    // directories judge the path as the file system resolves it.
    const fs::path path = fs::absolute(located, ignored);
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
    std::string name = requested_name;
    try {
        const fs::path admitted = settings_.directories.admit(path);
        if (!isolated && !name.empty()) isolated = wants_isolation(name);
        if (!isolated) {
            library = ComponentLibrary::open(admitted, settings_.private_directory);
            // Without a name, the instance takes the component's own, which is in its library.
            if (name.empty()) {
                name = library->descriptor().name;
                // (A name that is invalid or taken is refused below, before its config is read.)
                if (!invalid_instance_name(name) && find(name) == nullptr && wants_isolation(name)) {
                    isolated = true;
                    library.reset();  // its table wants it in a child host, not here
                }
            }
        } else if (name.empty()) {
            // A child host opens the library, so that its constructors never run in this process.
            isolation::ChildConnection probe(settings_.child_launch, admitted, 0);
            name = probe.component_name();
            probe.exit(std::chrono::seconds(2));
        }
    } catch (const LoadError& error) {
        return Result::failure(error.what());
    } catch (const ConfigError& error) {
        return Result::failure("cannot install " + path.string() + ": " + error.what());
    }
    if (auto invalid = invalid_instance_name(name)) {
        return Result::failure("cannot install " + path.string() + ": " + *invalid);
    }
    if (Record* existing = find(name)) {
        return Result::failure("cannot install " + path.string() + ": a component named '" + name +
                               "' is already installed (from " + existing->instance->path().string() +
                               "); give this instance its own name: " + name + "_2=" + given_path.string());
    }

    Record& record = records_[name];
    record.isolated = isolated;
    record.instance = make_instance(name, path, isolated);
    enter(record, State::Installed);
    Result resolved = resolve(record, std::move(library));
    if (!resolved.ok) {
        return Result::failure("installed " + name + " but it FAILED: " + record.error);
    }
    const std::string where = isolated ? " in a child host (pid " + std::to_string(record.instance->child_pid()) + ")" : "";
    if (!start) {
        return Result::success("installed " + name + " from " + path.string() + where + " (" + to_string(record.state) +
                               ")");
    }
    Result started = activate(record);
    if (!started.ok) {
        return Result::failure("installed " + name + " but it " + started.message);
    }
    return Result::success("installed and started " + name + " " + record.instance->version() + " from " +
                           path.string() + where);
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
    record->restarts.reset();  // a user's start: the row of crashes is over
    cancel_restart(*record);
    if (!record->instance->loaded()) {
        // An isolated one whose child died: a new child, with the state saved last (in-process,
        // a FAILED component keeps its object, and so its state).
        const auto saved = record->instance->last_saved_state();
        record->instance->unload();
        Result resolved = resolve(*record);
        if (!resolved.ok) {
            return resolved;
        }
        if (saved) {
            Result restored = record->instance->restore_state(*saved);
            if (!restored.ok) {
                enter(*record, State::Failed, restored.message);
                return Result::failure("started " + name + " but " + restored.message +
                                       "; uninstall and install it to start fresh");
            }
        }
    }
    Result started = activate(*record);
    return started.ok ? started : Result::failure(name + " " + started.message);
}

Result ComponentHost::stop(const std::string& name) {
    if (Record* record = find(name); record != nullptr && record->state == State::Failed && record->meant_to_run &&
                                     record->isolated) {
        // FAILED with a restart due: stopping it means calling the restart off.
        record->meant_to_run = false;
        cancel_restart(*record);
        return Result::success("stopped " + name + ": its restart is called off; it stays FAILED (diddy-ctl start " +
                               name + " starts it)");
    }
    Result refused;
    Record* record = find_for(name, Verb::Stop, refused);
    if (record == nullptr) {
        return refused;
    }
    record->meant_to_run = false;
    cancel_restart(*record);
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
    return reload_record(*record, false);
}

Result ComponentHost::isolate(const std::string& name) {
    Result refused;
    Record* record = find_for(name, Verb::Reload, refused);
    if (record == nullptr) {
        return refused;
    }
    if (record->isolated) {
        return Result::failure(name + " runs isolated already (child host pid " +
                               std::to_string(record->instance->child_pid()) + "); diddy-ctl reload " + name +
                               " loads its code anew in a new child host");
    }
    return reload_record(*record, true);
}

Result ComponentHost::reload_record(Record& record, bool into_child) {
    const std::string name = record.instance->name();
    if (record.instance->wedged()) {
        return Result::failure(name + " is wedged: a handler or hook never returned, so its code cannot be unloaded; "
                                      "restart the host");
    }
    const auto began = std::chrono::steady_clock::now();
    // A RESOLVED component stays RESOLVED; an ACTIVE or FAILED one is meant to run.
    const bool run_after = record.state != State::Resolved && record.state != State::Installed;
    record.restarts.reset();
    cancel_restart(record);

    Result stopped = stop_if_active(record);
    if (!stopped.ok) {
        spdlog::warn("{}: {} (reloading anyway)", name, stopped.message);
    }
    std::optional<std::string> saved;
    if (record.instance->loaded()) {
        std::string save_error;
        saved = record.instance->save_state(save_error);
        if (!save_error.empty()) {
            spdlog::warn("{}: {}; the new code starts fresh", name, save_error);
        }
    } else {
        saved = record.instance->last_saved_state();  // an isolated one whose child died
    }
    const ComponentLibrary::Unload unloaded = record.instance->unload();
    std::string warning;
    if (!unloaded.unmapped && into_child) {
        warning = unloaded.message + "; that copy stays in the host's process, the instance runs in a child host now";
    } else if (!unloaded.unmapped) {
        warning = unloaded.message + "; diddy-ctl isolate " + name +
                  " runs it in a child host instead, where every reload loads new code in a new process";
    }
    set_warning(record, warning);
    enter(record, State::Installed);
    if (into_child) {
        // Its loads count on: a late report of the in-process code must not hit the child's.
        record.instance = make_instance(name, record.instance->path(), true, record.instance->load());
        record.isolated = true;
    }

    Result resolved = resolve(record);
    if (!resolved.ok) {
        return Result::failure("reload of " + name + " failed: " + resolved.message);
    }
    auto& instance = *record.instance;
    if (saved) {
        Result restored = instance.restore_state(*saved);
        if (!restored.ok) {
            enter(record, State::Failed, restored.message);
            return Result::failure("reloaded " + name + " but " + restored.message +
                                   "; uninstall and install it to start fresh");
        }
    }
    if (run_after) {
        Result started = activate(record);
        if (!started.ok) {
            return Result::failure("reloaded " + name + " but it " + started.message);
        }
    }
    const std::string where =
        record.isolated ? " in a child host (pid " + std::to_string(instance.child_pid()) + ")" : "";
    const std::string message =
        (into_child ? "restarted " + name + " isolated " : "reloaded " + name + " ") + instance.version() + " from " +
        instance.path().string() + where + " in " + milliseconds_since(began) +
        (saved ? " (state handed over, " + std::to_string(saved->size()) + " bytes)" : " (fresh state)");
    if (!warning.empty()) {
        return Result::success(message + "; WARNING: " + warning);
    }
    if (record.isolated && !into_child) {
        return Result::success(message + "; the old code left with its process");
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
    const bool was_active = record->state == State::Active;
    const bool died = record->instance->gone();
    if (died) {
        // Its child host died: there is nothing left to stop. (A crash in on_start has made it
        // FAILED already, with the start's own words.)
        if (record->state != State::Failed) enter(*record, State::Failed, why);
    } else {
        stop_if_active(*record, why);  // not ACTIVE: already stopped, the failure is moot
    }
    // Only a failure of a run: a child that died while it was being loaded is the business of
    // whoever loaded it (restart() counts it itself).
    if (record->isolated && record->meant_to_run && record->state == State::Failed && (was_active || died)) {
        schedule_restart(*record, why);
    }
}

void ComponentHost::cancel_restart(Record& record) {
    record.restart_ticket = ++tickets_;
    record.restart_pending_for.reset();
}

void ComponentHost::schedule_restart(Record& record, const std::string& why) {
    const std::string& name = record.instance->name();
    // One failure may be reported twice (a handler threw, then its child died): one restart,
    // and one count in the row, per load.
    if (record.restart_pending_for == record.instance->load()) return;
    const auto delay = record.restarts.crashed(std::chrono::steady_clock::now());
    const auto& policy = record.restarts.settings();
    record.restart_pending_for = record.instance->load();
    if (!delay) {
        record.meant_to_run = false;
        enter(record, State::Failed,
              why + "; it failed " + std::to_string(record.restarts.in_a_row()) +
                  (record.restarts.in_a_row() == 1 ? " time" : " times") + " in a row, past its restart_limit of " +
                  std::to_string(policy.limit) +
                  ": it stays FAILED (fix it, then diddy-ctl start " + name + ", or reload it)");
        return;
    }
    if (!settings_.schedule) {
        return;
    }
    const uint64_t ticket = record.restart_ticket = ++tickets_;
    spdlog::warn("{}: restarting it in {} ms in a new child host (failure {} in a row; restart_limit {})", name,
                 delay->count(), record.restarts.in_a_row(), policy.limit);
    settings_.schedule(*delay, [this, name, ticket] { restart(name, ticket); });
}

void ComponentHost::restart(const std::string& name, uint64_t ticket) {
    Record* record = find(name);
    // A request since (start, stop, reload, uninstall) has taken over.
    if (record == nullptr || record->restart_ticket != ticket || record->state != State::Failed ||
        !record->meant_to_run || stopped_all_) {
        return;
    }
    record->restart_pending_for.reset();  // this is it
    const std::string crash = record->error;
    const auto saved = record->instance->last_saved_state();
    record->instance->unload();
    enter(*record, State::Installed);
    Result resolved = resolve(*record);
    if (resolved.ok && saved) {
        Result restored = record->instance->restore_state(*saved);
        if (!restored.ok) {
            record->meant_to_run = false;
            enter(*record, State::Failed,
                  "restarted after a crash, but " + restored.message + "; uninstall and install it to start fresh");
            return;
        }
    }
    Result started = resolved.ok ? activate(*record) : resolved;
    if (!started.ok) {
        // Its child died again (reported as a failure of the new load, which restarts it again),
        // or it cannot be loaded or started at all: that counts as another crash in the row.
        if (!record->instance->gone() && record->meant_to_run) schedule_restart(*record, record->error);
        return;
    }
    record->restarts.restarted();
    set_warning(*record, "restarted " + std::to_string(record->restarts.restarts()) + " time" +
                             (record->restarts.restarts() == 1 ? "" : "s") + " after a failure; the last at " +
                             clock_time_now() + ", after: " + crash);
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
    stopped_all_ = true;  // the host is shutting down: no restart from now on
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
                            record.instance->refusals(), record.isolated, record.instance->child_pid(),
                            record.restarts.restarts(), record.instance->dropped(), record.instance->robot()});
    }
    return statuses;
}

}  // namespace diddy::host
