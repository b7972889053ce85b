#include "isolated_instance.hpp"

#include <sstream>

namespace diddy::host::isolation {
namespace {

using namespace std::chrono_literals;

std::string toml_text(const toml::table& table) {
    std::ostringstream text;
    text << table;
    return text.str();
}

}  // namespace

IsolatedInstance::IsolatedInstance(std::string name, std::filesystem::path path, ChildLaunch launch,
                                   FailureReporter on_failure, ProblemReporter on_problem, uint64_t loads_before)
    : name_(std::move(name)),
      path_(std::move(path)),
      launch_(std::move(launch)),
      admitted_library_(path_),
      on_failure_(std::move(on_failure)),
      on_problem_(std::move(on_problem)),
      load_(loads_before) {}

IsolatedInstance::~IsolatedInstance() { unload(); }

std::chrono::milliseconds IsolatedInstance::hook_wait() const {
    // The child enforces the hook timeout itself and answers; past this it is not answering at all.
    return launch_.instance.hook_timeout + 2s;
}

std::string IsolatedInstance::with_memory_note(const std::string& why) const {
    if (settings_.memory_limit_mb == 0 || why.find("bad_alloc") == std::string::npos) return why;
    return why + " (it ran out of its memory limit: memory_limit_mb = " + std::to_string(settings_.memory_limit_mb) + ")";
}

Result IsolatedInstance::construct(std::unique_ptr<ComponentLibrary> /*library: opened by the child*/, Config config,
                                   std::string robot) {
    if (child_ && (constructed_ || !child_->alive())) {
        unload();  // a child host serves one load; a new load gets a new process
    }
    if (!child_) {
        try {
            child_ = std::make_unique<ChildConnection>(launch_, admitted_library_, settings_.memory_limit_mb * 1024 * 1024);
        } catch (const std::exception& error) {
            return Result::failure(error.what());
        }
    }
    const uint64_t load = load_.fetch_add(1, std::memory_order_acq_rel) + 1;
    version_ = child_->version();
    child_->listen({
        [this, load](const Message& event) {
            if (event.kind == Kind::Failed) on_failure_(name_, load, with_memory_note(event.field(0)));
            if (event.kind == Kind::Problem) on_problem_(name_, load, event.field(0));
        },
        [this, load](const std::string& how) {
            on_failure_(name_, load, with_memory_note(how));
        },
    });
    robot_ = std::move(robot);
    Result constructed =
        child_->call(Message{Kind::Construct, {name_, toml_text(config.table()), robot_}}, hook_wait());
    if (!constructed.ok) {
        unload();
        return constructed;
    }
    constructed_ = true;
    return constructed;
}

Result IsolatedInstance::start() {
    if (!loaded()) return Result::failure("not loaded");
    Result started = child_->call(Message{Kind::Start, {}}, hook_wait());
    if (started.ok) child_->watch(settings_.watchdog, settings_.save_state_every);
    return started;
}

Result IsolatedInstance::stop() {
    if (!child_ || !child_->alive()) {
        return Result::failure(child_ ? child_->end() : std::string("it has no child host"));
    }
    child_->unwatch();
    Result stopped = child_->call(Message{Kind::Stop, {}}, hook_wait());
    if (!stopped.ok && child_->alive()) {
        // A child that did not stop cleanly (a handler still running, on_stop failed) is not
        // started again: the next start or reload gets a new one, with the state saved last.
        child_->kill("it did not stop cleanly (" + stopped.message + ")");
    }
    return stopped;
}

std::optional<std::string> IsolatedInstance::save_state(std::string& error) {
    if (!loaded()) {
        error = "save_state: its child host is gone";
        return std::nullopt;
    }
    std::vector<std::string> more;
    Result saved = child_->call(Message{Kind::SaveState, {}}, hook_wait(), &more);
    if (!saved.ok) {
        error = saved.message;
        return std::nullopt;
    }
    if (more.size() < 2 || more[0] != "1") {
        child_->remember_saved(std::nullopt);  // it keeps nothing now: no older state may come back
        return std::nullopt;
    }
    child_->remember_saved(more[1]);
    return more[1];
}

Result IsolatedInstance::restore_state(const std::string& saved) {
    if (!loaded()) return Result::failure("restore_state: its child host is gone");
    return child_->call(Message{Kind::RestoreState, {saved}}, hook_wait());
}

ComponentLibrary::Unload IsolatedInstance::unload() {
    if (!child_) return {true, {}};
    if (const SavedState newest = child_->last_saved(); newest.known) saved_ = newest;
    const auto refused = child_->refusals();
    if (!refused.empty()) refusals_ = refused;
    if (child_->alive()) child_->exit(hook_wait());
    child_.reset();
    constructed_ = false;
    // The code left with its process, whatever dlclose did inside it.
    return {true, {}};
}

std::vector<ChannelRefusals> IsolatedInstance::refusals() const {
    if (child_) {
        auto refused = child_->refusals();
        if (!refused.empty()) return refused;
    }
    return refusals_;
}

std::optional<std::string> IsolatedInstance::last_saved_state() const {
    if (child_) {
        if (const SavedState newest = child_->last_saved(); newest.known) return newest.state;
    }
    return saved_.state;
}

}  // namespace diddy::host::isolation
