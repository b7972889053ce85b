// The clock as far as a component's queue has got: with sim time on, the newest DIDDY_CLOCK
// tick the component handled, never ahead of the host's clock; with sim time off, the host's.

#include <diddy/encoded.hpp>
#include <diddy/queue_clock.hpp>

#include <spdlog/logger.h>

#include <catch2/catch.hpp>

#include <map>

namespace {

class TestClock final : public diddy::Clock {
public:
    explicit TestClock(bool simulated) : simulated_(simulated) {}
    int64_t now_utime() const override { return now; }
    bool simulated() const override { return simulated_; }
    int64_t now = 0;

private:
    bool simulated_;
};

// Just enough of a host: it keeps the handlers, and a test delivers messages to them.
class TestContext final : public diddy::Context {
public:
    explicit TestContext(bool simulated) : clock_(simulated), logger_("test") {}
    const std::string& name() const override { return name_; }
    const std::string& robot() const override { return robot_; }
    const diddy::Config& config() const override { return config_; }
    spdlog::logger& log() override { return logger_; }
    const diddy::Clock& clock() const override { return clock_; }
    void publish_raw(const std::string&, const void*, std::size_t) override {}
    void subscribe_raw(const std::string& channel, RawHandler handler) override { handlers_[channel] = handler; }
    void every(std::chrono::microseconds, std::function<void()>) override {}
    void every_wall_clock(std::chrono::microseconds, std::function<void()>) override {}
    void when_settled(std::function<void()> then) override { then(); }
    void report_problem(const std::string&) override {}
    void report_malformed(const std::string&, std::size_t, const std::string&) override {}
    void report_implausible(const std::string&, const std::string&) override {}

    void deliver_tick(int64_t utime) {
        diddy::sim_clock_t tick{};
        tick.utime = utime;
        const std::string bytes = *diddy::encoded(tick);
        const std::string channel = diddy::channel::clock;
        handlers_.at(channel)({channel, bytes.data(), bytes.size()});
    }
    bool subscribed(const std::string& channel) const { return handlers_.count(channel) != 0; }

    TestClock clock_;

private:
    std::string name_ = "test";
    std::string robot_;
    diddy::Config config_;
    spdlog::logger logger_;
    std::map<std::string, RawHandler> handlers_;
};

}  // namespace

TEST_CASE("queue clock: with sim time, the newest tick handled, never ahead of the host", "[queue_clock]") {
    TestContext context(true);
    diddy::QueueClock clock(context);
    clock.start();
    context.clock_.now = 5'000'000;
    CHECK(clock.now_utime() == 5'000'000);  // no tick handled yet: the host's
    context.deliver_tick(4'000'000);
    // The host has heard up to 5 s; this component's queue only up to 4 s: its silences
    // are judged at 4 s, where its samples are.
    CHECK(clock.now_utime() == 4'000'000);
    context.deliver_tick(6'000'000);  // a tick the host refused (or has not applied yet)
    CHECK(clock.now_utime() == 5'000'000);
    context.clock_.now = 1'000'000;  // a new run: the clock went back
    context.deliver_tick(1'000'000);
    CHECK(clock.now_utime() == 1'000'000);
}

TEST_CASE("queue clock: with sim time off, the host's clock, and no subscription", "[queue_clock]") {
    TestContext context(false);
    diddy::QueueClock clock(context);
    clock.start();
    CHECK_FALSE(context.subscribed(diddy::channel::clock));
    context.clock_.now = 1'234;
    CHECK(clock.now_utime() == 1'234);
}
