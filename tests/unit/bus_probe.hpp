#pragma once
// Test helpers: paths of the test components, and a probe that pings the echo component
// over a Bus and waits for its answer.

#include "bus.hpp"

#include <diddy/engine_power_t.hpp>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>

namespace diddy::test {

inline std::filesystem::path test_component(const std::string& name) {
    return std::filesystem::path(TEST_COMPONENT_DIR) / (name + ".so");
}

// A fresh directory under the system temp directory, removed at the end of the test.
class ScratchDirectory {
public:
    ScratchDirectory();
    ~ScratchDirectory();
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

class EchoProbe {
public:
    // robot: ping an echo that serves it, on TEST_PING/ROBOT ("" for the bare TEST_PING).
    explicit EchoProbe(runtime::Bus& bus, std::string robot = "");
    ~EchoProbe();
    // Sends a ping with this x and returns the pong, or nullopt after timeout.
    std::optional<diddy::engine_power_t> ping(double x = 0.0,
                                              std::chrono::milliseconds timeout = std::chrono::milliseconds(2000),
                                              int8_t action = 1 /* command_t::GOTO */);
    // Sends raw bytes on a channel.
    void send_raw(const std::string& channel, const std::string& bytes);

private:
    runtime::Bus& bus_;
    const std::string robot_;
    runtime::Bus::SubscriptionId subscription_;
    std::mutex mutex_;
    std::condition_variable arrived_;
    std::deque<diddy::engine_power_t> pongs_;
    int64_t next_ping_ = 1;
};

}  // namespace diddy::test
