#pragma once
// One way to send a host request (DIDDY_HOST_REQUEST) and match its replies
// (DIDDY_HOST_REPLY), for every client: diddy-ctl and the benchmarks (HostClient), the control
// panel and the adaptation component. Free of the bus: the owner hands it the means to
// publish and its clock, and feeds it the replies it hears, so a component publishes through
// its context and a program through its runtime::Bus.
//
// A request gets a fresh random id; a reply counts when its id is one this requester awaits
// (another client's replies are ignored), one reply kept per answering host.

#include <diddy/host_reply_t.hpp>
#include <diddy/host_request_t.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace diddy::host_client {

struct HostRequest {
    std::string host;       // "" = every host (a list)
    std::string verb;       // list, start, stop, reload, isolate, uninstall, install
    std::string component;  // the instance; install: its name, may be ""
    std::string path;       // install: the .so
    bool isolated = false;  // install: in a child host (the host ignores it for the other verbs)
};

// Every host answers a list with its status (`host` "" = every host).
inline HostRequest list_request(const std::string& host = "") { return {host, "list", "", "", false}; }

// The message, every field set (also those added to the type later).
host_request_t host_request_message(const HostRequest& request, int64_t request_id, int64_t utime);

class HostRequester {
public:
    using Publish = std::function<void(const host_request_t&)>;
    using Clock = std::function<int64_t()>;  // the utime a request is stamped with
    using Deadline = std::chrono::steady_clock::time_point;

    HostRequester(Publish publish, Clock now_utime);
    HostRequester(const HostRequester&) = delete;
    HostRequester& operator=(const HostRequester&) = delete;

    // Sends with a fresh id and keeps its replies until wait() or take(); returns the id.
    int64_t send(const HostRequest& request);
    // Sends with a fresh id, keeping nothing: for a caller that matches the replies itself
    // (the adaptation's runner) or wants none (a list whose answer is the hosts' statuses).
    int64_t send_unawaited(const HostRequest& request);
    // The same request again with the same id, still awaited: a list is safe to repeat, and a
    // host answers any other resend with its first result (host_service.cpp).
    void resend(int64_t request_id, const HostRequest& request);

    // A reply heard on DIDDY_HOST_REPLY; true when it answers an awaited request. A host's
    // first reply to an id is kept (a resent list is answered again: the same answer).
    bool on_reply(const host_reply_t& reply);

    // The reply of `host` ("" = of whichever host answers first), or nullopt at the deadline
    // or after abandon_all(). Forgets the id.
    std::optional<host_reply_t> wait(int64_t request_id, const std::string& host, Deadline deadline);
    // Until any host answered `request_id` or `also()` is true (it runs under this
    // requester's lock: call wake() when what it reads changed); false at the deadline.
    bool wait_for_answer(int64_t request_id, Deadline deadline, const std::function<bool()>& also = {});
    // Until the deadline, or abandon_all(): a pause that ends early when the owner stops.
    void pause_until(Deadline deadline);
    // The replies so far, by host; forgets the id.
    std::map<std::string, host_reply_t> take(int64_t request_id);
    void wake();
    // The owner stops: every waiter returns now, and every later wait at once.
    void abandon_all();

private:
    int64_t publish(int64_t request_id, const HostRequest& request, bool awaited);

    Publish publish_;
    Clock now_utime_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::map<int64_t, std::map<std::string, host_reply_t>> replies_;  // awaited ids: by host
    bool abandoned_ = false;
};

}  // namespace diddy::host_client
