#include "followed_simulator.hpp"

#include <diddy/channels.hpp>
#include <diddy/refusals.hpp>

#include "lcm_url.hpp"

#include <algorithm>

namespace diddy::host {

FollowedSimulator::Verdict FollowedSimulator::offer(const std::string& sender, TimePoint now) {
    if (followed_ && sender == *followed_) {
        followed_heard_ = now;
        return Verdict::follow;
    }
    if (!followed_ || silent(followed_heard_, now)) {
        // Nobody to stay with: the first sender heard (since) is the one the time follower
        // judges, until it is believed or goes silent. Two clocks in turn would otherwise never
        // give it the ticks in a row that agree which it needs to believe a first time.
        if (!candidate_ || *candidate_ == sender || silent(candidate_heard_, now)) {
            candidate_ = sender;
            candidate_heard_ = now;
            return Verdict::follow;
        }
    }
    note_other(sender, now);
    if (others_[sender].ticks < settings_.heard_before_second) return Verdict::ignore;
    ++ignored_ticks_;
    return Verdict::ignore_second;
}

std::optional<std::string> FollowedSimulator::believed(const std::string& sender, TimePoint now) {
    if (followed_ && sender == *followed_) return std::nullopt;
    std::optional<std::string> before = std::move(followed_);
    candidate_.reset();
    followed_ = sender;
    followed_heard_ = now;
    others_.erase(sender);
    return before;
}

std::optional<FollowedSimulator::SecondSimulator> FollowedSimulator::second(TimePoint now) const {
    if (!followed_ || silent(followed_heard_, now)) return std::nullopt;
    const std::pair<const std::string, Heard>* newest = nullptr;
    for (const auto& other : others_) {
        if (other.second.ticks < settings_.heard_before_second || silent(other.second.last, now)) continue;
        if (newest == nullptr || other.second.last > newest->second.last) newest = &other;
    }
    if (newest == nullptr) return std::nullopt;
    return SecondSimulator{*followed_, newest->first, ignored_ticks_};
}

void FollowedSimulator::note_other(const std::string& sender, TimePoint now) {
    auto found = others_.find(sender);
    if (found == others_.end()) {
        if (others_.size() >= kMaxOthers) {
            others_.erase(std::min_element(others_.begin(), others_.end(), [](const auto& a, const auto& b) {
                return a.second.last < b.second.last;
            }));
        }
        found = others_.emplace(sender, Heard{}).first;
    }
    Heard& heard = found->second;
    if (heard.ticks > 0 && silent(heard.last, now)) heard.ticks = 0;  // a few strays long apart are no simulator
    ++heard.ticks;
    heard.last = now;
}

std::string FollowedSimulator::problem(const SecondSimulator& second, const std::string& url) {
    const auto named = [](const std::string& sender) {
        return sender.empty() ? std::string("a simulator that does not say its name") : printable(sender, 120);
    };
    const int port = runtime::udpm_port(url).value_or(7667);
    const std::string other_port = std::to_string(port == 65535 ? 7668 : port + 1);
    const std::string other_url = "udpm://239.255.76.67:" + other_port + "?ttl=0";
    return std::string("two simulators publish ") + channel::clock + " on " + url + ": this host follows " +
           named(second.followed) + " (heard first) and ignores " + named(second.ignored) +
           "; two simulations on one bus mix their robots, whiteboards and gotos: run each on a bus of its own, "
           "e.g. scripts/run-simulation.sh --name two --bus " + other_port + " --panel-port 8081 (a host: --lcm-url " +
           other_url + "), and talk to it with LCM_DEFAULT_URL=" + other_url + " diddy-ctl list";
}

}  // namespace diddy::host
