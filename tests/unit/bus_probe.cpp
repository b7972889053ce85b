#include "bus_probe.hpp"

#include <diddy/robot_name.hpp>

#include <diddy/command_t.hpp>

#include <random>

namespace diddy::test {

ScratchDirectory::ScratchDirectory() {
    std::random_device random;
    path_ = std::filesystem::temp_directory_path() / ("diddy-test." + std::to_string(random()));
    std::filesystem::create_directories(path_);
}

ScratchDirectory::~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

EchoProbe::EchoProbe(runtime::Bus& bus, std::string robot) : bus_(bus), robot_(std::move(robot)) {
    subscription_ = bus_.subscribe(channel::for_robot("TEST_PONG", robot_), [this](const std::string&, const void* data,
                                                                                   std::size_t size) {
        diddy::engine_power_t pong;
        if (pong.decode(data, 0, static_cast<int>(size)) < 0) return;
        std::lock_guard lock(mutex_);
        pongs_.push_back(pong);
        arrived_.notify_all();
    });
}

EchoProbe::~EchoProbe() { bus_.unsubscribe(subscription_); }

std::optional<diddy::engine_power_t> EchoProbe::ping(double x, std::chrono::milliseconds timeout, int8_t action) {
    diddy::command_t ping{};
    ping.utime = next_ping_++;
    ping.action = action;
    ping.x = x;
    bus_.publish(channel::for_robot("TEST_PING", robot_), ping);
    std::unique_lock lock(mutex_);
    const bool answered = arrived_.wait_for(lock, timeout, [&] {
        while (!pongs_.empty() && pongs_.front().utime != ping.utime) pongs_.pop_front();  // stale answers
        return !pongs_.empty();
    });
    if (!answered) return std::nullopt;
    auto pong = pongs_.front();
    pongs_.pop_front();
    return pong;
}

void EchoProbe::send_raw(const std::string& channel, const std::string& bytes) {
    bus_.publish(channel, bytes.data(), bytes.size());
}

}  // namespace diddy::test
