#pragma once
// What the adaptation component is configured with: modes, and rules made of a condition
// and actions. Plain values; rules_from_config.hpp reads them from the component's table
// and condition_text.hpp from the small language of the `when` strings.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace diddy::adaptation {

// A component instance on a host. host "" is the host the adaptation runs in.
struct InstanceRef {
    std::string instance;  // "*" in a condition: every instance
    std::string host;      // "*" in a condition: every host
    std::string text() const;  // "mag_b", "mag_b@sim"
    bool operator==(const InstanceRef&) const = default;
};

enum class Comparison { less, less_equal, greater, greater_equal, equal, not_equal };
const char* comparison_text(Comparison comparison);
bool compare(double value, Comparison comparison, double threshold);

// CHANNEL[sensor].field OP value: the newest message's field.
struct FieldCondition {
    std::string channel;
    std::string sensor;  // "" = any sensor
    std::string field;
    Comparison comparison = Comparison::less;
    double threshold = 0.0;
};

// CHANNEL[sensor] silent DURATION: no message (of that sensor) for that long.
struct SilenceCondition {
    std::string channel;
    std::string sensor;
    int64_t silent_us = 0;
};

// INSTANCE@HOST is [not] STATE, from DIDDY_HOST_STATUS.
struct StateCondition {
    InstanceRef target;
    int8_t state = 0;    // component_status_t's constants
    bool negated = false;
};

struct Condition {
    enum class Kind { field, silence, state, all, any };
    Kind kind = Kind::field;
    FieldCondition field;
    SilenceCondition silence;
    StateCondition state;
    std::vector<Condition> children;  // all, any
    std::string text;                 // as written, for messages

    // True when some leaf names every instance ("*"): the rule then runs once per match.
    bool has_wildcard() const;
};

struct Action {
    enum class Kind { mode, start, stop, reload, install, uninstall, cancel_route, limit_power, log };
    Kind kind = Kind::log;
    InstanceRef target;         // start, stop, reload, install, uninstall; may be "{instance}"
    std::string path;           // install
    std::string mode;           // mode
    double percent = 100.0;     // limit_power
    std::string text;           // as written
    bool is_host_request() const;
};
const char* verb(Action::Kind kind);  // "start", ... as in host_request_t

struct Rule {
    std::string name;
    Condition when;
    std::optional<Condition> clear_when;  // none: it clears when `when` stops holding
    int64_t hold_us = 0;                  // `when` must hold this long before the rule fires
    int64_t clear_hold_us = 0;            // and the clear condition this long before it clears
    int64_t cooldown_us = 0;              // after firing, no new fire before this long
    int max_fires = 0;                    // 0 = no limit; else at most this many per window
    int64_t window_us = 0;
    std::vector<Action> actions;          // when it fires
    std::vector<Action> clear_actions;    // when it clears
};

// A mode: the instances that should be ACTIVE. The instances named by any mode are the
// managed ones; a switch stops the managed instances outside the new mode and starts those in it.
struct Mode {
    std::string name;
    std::vector<InstanceRef> instances;
};

struct AdaptationSettings {
    std::vector<Mode> modes;
    std::string initial_mode;             // "" = none
    std::vector<Rule> rules;
    bool dry_run = false;
    int64_t check_period_us = 10'000;
    int64_t request_timeout_ms = 2000;
    int64_t host_wait_ms = 5000;          // a named host that has not reported by then is a problem

    const Mode* mode(const std::string& name) const;
};

}  // namespace diddy::adaptation
