#include "host_client.hpp"

#include "host_service.hpp"

#include <diddy/host_request_t.hpp>

#include <random>

namespace diddy::ctl {

using Clock = std::chrono::steady_clock;

HostClient::HostClient(host::Bus& bus) : bus_(bus) {
    subscriptions_.push_back(bus_.subscribe(host::channel::host_reply, [this](const std::string&, const void* data, std::size_t size) {
        diddy::host_reply_t reply;
        if (reply.decode(data, 0, static_cast<int>(size)) < 0) return;
        std::lock_guard lock(mutex_);
        auto awaited = replies_.find(reply.request_id);
        if (awaited == replies_.end()) return;  // another client's request
        awaited->second[reply.host] = reply;
        changed_.notify_all();
    }));
    subscriptions_.push_back(bus_.subscribe(host::channel::host_status, [this](const std::string&, const void* data, std::size_t size) {
        diddy::host_status_t status;
        if (status.decode(data, 0, static_cast<int>(size)) < 0) return;
        std::lock_guard lock(mutex_);
        statuses_[status.host] = status;
        changed_.notify_all();
    }));
}

HostClient::~HostClient() {
    for (auto id : subscriptions_) bus_.unsubscribe(id);  // the bus may outlive this client
}

int64_t HostClient::send(const std::string& host, const std::string& verb, const std::string& component,
                         const std::string& path) {
    diddy::host_request_t request;
    request.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
    request.request_id = static_cast<int64_t>(random_() >> 1);
    request.host = host;
    request.verb = verb;
    request.component = component;
    request.path = path;
    {
        std::lock_guard lock(mutex_);
        replies_[request.request_id];  // from now on its replies are kept
    }
    bus_.publish(host::channel::host_request, request);
    return request.request_id;
}

std::map<std::string, diddy::host_status_t> HostClient::discover(const std::string& host,
                                                                 std::chrono::milliseconds timeout,
                                                                 std::chrono::milliseconds gather) {
    {
        std::lock_guard lock(mutex_);
        statuses_.clear();  // only answers to this request count
    }
    const auto deadline = Clock::now() + timeout;
    const int64_t id = send(host, "list", "", "");
    std::unique_lock lock(mutex_);
    // A host publishes its status before it replies, so a reply means its status is here.
    auto answered = [&] { return !replies_[id].empty(); };
    if (!changed_.wait_until(lock, deadline, answered)) {
        return {};
    }
    if (host.empty()) {
        changed_.wait_until(lock, std::min(deadline, Clock::now() + gather), [] { return false; });
    }
    std::map<std::string, diddy::host_status_t> found;
    for (const auto& [name, reply] : replies_[id]) {
        auto status = statuses_.find(name);
        if (status != statuses_.end()) {
            found[name] = status->second;
        }
    }
    return found;
}

std::optional<diddy::host_reply_t> HostClient::request(const std::string& host, const std::string& verb,
                                                       const std::string& component, const std::string& path,
                                                       std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    const int64_t id = send(host, verb, component, path);
    std::unique_lock lock(mutex_);
    if (!changed_.wait_until(lock, deadline, [&] { return replies_[id].count(host) > 0; })) {
        return std::nullopt;
    }
    return replies_[id][host];
}

}  // namespace diddy::ctl
