#pragma once
// The host's end of one child host: starts it, waits for its hello, sends it commands and
// waits for their answers, and watches it from a thread of its own: the watchdog's pings,
// the periodic saves of the component's state, its events, and its end.

#include "child_process.hpp"
#include "child_protocol.hpp"
#include "component_instance.hpp"

#include "diddy/refusals.hpp"
#include "diddy/result.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace diddy::host::isolation {

// How the host starts its child hosts: the same bus, clock and limits as its own instances.
struct ChildLaunch {
    std::filesystem::path program;            // diddy-child-host
    std::string host_name;                    // for its log lines: "[host/instance]"
    std::string lcm_url;
    std::filesystem::path private_directory;
    bool sim_time = false;
    bool in_host_delivery = true;  // within the child: its component and its own clock
    std::string log_level = "info";
    InstanceSettings instance;
};

// The state a component saved last, as far as the host knows: `known` once it saved at all
// (then `state` may be none: it keeps nothing).
struct SavedState {
    bool known = false;
    std::optional<std::string> state;
};

class ChildConnection {
public:
    struct Listener {  // both called on the connection's thread
        std::function<void(const Message& event)> on_event;     // Failed, Problem
        std::function<void(const std::string& how)> on_exit;    // it ended without being asked to
    };

    // Starts a child host on `library` and waits for its hello. Throws LoadError with the
    // child's own reason (the library cannot be opened) or how it ended.
    ChildConnection(const ChildLaunch& launch, const std::filesystem::path& library, std::size_t memory_limit_bytes);
    // Kills the child if it still runs.
    ~ChildConnection();
    ChildConnection(const ChildConnection&) = delete;
    ChildConnection& operator=(const ChildConnection&) = delete;

    const std::string& component_name() const { return component_name_; }
    const std::string& version() const { return version_; }
    int pid() const { return process_.pid(); }
    // Running and not being killed: a child the host killed is not used any more, even in the
    // moment before it is reaped.
    bool alive() const { return alive_.load() && !killed_.load(); }
    // How it ended (once it has).
    std::string end() const;

    // Starts the watching thread; events and the end go to `listener` from then on.
    void listen(Listener listener);
    // Sends a command and waits up to `timeout` for its Done; fields past ok and message go
    // to `more`. A child that does not answer in time is killed.
    Result call(Message command, std::chrono::milliseconds timeout, std::vector<std::string>* more = nullptr);
    // While the component is ACTIVE: a watchdog (0: none) and a periodic save (0: none).
    void watch(std::chrono::milliseconds watchdog, std::chrono::milliseconds save_every);
    void unwatch();
    // The newest state saved: by the periodic save, or as remembered after a stop.
    SavedState last_saved() const;
    void remember_saved(std::optional<std::string> state);
    // Kills it (SIGKILL); `reason` is how its end is told ("..., so the host killed ...").
    void kill(const std::string& reason);
    std::vector<ChannelRefusals> refusals() const;
    // Asks it to exit; kills it when it has not within `timeout`. True when it exited as asked.
    bool exit(std::chrono::milliseconds timeout);

private:
    void watch_loop();
    void on_message(const Message& message);
    // False once the process has ended, even if its socket stays open (a process it forked
    // may hold it).
    bool on_tick(std::chrono::steady_clock::time_point now);
    std::string killed_text() const;  // with mutex_ held
    bool send(const Message& message);

    ChildProcess process_;
    MessageReader reader_;
    const std::filesystem::path private_directory_;
    std::string component_name_;
    std::string version_;
    std::atomic<bool> alive_{true};
    std::atomic<bool> killed_{false};
    std::atomic<bool> exiting_{false};

    std::mutex send_mutex_;
    std::mutex call_mutex_;  // one command at a time

    mutable std::mutex mutex_;  // guards what follows
    std::condition_variable answered_;
    Listener listener_;
    std::optional<Message> reply_;
    bool waiting_ = false;
    std::string kill_reason_;
    std::string last_words_;
    std::string end_;
    std::chrono::milliseconds watchdog_{0};
    std::chrono::milliseconds save_every_{0};
    std::chrono::steady_clock::time_point last_pong_{};
    std::chrono::steady_clock::time_point last_ping_{};
    std::chrono::steady_clock::time_point last_save_{};
    std::chrono::steady_clock::time_point last_reap_check_{};
    SavedState saved_;
    std::vector<ChannelRefusals> refusals_;

    std::thread watcher_;
};

}  // namespace diddy::host::isolation
