#pragma once
// The base of a sensor component (raw readings in, measurements out on DIDDY_MEASUREMENT),
// with what every one shares: it numbers the measurements of its sensor (+1 each,
// so gaps reveal loss downstream) within a session of its own (new at its first start, kept
// across a reload, so the numbering never restarts and another run's never mixes with it),
// takes only the raw samples of its own sensor when several share a channel, refuses raw
// samples stamped implausibly far ahead of its clock, and counts and logs the readings it
// rejects without flooding the log.

#include <diddy/channels.hpp>
#include <diddy/clock.hpp>
#include <diddy/component.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/measurement_message.hpp>
#include <diddy/random_id.hpp>
#include <diddy/refusals.hpp>

#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace diddy {

class SensorComponent : public diddy::Component {
public:
    // The sensor's name in its measurements: config `sensor`, else the instance name.
    // input_sensor: the raw samples it takes, by their `sensor` field; "" takes every one.
    // max_ahead_ms, max_behind_ms: a raw sample stamped further ahead of the host's clock, or
    // further behind it, is refused.
    explicit SensorComponent(diddy::Context& context)
        : Component(context),
          sensor_(config().get<std::string>("sensor", context.name())),
          input_sensor_(config().get<std::string>("input_sensor", "")),
          max_ahead_us_(config().get<int64_t>("max_ahead_ms", 1000, diddy::duration_ms()) * 1000),
          max_behind_us_(config().get<int64_t>("max_behind_ms", 10000, diddy::duration_ms()) * 1000),
          session_(diddy::random_id()) {}

    // "LAST_SEQ SESSION"
    std::optional<std::string> save_state() override {
        return std::to_string(last_seq_) + " " + std::to_string(session_);
    }
    diddy::Result restore_state(const std::string& saved) override {
        std::istringstream text(saved);
        int64_t last_seq = 0;
        int64_t session = 0;
        if (!(text >> last_seq >> session)) {
            return diddy::Result::failure("cannot restore the sensor's numbering from '" + saved +
                                          "' (expected LAST_SEQ SESSION)");
        }
        last_seq_ = last_seq;
        session_ = session;
        return diddy::Result::success();
    }

protected:
    // True when a raw sample from the sensor of this name is this component's to take. The
    // others belong to another instance on the same channel: ignored, neither counted nor logged.
    bool from_input_sensor(const std::string& raw_sensor) const {
        return input_sensor_.empty() || raw_sensor == input_sensor_;
    }

    // False (and counted, with the reason) when a raw sample's utime lies more than
    // max_ahead_ms ahead of the host's clock (it cannot have been measured yet, and a
    // measurement stamped in the future would make the pathfinder refuse every real one) or
    // more than max_behind_ms behind it (not of this run).
    bool plausible(const std::string& channel, int64_t raw_utime) {
        if (!diddy::utime_in_range(raw_utime)) {
            context().report_implausible(channel, "a sample stamped utime " + std::to_string(raw_utime) +
                                                      ", beyond any clock");
            return false;
        }
        const int64_t now = context().clock().now_utime();
        const int64_t ahead = raw_utime - now;  // both within 2^53 of 0: no overflow
        if (now <= 0 || (ahead <= max_ahead_us_ && -ahead <= max_behind_us_)) {
            return true;  // before the first clock tick there is nothing to compare with
        }
        const bool future = ahead > 0;
        const long long off_ms = static_cast<long long>((future ? ahead : -ahead) / 1000);
        context().report_implausible(
            channel, "a sample stamped utime " + std::to_string(raw_utime) + ", " + std::to_string(off_ms) +
                         (future ? " ms ahead of the clock (max_ahead_ms = " + std::to_string(max_ahead_us_ / 1000)
                                 : " ms behind the clock (max_behind_ms = " + std::to_string(max_behind_us_ / 1000)) +
                         ")");
        return false;
    }

    // Publishes the next measurement on DIDDY_MEASUREMENT, stamped with the raw sample's utime.
    void publish_measurement(int64_t utime, const std::vector<std::pair<const char*, double>>& values) {
        context().publish(context().channel(diddy::channel::measurement),
                          measurement_message(utime, sensor_, ++last_seq_, session_, context().clock().simulated(), values));
    }

    // Counts a reading that cannot become a measurement; logs the first and every 1000th.
    void reject(const std::string& why) {
        if (diddy::worth_logging(++rejected_)) {
            log().warn("rejected a reading: {}; {} so far", diddy::printable(why), rejected_);
        }
    }

private:
    const std::string sensor_;
    const std::string input_sensor_;  // "" = every sensor's samples
    const int64_t max_ahead_us_;
    const int64_t max_behind_us_;
    int64_t session_;
    int64_t last_seq_ = 0;
    uint64_t rejected_ = 0;
};

}  // namespace diddy
