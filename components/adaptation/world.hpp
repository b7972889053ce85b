#pragma once
// What the adaptation knows of the robot: the newest message per channel and sender, when
// each was last heard, and every host's component instances with their states. Conditions
// are judged against it (holds_since), and with the same values they are explained (explain).

#include "channel_catalog.hpp"
#include "rules.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace diddy::adaptation {

struct InstanceState {
    int8_t state = 0;
    int64_t seen_since_utime = 0;  // when this state was first seen, on the adaptation's clock
    std::string error;             // the FAILED reason
};

// A "*" bound to one instance, for a rule that runs once per match.
struct Binding {
    InstanceRef instance;  // both set, or both "" for no binding
    bool empty() const { return instance.instance.empty(); }
};

class World {
public:
    // Silence is counted from here for what was never heard.
    explicit World(int64_t started_utime) : started_utime_(started_utime) {}

    // A message's observation, heard at `utime` (its own, when plausible: the caller decides).
    void observe(const std::string& channel, const Observation& observation, int64_t utime);
    // A host's instances as its status lists them; now_utime: the adaptation's clock.
    void host_status(const std::string& host, const std::map<std::string, InstanceState>& instances, int64_t now_utime);

    // Since when `condition` holds (with `binding` for a "*"), or nullopt when it does not, at now_utime.
    std::optional<int64_t> holds_since(const Condition& condition, const Binding& binding, int64_t now_utime) const;
    // What the condition's leaves see now, e.g. "DIDDY_BATTERY.volts = 10.71 (< 10.8)".
    std::string explain(const Condition& condition, const Binding& binding, int64_t now_utime) const;
    // The instances a "*" condition matches now.
    std::vector<Binding> matches(const Condition& condition) const;

    // The host "" means: the adaptation's own, once known.
    void set_own_host(const std::string& host) { own_host_ = host; }
    const std::string& own_host() const { return own_host_; }
    std::string host_of(const InstanceRef& ref) const { return ref.host.empty() ? own_host_ : ref.host; }
    const std::map<std::string, InstanceState>* instances(const std::string& host) const;
    std::optional<InstanceState> state_of(const InstanceRef& ref) const;

private:
    struct Heard {
        int64_t utime = 0;
        Observation newest;
    };
    const Heard* heard(const std::string& channel, const std::string& sensor) const;
    std::optional<int64_t> leaf_since(const Condition& leaf, const Binding& binding, int64_t now_utime) const;
    InstanceRef bound(const InstanceRef& ref, const Binding& binding) const;

    int64_t started_utime_;
    std::string own_host_;
    std::map<std::pair<std::string, std::string>, Heard> heard_;  // by channel, then sender ("" = any)
    std::map<std::string, std::map<std::string, InstanceState>> hosts_;
};

}  // namespace diddy::adaptation
