#pragma once
// What the host hands each component: the bus, its config, a logger, a clock, timers.
//
// Threading: every handler and timer of one component runs on that component's own
// thread, one at a time, so a component needs no locks for its own state, and a slow
// component never delays another. publish() may be called from any thread.
//
// Lifetime: subscribe() and every() are called from on_start() (or from a handler).
// The host drops them all when the component stops and before its library is unloaded;
// the next on_start() makes them anew.

#include "diddy/clock.hpp"
#include "diddy/config.hpp"
#include "diddy/encoded.hpp"
#include "diddy/robot_name.hpp"

#include <diddy/wire_check.hpp>  // generated with the types: checks a message before LCM decodes it

#include <spdlog/logger.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace diddy {

// The bytes of one message, valid for the duration of the handler call.
struct RawMessage {
    const std::string& channel;
    const void* data;
    std::size_t size;
};

class Context {
public:
    using RawHandler = std::function<void(const RawMessage&)>;

    virtual ~Context() = default;

    // The instance name: unique within the host, and the name of its config section.
    virtual const std::string& name() const = 0;
    // The robot this instance serves: its table's `robot`, else [host] robot; "" for the robot
    // with no name (docs/bus-contract.md, "Robots").
    virtual const std::string& robot() const = 0;
    virtual const Config& config() const = 0;
    virtual spdlog::logger& log() = 0;
    virtual const Clock& clock() const = 0;

    virtual void publish_raw(const std::string& channel, const void* data, std::size_t size) = 0;
    virtual void subscribe_raw(const std::string& channel, RawHandler handler) = 0;
    // Runs tick every period of the host's clock on the component's thread, first one period
    // from now. With sim time on that is simulated time: in lockstep a 250 ms timer fires
    // every 25 steps of 10 ms, deterministically, and not at all while the simulation waits.
    virtual void every(std::chrono::microseconds period, std::function<void()> tick) = 0;
    // The same by the wall clock, whatever the host's clock: for what must happen in real
    // time even when simulated time stands still (the simulator's own stepping, a watchdog).
    virtual void every_wall_clock(std::chrono::microseconds period, std::function<void()> tick) = 0;
    // Runs `then` on the component's thread once the host's components have handled every
    // message delivered to them so far, and everything those handlers published in turn: what
    // a lockstep simulator waits for after a step, so that the next step never races the last.
    // Only this process's work counts: a message on its way to or from another process (an
    // isolated instance, another host, diddy-dbwriter) is not waited for, nor is any with
    // [host] in_host_delivery = false until LCM has handed it over.
    virtual void when_settled(std::function<void()> then) = 0;
    // Shows a problem in the component's status (diddy-ctl list) while it keeps running,
    // e.g. "no measurement for 612 ms: robot stopped"; "" clears it. Any thread.
    virtual void report_problem(const std::string& problem) = 0;
    // Counts (per channel, in the component's status) and logs a message that could not be
    // decoded; the handler is not called.
    virtual void report_malformed(const std::string& channel, std::size_t size, const std::string& why) = 0;
    // Counts and logs a message that decoded but cannot be true (a sample stamped far in the
    // future, a clock that jumps): the component refuses it and says why.
    virtual void report_implausible(const std::string& channel, const std::string& why) = 0;

    // This instance's robot's channel of a per-robot base: channel(channel::engine_power) is
    // "DIDDY_ENGINE_POWER/r1" for robot r1, "DIDDY_ENGINE_POWER" for the robot with no name.
    std::string channel(std::string_view base) const { return channel::for_robot(base, robot()); }

    // Encodes an LCM-generated message (diddy/encoded.hpp) and publishes it on channel.
    template <class Message>
    void publish(const std::string& channel, const Message& message) {
        with_encoded(message, [&](const void* data, std::size_t size) { publish_raw(channel, data, size); });
    }

    // Calls handler with every well-formed Message received on channel. The bytes are
    // checked before LCM decodes them (diddy/wire_check.hpp), so no packet of any content
    // can make the decoder throw or allocate more than a small multiple of its size.
    template <class Message>
    void subscribe(const std::string& channel, std::function<void(const Message&)> handler) {
        subscribe_raw(channel, [this, handler = std::move(handler)](const RawMessage& raw) {
            Message message;
            std::string why;
            if (!wire::decode(raw.data, raw.size, message, &why)) {
                report_malformed(raw.channel, raw.size, why);
                return;
            }
            handler(message);
        });
    }
};

}  // namespace diddy
