#pragma once
// One component instance in this process: its library, its object, its context and its
// thread. Every step catches what the component throws and returns it as a Result. A child
// host runs its isolated component in one of these too.

#include "bus.hpp"
#include "component_library.hpp"
#include "executor.hpp"
#include "instance.hpp"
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
    // Its work runs on this thread in turn with the host's other components (it outlives the
    // instance); null: on a thread of its own.
    SharedThread* shared_thread = nullptr;
};

class ComponentInstance final : public Instance, private Context {
public:
    // private_directory: where the private copy of its library goes when construct() opens it.
    // sim_clock: the host's SimClock when sim time is on (then `clock` is it), else null.
    ComponentInstance(std::string name, std::filesystem::path path, runtime::Bus& bus, const Clock& clock,
                      SimClock* sim_clock, std::shared_ptr<spdlog::logger> logger, InstanceSettings settings,
                      FailureReporter on_failure, ProblemReporter on_problem,
                      std::filesystem::path private_directory = {});
    ~ComponentInstance() override;

    const std::string& name() const override { return name_; }
    const std::string& robot() const override { return robot_; }
    const std::filesystem::path& path() const override { return path_; }
    const std::string& version() const override { return version_; }
    bool loaded() const override { return object_ != nullptr; }
    uint64_t load() const override { return load_.load(std::memory_order_acquire); }
    bool wedged() const override { return wedged_; }

    Result construct(std::unique_ptr<ComponentLibrary> library, Config config, std::string robot) override;
    Result start() override;
    Result stop() override;
    std::optional<std::string> save_state(std::string& error) override;
    Result restore_state(const std::string& saved) override;
    ComponentLibrary::Unload unload() override;
    std::vector<ChannelRefusals> refusals() const override { return refusals_.snapshot(); }
    uint64_t dropped() const override { return dropped_for_queue_->load() + dropped_for_bytes_.load(); }

    // Runs `task` on the component's own thread, after what waits there; false when it does
    // not run (not ACTIVE). A child host answers its host's watchdog this way.
    bool run_on_thread(Executor::Task task);

private:
    // diddy::Context, as the component sees it.
    const Config& config() const override { return config_; }
    spdlog::logger& log() override { return *logger_; }
    const Clock& clock() const override { return clock_; }
    void publish_raw(const std::string& channel, const void* data, std::size_t size) override;
    void subscribe_raw(const std::string& channel, RawHandler handler) override;
    void every(std::chrono::microseconds period, std::function<void()> tick) override;
    void every_wall_clock(std::chrono::microseconds period, std::function<void()> tick) override;
    void when_settled(std::function<void()> then) override;
    void report_malformed(const std::string& channel, std::size_t size, const std::string& why) override;
    void report_implausible(const std::string& channel, const std::string& why) override;
    void report_problem(const std::string& problem) override { on_problem_(name_, load(), problem); }

    void require_running(const char* what) const;
    void deactivate(std::chrono::milliseconds wait_for_handler);

    const std::string name_;
    const std::filesystem::path path_;
    Config config_;
    std::string robot_;
    runtime::Bus& bus_;
    const Clock& clock_;
    SimClock* sim_clock_;
    std::shared_ptr<spdlog::logger> logger_;
    const InstanceSettings settings_;
    FailureReporter on_failure_;
    ProblemReporter on_problem_;
    const std::filesystem::path private_directory_;

    std::unique_ptr<ComponentLibrary> library_;
    Component* object_ = nullptr;
    std::string version_;
    std::unique_ptr<Executor> executor_;
    std::mutex subscriptions_mutex_;
    std::vector<runtime::Bus::SubscriptionId> subscriptions_;
    std::optional<SimClock::ListenerId> clock_listener_;  // feeds the simulated timers while it runs
    const runtime::WorkInFlight::WaiterId settle_waiter_ = bus_.work_in_flight().new_waiter();
    bool wedged_ = false;
    std::atomic<uint64_t> load_{0};
    Refusals refusals_;
    std::atomic<uint64_t> publish_failures_{0};
    std::shared_ptr<std::atomic<std::size_t>> queued_bytes_ = std::make_shared<std::atomic<std::size_t>>(0);
    std::atomic<uint64_t> dropped_for_bytes_{0};
    // Its executors' drops, over every start (an executor is made at each): shared with the
    // drop handler, which may run on a publishing thread.
    std::shared_ptr<std::atomic<uint64_t>> dropped_for_queue_ = std::make_shared<std::atomic<uint64_t>>(0);
};

}  // namespace diddy::host
