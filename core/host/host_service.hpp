#pragma once
// The host on the bus: answers DIDDY_HOST_REQUEST on DIDDY_HOST_REPLY, publishes
// DIDDY_HOST_STATUS at 1 Hz and on every change, and runs every life-cycle step on its
// one control thread, so requests, failures and shutdown never race each other.

#include "bus.hpp"
#include "component_host.hpp"
#include "executor.hpp"
#include "load_spec.hpp"
#include "sim_clock.hpp"
#include "wall_clock.hpp"

#include <diddy/host_request_t.hpp>
#include <diddy/result.hpp>

#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace diddy::host {

struct HostServiceSettings {
    std::string name;                           // unique on the bus
    std::chrono::milliseconds heartbeat{1000};
    bool sim_time = false;                      // components read DIDDY_CLOCK's time, not the wall clock
    ComponentHostSettings components;           // host_name is set from name
    std::optional<std::filesystem::path> config_file;  // its instance tables should each name an instance
    std::set<std::string> left_out;  // or one of these, which the config loads and --only left to other hosts
};

// At most `limit` events a second (on one thread: the bus's).
class RateLimit {
public:
    explicit RateLimit(int limit) : limit_(limit) {}
    bool allow(std::chrono::steady_clock::time_point now) {
        if (now - window_ >= std::chrono::seconds(1)) {
            window_ = now;
            count_ = 0;
        }
        return ++count_ <= limit_;
    }

private:
    int limit_;
    std::chrono::steady_clock::time_point window_{};
    int count_ = 0;
};

class HostService {
public:
    static constexpr int kMaxWaitingRequests = 100;
    static constexpr int kListsPerSecond = 100;

    HostService(runtime::Bus& bus, HostServiceSettings settings);
    ~HostService();

    // Runs `work` on the control thread and waits for it.
    void run_on_control_thread(std::function<void()> work);
    // The load list at start-up (load_list.hpp): installs every load, then starts them but
    // those of not_started. Throws ConfigError, naming the config file, before anything starts
    // when a name of not_started is none of the loaded instances.
    // Returns the instances the list named, in its order (load_all(), also for hold_back_last).
    std::vector<std::string> load(const std::vector<LoadSpec>& loads, const std::vector<std::string>& not_started,
                                  bool hold_back_last = false);
    // After the loads of the command line and [host] load: from now on, a table of the config
    // file that names no instance is shown as the host's problem (a typo like [pathfnder]).
    void check_config_tables();
    // Stops every component, last started first; the service then ignores requests.
    void shut_down();

    const std::string& name() const { return settings_.name; }
    const Clock& clock() const { return *clock_; }

private:
    void handle_request(const diddy::host_request_t& request);
    Result perform(const diddy::host_request_t& request);
    void update_config_problem();  // control thread
    void publish_status();

    runtime::Bus& bus_;
    HostServiceSettings settings_;
    std::unique_ptr<SimClock> sim_clock_;       // with sim time on
    std::unique_ptr<Clock> wall_clock_;         // without
    const Clock* clock_ = nullptr;
    Executor control_;
    std::unique_ptr<ComponentHost> components_;
    runtime::Bus::SubscriptionId request_subscription_ = 0;
    runtime::Bus::SubscriptionId status_subscription_ = 0;
    std::atomic<bool> name_clash_reported_{false};
    std::atomic<int> waiting_requests_{0};
    RateLimit list_requests_{kListsPerSecond};  // the bus thread's
    bool shut_down_ = false;           // control thread only
    void publish_reply(const diddy::host_request_t& request, const Result& result);
    uint64_t refused_requests_ = 0;    // control thread only
    // Control thread only: the last requests performed, by id, with their results, so that a
    // resend (diddy-ctl sends again until answered: a busy bus drops packets) is answered with
    // the first result and not performed twice.
    std::deque<std::pair<int64_t, Result>> performed_;
    bool check_tables_ = false;        // control thread only
    std::string problem_;              // control thread only
};

}  // namespace diddy::host
