#include "host_service.hpp"

#include <diddy/host_reply_t.hpp>
#include <diddy/host_status_t.hpp>

#include <spdlog/spdlog.h>

#include <future>
#include <unistd.h>

namespace diddy::host {

namespace {

const char* const kVerbs = "list, install, start, stop, reload, uninstall";

}  // namespace

HostService::HostService(Bus& bus, HostServiceSettings settings) : bus_(bus), settings_(std::move(settings)) {
    settings_.components.host_name = settings_.name;
    if (settings_.sim_time) {
        clock_ = std::make_unique<SimClock>(bus_);
    } else {
        clock_ = std::make_unique<WallClock>();
    }
    // Reported from a component's own thread: the control thread decides.
    components_ = std::make_unique<ComponentHost>(
        bus_, *clock_, settings_.components,
        [this](const std::string& component, const std::string& why) {
            control_.post([this, component, why] { components_->fail(component, why); });
        },
        [this](const std::string& component, const std::string& problem) {
            control_.post([this, component, problem] { components_->note_problem(component, problem); });
        });
    components_->on_change([this] { publish_status(); });

    control_.set_error_handler([](const std::string& what) { spdlog::error("host control step threw: {}", what); });
    control_.start();
    control_.every(settings_.heartbeat, [this] { publish_status(); });

    request_subscription_ =
        bus_.subscribe(channel::host_request, [this](const std::string&, const void* data, std::size_t size) {
            diddy::host_request_t request;
            if (request.decode(data, 0, static_cast<int>(size)) < 0) {
                const auto count = ++malformed_requests_;
                if (count == 1 || count % 1000 == 0) {
                    spdlog::warn("dropped a malformed message on {} ({} bytes); {} so far", channel::host_request,
                                 size, count);
                }
                return;
            }
            if (!request.host.empty() && request.host != settings_.name) {
                return;  // addressed to another host
            }
            control_.post([this, request] { handle_request(request); });
        });
    status_subscription_ =
        bus_.subscribe(channel::host_status, [this](const std::string&, const void* data, std::size_t size) {
            diddy::host_status_t other;
            if (other.decode(data, 0, static_cast<int>(size)) < 0 || other.host != settings_.name ||
                other.pid == getpid() || name_clash_reported_.exchange(true)) {
                return;
            }
            spdlog::error("another host named {} (pid {}) is on {}: requests to {} reach both; give each host its "
                          "own --name", settings_.name, other.pid, bus_.url(), settings_.name);
        });
    run_on_control_thread([this] { publish_status(); });
}

HostService::~HostService() {
    shut_down();
    bus_.unsubscribe(request_subscription_);
    bus_.unsubscribe(status_subscription_);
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

Reply HostService::install(const std::string& name, const std::filesystem::path& path) {
    Reply reply{false, ""};
    run_on_control_thread([&] { reply = components_->install(name, path); });
    return reply;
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
    Reply reply = shut_down_ ? Reply{false, "host " + settings_.name + " is shutting down"} : perform(request);
    if (!reply.ok) {
        spdlog::warn("refused {} {}: {}", request.verb, request.component, reply.message);
    }
    diddy::host_reply_t message;
    message.utime = clock_->now_utime();
    message.request_id = request.request_id;
    message.host = settings_.name;
    message.ok = reply.ok;
    message.message = reply.message;
    bus_.publish(channel::host_reply, message);
}

Reply HostService::perform(const diddy::host_request_t& request) {
    const std::string& verb = request.verb;
    if (verb == "list") {
        publish_status();
        return {true, std::to_string(components_->status().size()) + " components"};
    }
    if (verb == "install") {
        if (request.path.empty()) {
            return {false, "install needs the path of a component's .so"};
        }
        return components_->install(request.component, request.path);
    }
    if (verb == "start" || verb == "stop" || verb == "reload" || verb == "uninstall") {
        if (request.component.empty()) {
            return {false, verb + " needs a component name"};
        }
        if (verb == "start") return components_->start(request.component);
        if (verb == "stop") return components_->stop(request.component);
        if (verb == "reload") return components_->reload(request.component);
        return components_->uninstall(request.component);
    }
    return {false, "unknown verb '" + verb + "'; use one of " + kVerbs};
}

void HostService::publish_status() {
    diddy::host_status_t status;
    status.utime = clock_->now_utime();
    status.host = settings_.name;
    status.pid = static_cast<int32_t>(getpid());
    for (const auto& component : components_->status()) {
        diddy::component_status_t entry;
        entry.name = component.name;
        entry.path = component.path;
        entry.version = component.version;
        entry.state = static_cast<int8_t>(component.state);
        entry.error = component.error;
        entry.since_utime = component.since_utime;
        status.components.push_back(entry);
    }
    status.n_components = static_cast<int32_t>(status.components.size());
    if (bus_.publish(channel::host_status, status) != 0) {
        spdlog::warn("could not publish {} on {}", channel::host_status, bus_.url());
    }
}

}  // namespace diddy::host
