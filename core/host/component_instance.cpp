#include "component_instance.hpp"

#include "queued_message.hpp"

#include "diddy/log_throttle.hpp"

#include <exception>
#include <future>
#include <stdexcept>

namespace diddy::host {

namespace {

// Runs a component's code, turning whatever it throws into a failed Result.
template <class Hook>
Result guarded(const char* hook_name, Hook&& hook) {
    try {
        return hook();
    } catch (const std::exception& error) {
        return Result::failure(std::string(hook_name) + " threw: " + error.what());
    } catch (...) {
        return Result::failure(std::string(hook_name) + " threw an exception that is not a std::exception");
    }
}

}  // namespace

ComponentInstance::ComponentInstance(std::string name, std::filesystem::path path, runtime::Bus& bus,
                                     const Clock& clock, SimClock* sim_clock, std::shared_ptr<spdlog::logger> logger,
                                     InstanceSettings settings, FailureReporter on_failure, ProblemReporter on_problem,
                                     std::filesystem::path private_directory)
    : name_(std::move(name)),
      path_(std::move(path)),
      bus_(bus),
      clock_(clock),
      sim_clock_(sim_clock),
      logger_(std::move(logger)),
      settings_(settings),
      on_failure_(std::move(on_failure)),
      on_problem_(std::move(on_problem)),
      private_directory_(std::move(private_directory)) {}

ComponentInstance::~ComponentInstance() {
    if (!wedged_) {
        deactivate(settings_.hook_timeout);
    }
    if (!wedged_) {
        unload();
    } else {
        // Code of this library may still be running: leak it rather than unmap it under that code.
        (void)library_.release();
        (void)executor_.release();
    }
}

Result ComponentInstance::construct(std::unique_ptr<ComponentLibrary> library, Config config, std::string robot) {
    if (!library) {
        try {
            library = ComponentLibrary::open(path_, private_directory_);
        } catch (const LoadError& error) {
            return Result::failure(error.what());
        }
    }
    library_ = std::move(library);
    config_ = std::move(config);
    robot_ = std::move(robot);
    const auto& descriptor = library_->descriptor();
    version_ = descriptor.version != nullptr ? descriptor.version : "";
    load_.fetch_add(1, std::memory_order_acq_rel);
    Result created = guarded("the constructor", [&] {
        object_ = static_cast<Component*>(descriptor.create(static_cast<Context*>(this)));
        return object_ != nullptr ? Result::success() : Result::failure("create returned no component");
    });
    if (!created.ok) {
        library_->close();
        library_.reset();
        return created;
    }
    // Every key the constructor asked for is known; anything else in the table is a typo.
    if (std::string problem = config_.unknown_keys_problem(); !problem.empty()) {
        unload();
        return Result::failure(problem);
    }
    return created;
}

Result ComponentInstance::start() {
    if (object_ == nullptr) {
        return Result::failure("not loaded");
    }
    executor_ = std::make_unique<Executor>(settings_.queue_limit, settings_.shared_thread);
    executor_->set_error_handler([this, load = load()](const std::string& what) {
        // The host stops a component whose handler threw; it decides on its own thread.
        on_failure_(name_, load, "a handler threw: " + what);
    });
    executor_->set_drop_handler([this, total = dropped_for_queue_](uint64_t dropped) {
        total->fetch_add(1, std::memory_order_relaxed);
        if (worth_logging(dropped)) {
            logger_->warn("its queue is full ({} messages waiting): dropped the oldest message, {} so far; the "
                          "component is slower than its input", settings_.queue_limit, dropped);
        }
    });
    executor_->set_handoff_handler([this](std::chrono::milliseconds blocked) {
        logger_->warn("its handler held the host's shared thread for {} ms: it runs on a thread of its own from now "
                      "on, until it is started again, so that the other components go on; a handler that slow makes "
                      "a lockstep run depend on timing (make it quicker, or raise [host] shared_thread_handoff_ms)",
                      blocked.count());
    });
    executor_->start();
    if (sim_clock_ != nullptr) {
        Executor* executor = executor_.get();
        // On the thread that delivers the tick (the bus's, or with in-host delivery the
        // simulator's), one call at a time. Every due time, and every step back (a restarted
        // simulator), which the executor needs to count its timers from there.
        runtime::WorkInFlight* work = &bus_.work_in_flight();
        clock_listener_ = sim_clock_->add_listener(
            [executor, work, last = sim_clock_->now_utime()](int64_t utime) mutable {
                // The timers' run is work in flight: a lockstep step waits for what they publish.
                if (utime >= executor->next_simulated_due() || utime < last) executor->advance_to(utime, work->begin());
                last = utime;
            });
    }
    // on_start runs on the component's own thread, so no handler runs beside it.
    auto done = std::make_shared<std::promise<Result>>();
    auto outcome = done->get_future();
    executor_->post([this, done] { done->set_value(guarded("on_start", [&] { return object_->on_start(); })); });
    if (outcome.wait_for(settings_.hook_timeout) != std::future_status::ready) {
        deactivate(std::chrono::milliseconds(0));
        return Result::failure("on_start did not return within " + std::to_string(settings_.hook_timeout.count()) +
                               " ms");
    }
    Result result = outcome.get();
    if (!result.ok) {
        deactivate(settings_.hook_timeout);
    }
    return result;
}

Result ComponentInstance::stop() {
    deactivate(settings_.hook_timeout);
    if (wedged_) {
        return Result::failure("a handler was still running " + std::to_string(settings_.hook_timeout.count()) +
                               " ms after stop; its library stays loaded (code that runs cannot be unloaded)");
    }
    return guarded("on_stop", [&] { return object_->on_stop(); });
}

void ComponentInstance::deactivate(std::chrono::milliseconds wait_for_handler) {
    // Stop the thread first: then no handler can subscribe anew while we unsubscribe.
    if (executor_ && !executor_->stop(wait_for_handler)) {
        wedged_ = true;
    }
    if (clock_listener_) {
        sim_clock_->remove_listener(*clock_listener_);  // returns once no call to it runs
        clock_listener_.reset();
    }
    bus_.work_in_flight().forget(settle_waiter_);  // returns once no call back to it runs
    std::vector<runtime::Bus::SubscriptionId> subscriptions;
    {
        std::lock_guard lock(subscriptions_mutex_);
        subscriptions.swap(subscriptions_);
    }
    for (auto id : subscriptions) {
        bus_.unsubscribe(id);  // returns once no delivery to it is under way
    }
}

std::optional<std::string> ComponentInstance::save_state(std::string& error) {
    std::optional<std::string> saved;
    Result result = guarded("save_state", [&] {
        saved = object_->save_state();
        return Result::success();
    });
    if (!result.ok) {
        error = result.message;
        return std::nullopt;
    }
    return saved;
}

Result ComponentInstance::restore_state(const std::string& saved) {
    return guarded("restore_state", [&] { return object_->restore_state(saved); });
}

ComponentLibrary::Unload ComponentInstance::unload() {
    if (wedged_) {
        return {false, "its code is still running, so its library stays loaded"};
    }
    if (object_ != nullptr) {
        Result destroyed = guarded("the destructor", [&] {
            library_->descriptor().destroy(object_);
            return Result::success();
        });
        object_ = nullptr;
        if (!destroyed.ok) {
            logger_->error("{}", destroyed.message);
        }
    }
    executor_.reset();
    if (!library_) {
        return {true, {}};
    }
    auto result = library_->close();
    library_.reset();
    return result;
}

bool ComponentInstance::run_on_thread(Executor::Task task) {
    if (!executor_ || !executor_->running()) return false;
    executor_->post(std::move(task));
    return true;
}

void ComponentInstance::require_running(const char* what) const {
    if (!executor_ || !executor_->running()) {
        throw std::logic_error(std::string(what) + " may be called only from on_start() or a handler: the host drops "
                               "subscriptions and timers at stop and on_start() makes them anew");
    }
}

void ComponentInstance::publish_raw(const std::string& channel, const void* data, std::size_t size) {
    if (bus_.publish(channel, data, size) != 0) {
        const auto failures = ++publish_failures_;
        if (worth_logging(failures)) {
            logger_->warn("publishing on {} failed ({} failures so far)", channel, failures);
        }
    }
}

void ComponentInstance::subscribe_raw(const std::string& channel, RawHandler handler) {
    require_running("subscribe()");
    // What its messages share: the bus delivers only this channel to it, so a message's
    // channel is the subscription's, not a copy of its own.
    auto subscription =
        std::make_shared<const QueuedMessage::Subscription>(QueuedMessage::Subscription{channel, std::move(handler), queued_bytes_});
    Executor* executor = executor_.get();
    runtime::WorkInFlight* work = &bus_.work_in_flight();
    std::lock_guard lock(subscriptions_mutex_);
    subscriptions_.push_back(bus_.subscribe(
        channel, [this, executor, subscription, work](const std::string& from, const void* data, std::size_t size) {
            // A component slower than its input holds its messages: in count (the executor's
            // limit) and in bytes, so that large ones cannot pile up gigabytes.
            if (subscription->queued_bytes->load(std::memory_order_relaxed) + size > settings_.queue_byte_limit) {
                if (worth_logging(++dropped_for_bytes_)) {
                    logger_->warn("{} bytes of messages wait for it already: dropped one on {}, {} so far; the "
                                  "component is slower than its input", settings_.queue_byte_limit, from,
                                  dropped_for_bytes_.load());
                }
                return;
            }
            // Copied off the publishing (or receive) thread, in one allocation; the handler runs
            // later on the component's thread. The token goes with the message until its
            // handler has run, or it is dropped.
            executor->post(QueuedMessage::copy(subscription, data, size), work->begin());
        }));
}

void ComponentInstance::every(std::chrono::microseconds period, std::function<void()> tick) {
    require_running("every()");
    if (sim_clock_ != nullptr) {
        executor_->every_simulated(period, sim_clock_->now_utime(), std::move(tick));
    } else {
        executor_->every(period, std::move(tick));
    }
}

void ComponentInstance::every_wall_clock(std::chrono::microseconds period, std::function<void()> tick) {
    require_running("every_wall_clock()");
    executor_->every(period, std::move(tick));
}

void ComponentInstance::when_settled(std::function<void()> then) {
    require_running("when_settled()");
    Executor* executor = executor_.get();
    // Queued, never run inline: the caller's own handler is still running.
    // Called once (a waiter's callback is dropped after its call): it hands `then` on, not a copy.
    bus_.work_in_flight().when_idle(settle_waiter_,
                                    [executor, then = std::move(then)]() mutable { executor->post(std::move(then)); });
}

void ComponentInstance::report_malformed(const std::string& channel, std::size_t size, const std::string& why) {
    log_malformed(refusals_, *logger_, channel, size, why);
}

void ComponentInstance::report_implausible(const std::string& channel, const std::string& why) {
    log_implausible(refusals_, *logger_, channel, why);
}

}  // namespace diddy::host
