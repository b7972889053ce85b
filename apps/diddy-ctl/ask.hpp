#pragma once
// How diddy-ctl asks a fleet component and waits for its answer or its report: move and traffic
// ask the traffic component (traffic_command.cpp), task the dispatcher (task_command.cpp).

#include "bus.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

namespace diddy::ctl {

// The first message a subscription hears that `wanted` accepts, within `timeout`. `send`, when
// given, is called once subscribed and again every half second until then: a request lost on a
// busy bus (UDP drops what a full receive buffer cannot hold) is sent again with the same id,
// and the component answers a resend as it answered the first.
template <class Message>
std::optional<Message> first(runtime::Bus& bus, const std::string& channel, std::chrono::milliseconds timeout,
                             const std::function<bool(const Message&)>& wanted,
                             const std::function<void()>& send = {}) {
    std::mutex mutex;
    std::condition_variable heard;
    std::optional<Message> found;
    const auto id = bus.subscribe<Message>(channel, [&](const Message& message) {
        if (!wanted(message)) return;
        std::lock_guard lock(mutex);
        if (!found) found = message;
        heard.notify_all();
    });
    std::optional<Message> result;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    {
        std::unique_lock lock(mutex);
        while (!found && std::chrono::steady_clock::now() < deadline) {
            if (send) {
                lock.unlock();
                send();
                lock.lock();
            }
            heard.wait_until(lock, std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(500)),
                             [&] { return found.has_value(); });
        }
        result = found;
    }
    bus.unsubscribe(id);
    return result;
}

}  // namespace diddy::ctl
