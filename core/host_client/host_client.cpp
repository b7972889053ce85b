#include "host_client.hpp"

#include "wall_clock.hpp"

#include <diddy/channels.hpp>

namespace diddy::host_client {

using SteadyClock = std::chrono::steady_clock;

namespace {
constexpr auto kAskAgainAfter = std::chrono::milliseconds(250);
constexpr auto kGatherResendEvery = std::chrono::milliseconds(100);
constexpr auto kSendAgainAfter = std::chrono::milliseconds(500);  // a verb: a reload may take a while
}  // namespace

HostClient::HostClient(runtime::Bus& bus)
    : bus_(bus),
      requester_([this](const host_request_t& request) { bus_.publish(channel::host_request, request); },
                 [] { return runtime::wall_utime(); }) {
    subscriptions_.push_back(bus_.subscribe<host_reply_t>(
        channel::host_reply, [this](const host_reply_t& reply) { requester_.on_reply(reply); }));
    subscriptions_.push_back(bus_.subscribe<host_status_t>(channel::host_status, [this](const host_status_t& status) {
        std::lock_guard lock(mutex_);
        statuses_[status.host] = status;
    }));
    subscriptions_.push_back(
        bus_.subscribe<dbwriter_status_t>(channel::dbwriter_status, [this](const dbwriter_status_t& status) {
            {
                std::lock_guard lock(mutex_);
                dbwriters_[status.name] = status;
            }
            requester_.wake();  // a discover() waits for a writer's status too
        }));
}

HostClient::~HostClient() {
    for (auto id : subscriptions_) bus_.unsubscribe(id);  // the bus may outlive this client
}

BusDirectory HostClient::discover(const std::string& host, std::chrono::milliseconds timeout,
                                  std::chrono::milliseconds gather) {
    {
        std::lock_guard lock(mutex_);
        statuses_.clear();  // only answers to this request count
        dbwriters_.clear();
    }
    const auto deadline = SteadyClock::now() + timeout;
    const HostRequest list = list_request(host);
    const int64_t id = requester_.send(list);
    // A host publishes its status before it replies, so a reply means its status is here.
    // A dbwriter only publishes its status: that counts as an answer too.
    auto writer_heard = [&] {
        std::lock_guard lock(mutex_);
        return host.empty() && !dbwriters_.empty();
    };
    // Asked again now and then until the timeout: a host started a moment ago (by the same
    // script) did not hear the first request.
    while (!requester_.wait_for_answer(id, std::min(deadline, SteadyClock::now() + kAskAgainAfter), writer_heard)) {
        if (SteadyClock::now() >= deadline) {
            requester_.take(id);
            return {};
        }
        requester_.resend(id, list);
    }
    if (host.empty()) {
        // The others' answers, asked for again within the window: a host whose socket buffer is
        // full (a lockstep world floods the bus) drops a request, and would be left out of the
        // list, or a component on it not found. A host answers each resend with the same reply.
        const auto gathered = std::min(deadline, SteadyClock::now() + gather);
        for (auto next = SteadyClock::now() + kGatherResendEvery; next < gathered; next += kGatherResendEvery) {
            requester_.pause_until(next);
            requester_.resend(id, list);
        }
        requester_.pause_until(gathered);
    }
    const auto replies = requester_.take(id);
    std::lock_guard lock(mutex_);
    BusDirectory found;
    for (const auto& [name, reply] : replies) {
        auto status = statuses_.find(name);
        if (status != statuses_.end()) {
            found.hosts[name] = status->second;
        }
    }
    if (host.empty()) found.dbwriters = dbwriters_;
    return found;
}

std::optional<host_reply_t> HostClient::request(const std::string& host, const std::string& verb,
                                                const std::string& component, const std::string& path,
                                                std::chrono::milliseconds timeout, bool isolated) {
    const auto deadline = SteadyClock::now() + timeout;
    const HostRequest sent{host, verb, component, path, isolated};
    const int64_t id = requester_.send(sent);
    // Sent again now and then with the same id until answered: a busy bus (a lockstep world of
    // several robots) can overflow the host's receive buffer and drop it. The host performs a
    // request once and answers a resend with the first result.
    for (;;) {
        const auto until = std::min(deadline, SteadyClock::now() + kSendAgainAfter);
        if (requester_.wait_for_answer(id, until)) break;
        if (SteadyClock::now() < until || until == deadline) break;  // abandoned, or the time is up
        requester_.resend(id, sent);
    }
    return requester_.wait(id, host, SteadyClock::now());
}

}  // namespace diddy::host_client
