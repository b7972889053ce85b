#pragma once
// One component instance: its library, its object, its context and its thread.
// This is mechanism only: ComponentHost decides when each step runs and which state
// follows. Every step catches what the component throws and returns it as a Result.

#include "bus.hpp"
#include "component_library.hpp"
#include "executor.hpp"
#include "sim_clock.hpp"

#include "diddy/component.hpp"
#include "diddy/config.hpp"
#include "diddy/refusals.hpp"

#include <spdlog/logger.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace diddy::host {

struct InstanceSettings {
    std::chrono::milliseconds hook_timeout = kDefaultHookTimeout;
    std::size_t queue_limit = 10000;                  // messages waiting for one component
    std::size_t queue_byte_limit = 16 * 1024 * 1024;  // and their bytes
};

class ComponentInstance final : private Context {
public:
    // Both are called from the component's own thread; the receiver hands them to the host's
    // control thread. `load` is the load they come from (see load()): a report of the code
    // before a reload must not touch the code after it.
    using FailureReporter = std::function<void(const std::string& name, uint64_t load, const std::string& why)>;
    using ProblemReporter = std::function<void(const std::string& name, uint64_t load, const std::string& problem)>;

    // sim_clock: the host's SimClock when sim time is on (then `clock` is it), else null.
    ComponentInstance(std::string name, std::filesystem::path path, runtime::Bus& bus, const Clock& clock,
                      SimClock* sim_clock, std::shared_ptr<spdlog::logger> logger, InstanceSettings settings,
                      FailureReporter on_failure, ProblemReporter on_problem);
    ~ComponentInstance() override;

    const std::string& name() const override { return name_; }
    const std::filesystem::path& path() const { return path_; }
    const std::string& version() const { return version_; }
    bool loaded() const { return object_ != nullptr; }
    // Counts the component objects constructed: 1 for the first, +1 at every reload or restart.
    uint64_t load() const { return load_.load(std::memory_order_acquire); }
    // A handler or hook that never returned: the code is still running, so it can never be unloaded.
    bool wedged() const { return wedged_; }

    // Takes an opened library and constructs the component from it with this config. Fails
    // (and destroys it again) when the config holds a key the component never asked for.
    Result construct(std::unique_ptr<ComponentLibrary> library, Config config);
    // Starts the component's thread and runs on_start() there.
    Result start();
    // Drops subscriptions and timers, waits for the running handler, then runs on_stop().
    Result stop();
    std::optional<std::string> save_state(std::string& error);
    Result restore_state(const std::string& saved);
    // Destroys the component and closes its library; says whether the code left memory.
    ComponentLibrary::Unload unload();

    // What it refused on its subscriptions, per channel.
    std::vector<ChannelRefusals> refusals() const { return refusals_.snapshot(); }

private:
    // diddy::Context, as the component sees it.
    const Config& config() const override { return config_; }
    spdlog::logger& log() override { return *logger_; }
    const Clock& clock() const override { return clock_; }
    void publish_raw(const std::string& channel, const void* data, std::size_t size) override;
    void subscribe_raw(const std::string& channel, RawHandler handler) override;
    void every(std::chrono::microseconds period, std::function<void()> tick) override;
    void every_wall_clock(std::chrono::microseconds period, std::function<void()> tick) override;
    void report_malformed(const std::string& channel, std::size_t size, const std::string& why) override;
    void report_implausible(const std::string& channel, const std::string& why) override;
    void report_problem(const std::string& problem) override { on_problem_(name_, load(), problem); }

    void require_running(const char* what) const;
    void deactivate(std::chrono::milliseconds wait_for_handler);

    const std::string name_;
    const std::filesystem::path path_;
    Config config_;
    runtime::Bus& bus_;
    const Clock& clock_;
    SimClock* sim_clock_;
    std::shared_ptr<spdlog::logger> logger_;
    const InstanceSettings settings_;
    FailureReporter on_failure_;
    ProblemReporter on_problem_;

    std::unique_ptr<ComponentLibrary> library_;
    Component* object_ = nullptr;
    std::string version_;
    std::unique_ptr<Executor> executor_;
    std::mutex subscriptions_mutex_;
    std::vector<runtime::Bus::SubscriptionId> subscriptions_;
    std::optional<SimClock::ListenerId> clock_listener_;  // feeds the simulated timers while it runs
    bool wedged_ = false;
    std::atomic<uint64_t> load_{0};
    Refusals refusals_;
    std::atomic<uint64_t> publish_failures_{0};
    std::shared_ptr<std::atomic<std::size_t>> queued_bytes_ = std::make_shared<std::atomic<std::size_t>>(0);
    std::atomic<uint64_t> dropped_for_bytes_{0};
};

}  // namespace diddy::host
