#pragma once
// The client side of the host protocol: finds the hosts on the bus (and the whiteboard
// writers), sends them requests and waits for their replies on DIDDY_HOST_REPLY.
// diddy-ctl and the benchmarks use it; every call blocks, so call it from a thread of the
// program's own, never from a bus handler.

#include "bus.hpp"
#include "host_request.hpp"

#include <diddy/dbwriter_status_t.hpp>
#include <diddy/host_reply_t.hpp>
#include <diddy/host_status_t.hpp>

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace diddy::host_client {

// What answered one discover(): each host's status, and each diddy-dbwriter's.
struct BusDirectory {
    std::map<std::string, host_status_t> hosts;          // by host name
    std::map<std::string, dbwriter_status_t> dbwriters;  // by writer name
    bool empty() const { return hosts.empty() && dbwriters.empty(); }
};

class HostClient {
public:
    explicit HostClient(runtime::Bus& bus);
    ~HostClient();
    HostClient(const HostClient&) = delete;
    HostClient& operator=(const HostClient&) = delete;

    // Asks every host (or just `host`) to report, again every 250 ms until one answers;
    // returns the status of each that answered within `timeout`, waiting `gather` after the
    // first answer for the others. diddy-dbwriters answer a list request with their status
    // too (not when one host is asked).
    BusDirectory discover(const std::string& host, std::chrono::milliseconds timeout,
                          std::chrono::milliseconds gather);

    // Sends one request to `host` and waits for its reply; nullopt when none came in time.
    // isolated: an install runs the component in a child host the host supervises (the
    // host ignores it for every other verb).
    std::optional<host_reply_t> request(const std::string& host, const std::string& verb, const std::string& component,
                                        const std::string& path, std::chrono::milliseconds timeout,
                                        bool isolated = false);

private:
    runtime::Bus& bus_;
    HostRequester requester_;  // the requests and their replies
    std::vector<runtime::Bus::SubscriptionId> subscriptions_;
    std::mutex mutex_;
    std::map<std::string, host_status_t> statuses_;       // newest of each host
    std::map<std::string, dbwriter_status_t> dbwriters_;  // newest of each writer
};

}  // namespace diddy::host_client
