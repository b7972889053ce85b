#include "host_service.hpp"

#include "host_config.hpp"
#include "load_list.hpp"
#include "refusals_message.hpp"

#include <diddy/channels.hpp>
#include <diddy/host_reply_t.hpp>
#include <diddy/host_status_t.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/refusals.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <future>
#include <unistd.h>

namespace diddy::host {

namespace {

const char* const kVerbs = "list, install, start, stop, reload, isolate, uninstall";

}  // namespace

HostService::HostService(runtime::Bus& bus, HostServiceSettings settings) : bus_(bus), settings_(std::move(settings)) {
    settings_.components.host_name = settings_.name;
    settings_.components.child_launch.host_name = settings_.name;
    settings_.components.child_launch.lcm_url = bus_.url();
    settings_.components.child_launch.sim_time = settings_.sim_time;
    settings_.components.child_launch.in_host_delivery = bus_.in_host_delivery();
    settings_.components.child_launch.instance = settings_.components.instance;
    if (settings_.components.child_launch.private_directory.empty()) {
        settings_.components.child_launch.private_directory = settings_.components.private_directory;
    }
    // A crashed isolated instance is restarted from the control thread, like every other step.
    settings_.components.schedule = [this](std::chrono::milliseconds delay, std::function<void()> task) {
        control_.after(delay, [this, task = std::move(task)] {
            if (!shut_down_) task();
        });
    };
    if (settings_.sim_time) {
        sim_clock_ = std::make_unique<SimClock>(bus_);
        clock_ = sim_clock_.get();
    } else {
        wall_clock_ = std::make_unique<runtime::WallClock>();
        clock_ = wall_clock_.get();
    }
    // Reported from a component's own thread: the control thread decides.
    components_ = std::make_unique<ComponentHost>(
        bus_, *clock_, sim_clock_.get(), settings_.components,
        [this](const std::string& component, uint64_t load, const std::string& why) {
            control_.post([this, component, load, why] {
                if (components_) components_->fail(component, load, why);
            });
        },
        [this](const std::string& component, uint64_t load, const std::string& problem) {
            control_.post([this, component, load, problem] {
                if (components_) components_->note_problem(component, load, problem);
            });
        });
    components_->on_change([this] { publish_status(); });

    control_.set_error_handler([](const std::string& what) { spdlog::error("host control step threw: {}", what); });
    control_.start();
    control_.every(settings_.heartbeat, [this] { publish_status(); });

    request_subscription_ = bus_.subscribe<host_request_t>(channel::host_request, [this](const host_request_t& request) {
        if (!request.host.empty() && request.host != settings_.name) {
            return;  // addressed to another host
        }
        // A flood of requests must not crowd out the control thread's own work (a failure to
        // act on, the shutdown): only so many wait, and lists (a status each) only so often.
        if (request.verb == "list" && !list_requests_.allow(std::chrono::steady_clock::now())) {
            bus_.count_implausible(channel::host_request, "more than " + std::to_string(kListsPerSecond) +
                                                              " list requests in a second: dropped one");
            return;
        }
        if (waiting_requests_.fetch_add(1) >= kMaxWaitingRequests) {
            --waiting_requests_;
            bus_.count_implausible(channel::host_request, "more than " + std::to_string(kMaxWaitingRequests) +
                                                              " requests wait for the host: dropped one");
            return;
        }
        control_.post([this, request] {
            --waiting_requests_;
            handle_request(request);
        });
    });
    status_subscription_ = bus_.subscribe<host_status_t>(channel::host_status, [this](const host_status_t& other) {
        if (other.host != settings_.name || other.pid == getpid() || name_clash_reported_.exchange(true)) {
            return;
        }
        // diddy-host refuses to start under a name in use; this one started at the same moment.
        spdlog::error("another host named {} (pid {}) is on {}: requests to {} reach both; give each host its "
                      "own --name", settings_.name, other.pid, bus_.url(), settings_.name);
    });
    run_on_control_thread([this] { publish_status(); });
}

HostService::~HostService() {
    shut_down();
    bus_.unsubscribe(request_subscription_);
    bus_.unsubscribe(status_subscription_);
    // On the control thread: the child hosts were started from it, and PR_SET_PDEATHSIG follows
    // that thread, so they are told to exit before it ends.
    run_on_control_thread([this] { components_.reset(); });
    control_.stop();
}

void HostService::run_on_control_thread(std::function<void()> work) {
    auto done = std::make_shared<std::promise<void>>();
    auto finished = done->get_future();
    control_.post([work = std::move(work), done] {
        try {
            work();
        } catch (const std::exception& error) {
            spdlog::error("host control step threw: {}", error.what());
        }
        done->set_value();
    });
    finished.wait();
}

std::vector<std::string> HostService::load(const std::vector<LoadSpec>& loads,
                                           const std::vector<std::string>& not_started, bool hold_back_last) {
    std::optional<std::string> refused;
    std::vector<std::string> loaded;
    run_on_control_thread([&] {
        try {
            loaded = load_all(*components_, loads, not_started, hold_back_last);
        } catch (const ConfigError& error) {
            refused = error.what();
        }
    });
    if (refused) {
        const std::string file = settings_.config_file ? "config " + settings_.config_file->string() + ": " : "";
        throw ConfigError(file + *refused);
    }
    return loaded;
}

void HostService::check_config_tables() {
    run_on_control_thread([this] {
        check_tables_ = true;
        update_config_problem();
    });
}

void HostService::update_config_problem() {
    if (!check_tables_ || !settings_.config_file) {
        return;
    }
    std::string orphans;
    try {
        for (const std::string& table : instance_tables(*settings_.config_file)) {
            if (components_->has(table) || settings_.left_out.count(table)) continue;
            orphans += (orphans.empty() ? "[" : ", [") + table + "]";
        }
    } catch (const std::exception& error) {
        orphans.clear();  // an unreadable file shows up at the next load, with its own message
    }
    std::string problem;
    if (!orphans.empty()) {
        problem = "config " + settings_.config_file->string() + ": " + orphans +
                  " names no instance on this host (a typo?): rename the table after an instance "
                  "(diddy-ctl list shows them), or install one of that name";
    }
    if (problem != problem_) {
        if (!problem.empty()) spdlog::warn("{}", problem);
        problem_ = problem;
        publish_status();
    }
}

void HostService::shut_down() {
    run_on_control_thread([this] {
        if (shut_down_) return;
        shut_down_ = true;
        components_->stop_all();
        publish_status();
    });
}

void HostService::handle_request(const diddy::host_request_t& request) {
    constexpr std::size_t kPerformedKept = 64;
    const auto earlier = std::find_if(performed_.begin(), performed_.end(),
                                      [&](const auto& entry) { return entry.first == request.request_id; });
    if (request.verb != "list" && request.request_id != 0 && earlier != performed_.end()) {
        publish_reply(request, earlier->second);  // a resend: the first answer again
        return;
    }
    Result result = shut_down_ ? Result::failure("host " + settings_.name + " is shutting down") : perform(request);
    if (request.verb != "list" && request.request_id != 0) {
        performed_.emplace_back(request.request_id, result);
        if (performed_.size() > kPerformedKept) performed_.pop_front();
    }
    // The reply says it all to the requester; the log keeps a few, shortened, so that a flood
    // of hostile requests (10,000-character names, 100 kB paths) cannot flood it.
    if (!result.ok && worth_logging(++refused_requests_)) {
        spdlog::warn("refused {} {}: {} ({} requests refused so far)", printable(request.verb, 40),
                     printable(request.component, 80), printable(result.message, 400), refused_requests_);
    }
    publish_reply(request, result);
}

void HostService::publish_reply(const diddy::host_request_t& request, const Result& result) {
    diddy::host_reply_t message;
    message.utime = clock_->now_utime();
    message.request_id = request.request_id;
    message.host = settings_.name;
    message.ok = result.ok;
    message.message = result.message;
    bus_.publish(channel::host_reply, message);
}

Result HostService::perform(const diddy::host_request_t& request) {
    const std::string& verb = request.verb;
    if (verb == "list") {
        publish_status();
        return Result::success(std::to_string(components_->status().size()) + " components");
    }
    if (verb == "install") {
        if (request.path.empty()) {
            return Result::failure("install needs the path of a component's .so");
        }
        Result installed = components_->install(request.component, request.path, true, request.isolated);
        update_config_problem();
        return installed;
    }
    if (verb == "start" || verb == "stop" || verb == "reload" || verb == "isolate" || verb == "uninstall") {
        if (request.component.empty()) {
            return Result::failure(verb + " needs a component name");
        }
        if (verb == "start") return components_->start(request.component);
        if (verb == "stop") return components_->stop(request.component);
        if (verb == "reload") return components_->reload(request.component);
        if (verb == "isolate") return components_->isolate(request.component);
        Result uninstalled = components_->uninstall(request.component);
        update_config_problem();
        return uninstalled;
    }
    return Result::failure("unknown verb '" + verb.substr(0, 40) + "'; use one of " + kVerbs);
}

void HostService::publish_status() {
    if (!components_) return;  // the host is going: its components are gone
    diddy::host_status_t status{};
    status.utime = clock_->now_utime();
    status.host = settings_.name;
    status.pid = static_cast<int32_t>(getpid());
    for (const auto& component : components_->status()) {
        diddy::component_status_t entry{};
        entry.name = component.name;
        entry.path = component.path;
        entry.version = component.version;
        entry.state = static_cast<int8_t>(component.state);
        entry.error = component.error;
        entry.since_utime = component.since_utime;
        entry.problem = component.problem;
        entry.warning = component.warning;
        entry.refused = runtime::refusals_message(component.refused);
        entry.isolated = component.isolated;
        entry.child_pid = component.child_pid;
        entry.restarts = component.restarts;
        entry.dropped = static_cast<int64_t>(component.dropped);
        entry.robot = component.robot;
        entry.n_refused = static_cast<int32_t>(entry.refused.size());
        status.components.push_back(entry);
    }
    status.n_components = static_cast<int32_t>(status.components.size());
    status.sim_time = clock_->simulated();
    status.problem = problem_;
    if (const std::string clock_problem = sim_clock_ ? sim_clock_->problem() : ""; !clock_problem.empty()) {
        status.problem += (status.problem.empty() ? "" : "; ") + clock_problem;
    }
    status.refused = runtime::refusals_message(bus_.refusals().snapshot());
    status.n_refused = static_cast<int32_t>(status.refused.size());
    if (bus_.publish(channel::host_status, status) != 0) {
        spdlog::warn("could not publish {} on {}", channel::host_status, bus_.url());
    }
}

}  // namespace diddy::host
