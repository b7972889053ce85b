#include "host_client.hpp"

#include "wall_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/host_request_t.hpp>
#include <diddy/random_id.hpp>

namespace diddy::host_client {

using SteadyClock = std::chrono::steady_clock;

namespace {
constexpr auto kAskAgainAfter = std::chrono::milliseconds(250);
}  // namespace

HostClient::HostClient(runtime::Bus& bus) : bus_(bus) {
    subscriptions_.push_back(bus_.subscribe<host_reply_t>(channel::host_reply, [this](const host_reply_t& reply) {
        std::lock_guard lock(mutex_);
        auto awaited = replies_.find(reply.request_id);
        if (awaited == replies_.end()) return;  // another client's request
        awaited->second[reply.host] = reply;
        changed_.notify_all();
    }));
    subscriptions_.push_back(bus_.subscribe<host_status_t>(channel::host_status, [this](const host_status_t& status) {
        std::lock_guard lock(mutex_);
        statuses_[status.host] = status;
        changed_.notify_all();
    }));
    subscriptions_.push_back(
        bus_.subscribe<dbwriter_status_t>(channel::dbwriter_status, [this](const dbwriter_status_t& status) {
            std::lock_guard lock(mutex_);
            dbwriters_[status.name] = status;
            changed_.notify_all();
        }));
}

HostClient::~HostClient() {
    for (auto id : subscriptions_) bus_.unsubscribe(id);  // the bus may outlive this client
}

int64_t HostClient::send(const std::string& host, const std::string& verb, const std::string& component,
                         const std::string& path, bool isolated) {
    return resend(random_id(), host, verb, component, path, isolated);
}

int64_t HostClient::resend(int64_t request_id, const std::string& host, const std::string& verb,
                           const std::string& component, const std::string& path, bool isolated) {
    host_request_t request{};  // every field set, also those added later
    request.utime = runtime::wall_utime();
    request.request_id = request_id;
    request.host = host;
    request.verb = verb;
    request.component = component;
    request.path = path;
    request.isolated = isolated;
    {
        std::lock_guard lock(mutex_);
        replies_[request.request_id];  // from now on its replies are kept
    }
    bus_.publish(channel::host_request, request);
    return request.request_id;
}

BusDirectory HostClient::discover(const std::string& host, std::chrono::milliseconds timeout,
                                  std::chrono::milliseconds gather) {
    {
        std::lock_guard lock(mutex_);
        statuses_.clear();  // only answers to this request count
        dbwriters_.clear();
    }
    const auto deadline = SteadyClock::now() + timeout;
    const int64_t id = send(host, "list", "", "", false);
    std::unique_lock lock(mutex_);
    // A host publishes its status before it replies, so a reply means its status is here.
    // A dbwriter only publishes its status: that counts as an answer too.
    auto answered = [&] { return !replies_[id].empty() || (host.empty() && !dbwriters_.empty()); };
    // Asked again now and then until the timeout: a host started a moment ago (by the same
    // script) did not hear the first request.
    while (!changed_.wait_until(lock, std::min(deadline, SteadyClock::now() + kAskAgainAfter), answered)) {
        if (SteadyClock::now() >= deadline) {
            replies_.erase(id);
            return {};
        }
        lock.unlock();
        resend(id, host, "list");
        lock.lock();
    }
    if (host.empty()) {
        changed_.wait_until(lock, std::min(deadline, SteadyClock::now() + gather), [] { return false; });
    }
    BusDirectory found;
    for (const auto& [name, reply] : replies_[id]) {
        auto status = statuses_.find(name);
        if (status != statuses_.end()) {
            found.hosts[name] = status->second;
        }
    }
    if (host.empty()) found.dbwriters = dbwriters_;
    replies_.erase(id);
    return found;
}

std::optional<host_reply_t> HostClient::request(const std::string& host, const std::string& verb,
                                                const std::string& component, const std::string& path,
                                                std::chrono::milliseconds timeout, bool isolated) {
    const auto deadline = SteadyClock::now() + timeout;
    const int64_t id = send(host, verb, component, path, isolated);
    std::unique_lock lock(mutex_);
    const bool answered = changed_.wait_until(lock, deadline, [&] { return replies_[id].count(host) > 0; });
    std::optional<host_reply_t> reply;
    if (answered) reply = replies_[id][host];
    replies_.erase(id);
    return reply;
}

}  // namespace diddy::host_client
