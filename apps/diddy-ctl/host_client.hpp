#pragma once
// diddy-ctl's side of the host protocol: finds the hosts on the bus and sends them
// requests, waiting for their replies on DIDDY_HOST_REPLY.

#include "bus.hpp"

#include <diddy/host_reply_t.hpp>
#include <diddy/host_status_t.hpp>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace diddy::ctl {

class HostClient {
public:
    explicit HostClient(host::Bus& bus);
    ~HostClient();

    // Asks every host (or just `host`) to report; returns the status of each that answered
    // within `timeout`, waiting `gather` after the first answer for the others.
    std::map<std::string, diddy::host_status_t> discover(const std::string& host, std::chrono::milliseconds timeout,
                                                         std::chrono::milliseconds gather);

    // Sends one request to `host` and waits for its reply; nullopt when none came in time.
    std::optional<diddy::host_reply_t> request(const std::string& host, const std::string& verb,
                                               const std::string& component, const std::string& path,
                                               std::chrono::milliseconds timeout);

private:
    int64_t send(const std::string& host, const std::string& verb, const std::string& component,
                 const std::string& path);

    host::Bus& bus_;
    std::vector<host::Bus::SubscriptionId> subscriptions_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::map<int64_t, std::map<std::string, diddy::host_reply_t>> replies_;  // of our requests: by id, then host
    std::mt19937_64 random_{std::random_device{}()};                          // request ids (send() is called from one thread)
    std::map<std::string, diddy::host_status_t> statuses_;                   // newest of each host
};

}  // namespace diddy::ctl
