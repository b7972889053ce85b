#pragma once
// Which simulator's clock a host follows when DIDDY_CLOCK carries more than one: two
// simulations on one bus would otherwise pull sim time back and forth between them. The host
// follows the first simulator whose tick it believed, until that one has been silent for
// `silence` of the wall clock (stopped, or its host gone); then the next one it believes.
// Until it believes one, only the first sender heard is offered to the time follower.
// Ticks of any other sender are ignored; a sender heard `heard_before_second` times is a
// second simulator, which second() names until it too has been silent for `silence` (one
// forged packet with a sender of its own is not).
//
// Not thread-safe: the caller (SimClock) serialises the calls.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace diddy::host {

struct FollowedSimulatorSettings {
    std::chrono::steady_clock::duration silence = std::chrono::seconds(2);  // 200 ticks of a 100 Hz clock
    uint64_t heard_before_second = 3;
};

class FollowedSimulator {
public:
    using TimePoint = std::chrono::steady_clock::time_point;

    struct SecondSimulator {
        std::string followed;  // the one whose time the host shows
        std::string ignored;   // the one heard besides it (the newest, when several)
        uint64_t ignored_ticks = 0;  // its ticks ignored so far, of every second simulator
    };

    explicit FollowedSimulator(FollowedSimulatorSettings settings = {}) : settings_(settings) {}

    enum class Verdict {
        follow,         // the followed simulator's tick, or none is followed (yet, or any longer)
        ignore,         // another sender's, not (yet) a second simulator: a stray or forged tick
        ignore_second,  // a second simulator's: counted in SecondSimulator::ignored_ticks
    };
    // Whether a tick of `sender` heard at `now` may move the host's time.
    Verdict offer(const std::string& sender, TimePoint now);
    // The host believed a tick of `sender` (after offer() said follow): from now on it follows that one.
    // Returns the one it followed until then, when this is another.
    std::optional<std::string> believed(const std::string& sender, TimePoint now);

    const std::optional<std::string>& followed() const { return followed_; }
    // The followed sender, else the one offered to the time follower until it believes one.
    std::string judged() const { return followed_.value_or(candidate_.value_or("")); }
    // A second simulator heard within the last `silence`, if any.
    std::optional<SecondSimulator> second(TimePoint now) const;

    // What a host says of it: both simulators, and the fix (each simulation on a bus of its
    // own: the option of scripts/run-simulation.sh and of diddy-host, with a port next to `url`'s).
    static std::string problem(const SecondSimulator& second, const std::string& url);

private:
    struct Heard {
        uint64_t ticks = 0;
        TimePoint last{};
    };
    static constexpr std::size_t kMaxOthers = 8;  // forged senders cannot grow the map without end

    bool silent(TimePoint last, TimePoint now) const { return now - last > settings_.silence; }
    void note_other(const std::string& sender, TimePoint now);

    FollowedSimulatorSettings settings_;
    std::optional<std::string> followed_;
    TimePoint followed_heard_{};
    std::optional<std::string> candidate_;  // while none is followed: the sender offered to the time follower
    TimePoint candidate_heard_{};
    std::map<std::string, Heard> others_;  // senders heard besides the followed one
    uint64_t ignored_ticks_ = 0;           // ticks of second simulators ignored
};

}  // namespace diddy::host
