// adaptation: rules and modes that start, stop and swap components while the robot runs
// (thesis 3.4: the adaptation concern in a module of its own). The logic is adaptation_logic
// (adaptation_engine.hpp); this file is the bus: it subscribes to the channels the rules
// watch, to DIDDY_HOST_STATUS and DIDDY_HOST_REPLY, sends host requests on
// DIDDY_HOST_REQUEST with diddy-ctl's HostRequester, publishes every decision on DIDDY_ADAPTATION and its
// own state on DIDDY_ADAPTATION_STATUS (at 1 Hz and on every decision). docs/adaptation.md
// describes the language (rules_from_config.hpp reads it).
// Config: [adaptation] in docs/configuration.md.

#include "adaptation_engine.hpp"
#include "channel_catalog.hpp"
#include "host_request.hpp"
#include "rules_from_config.hpp"

#include <diddy/adaptation_event_t.hpp>
#include <diddy/adaptation_status_t.hpp>
#include <diddy/channels.hpp>
#include <diddy/command_t.hpp>
#include <diddy/host_reply_t.hpp>
#include <diddy/host_status_t.hpp>
#include <diddy/power_limit_t.hpp>
#include <diddy/random_id.hpp>
#include <diddy/register_component.hpp>
#include <diddy/queue_clock.hpp>

#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <set>

namespace {

using namespace diddy::adaptation;

// Real time for replies and timeouts, monotonic (the steady clock, not the date): the
// ActionRunner's "wall" times, which go on when simulated time stands still.
int64_t wall_us() {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

diddy::adaptation_event_t to_message(const Event& event) {
    diddy::adaptation_event_t message;
    message.utime = event.utime;
    message.rule = event.rule;
    message.observed = event.observed;
    message.action = event.action;
    message.ok = event.ok;
    message.message = event.message;
    return message;
}

// A message's own utime stands for when it was heard, so that in lockstep a silence ends at
// the same step every run; one far from the clock (a forged or another run's) does not.
int64_t heard_utime(int64_t message_utime, int64_t now_utime) {
    constexpr int64_t kBehind = 10'000'000, kAhead = 1'000'000;
    if (now_utime <= 0) return message_utime;
    if (message_utime < now_utime - kBehind || message_utime > now_utime + kAhead) return now_utime;
    return message_utime;
}

class Adaptation final : public diddy::Component {
public:
    explicit Adaptation(diddy::Context& context)
        : Component(context), settings_(settings_from_config(config(), context.name())) {}

    diddy::Result on_start() override {
        const int64_t now = clock_.now_utime();
        started_wall_us_ = wall_us();
        clock_.start();  // the time the rules are judged at: the host's, in this queue's order
        engine_.emplace(settings_, context().name(), now, outputs());
        // A rule names the base (DIDDY_BATTERY.volts); for a named robot that is its own channel.
        for (const auto& channel : watched_channels()) {
            const ChannelEntry* entry = find_channel(channel);
            const std::string heard_on = entry != nullptr && entry->per_robot ? context().channel(channel) : channel;
            context().subscribe_raw(heard_on,
                                    [this, channel](const diddy::RawMessage& raw) { on_message(channel, raw); });
        }
        context().subscribe<diddy::host_status_t>(diddy::channel::host_status,
                                                  [this](const diddy::host_status_t& status) { on_host_status(status); });
        context().subscribe<diddy::host_reply_t>(diddy::channel::host_reply, [this](const diddy::host_reply_t& reply) {
            engine_->on_reply(reply.request_id, reply.host, reply.ok, reply.message, wall_us());
        });
        context().every(std::chrono::microseconds(settings_.check_period_us),
                        [this] { engine_->tick(clock_.now_utime(), wall_us()); });
        // Replies and timeouts are real time, also when simulated time stands still.
        context().every_wall_clock(std::chrono::milliseconds(20), [this] { engine_->poll(wall_us()); });
        context().every_wall_clock(std::chrono::seconds(1), [this] { publish_status(); });
        ask_hosts();
        engine_->start(wall_us());
        // Once per start: the status says it at 1 Hz (no rules), diddy-ctl adaptation in words.
        if (const std::string idle = idle_notice(settings_, config().section()); !idle.empty()) log().info("{}", idle);
        return diddy::Result::success(std::to_string(settings_.rules.size()) + " rules, " +
                                      std::to_string(settings_.modes.size()) + " modes" +
                                      (settings_.dry_run ? ", dry run: nothing is sent" : ""));
    }

    diddy::Result on_stop() override {
        engine_.reset();
        checked_hosts_.clear();
        return diddy::Result::success();
    }

private:
    std::set<std::string> watched_channels() const {
        std::set<std::string> channels;
        std::function<void(const Condition&)> collect = [&](const Condition& condition) {
            if (condition.kind == Condition::Kind::field) channels.insert(condition.field.channel);
            if (condition.kind == Condition::Kind::silence) channels.insert(condition.silence.channel);
            for (const auto& child : condition.children) collect(child);
        };
        for (const auto& rule : settings_.rules) {
            collect(rule.when);
            if (rule.clear_when) collect(*rule.clear_when);
        }
        return channels;
    }

    Outputs outputs() {
        Outputs out;
        out.request = [this](const std::string& host, const std::string& verb, const std::string& component,
                             const std::string& path) { return send_request(host, verb, component, path); };
        out.limit_power = [this](double percent, const std::string& source) {
            diddy::power_limit_t limit;
            limit.utime = clock_.now_utime();
            limit.source = source;
            limit.percent = percent;
            context().publish(context().channel(diddy::channel::power_limit), limit);
        };
        out.cancel_route = [this] {
            diddy::command_t command{};
            command.utime = clock_.now_utime();
            command.action = diddy::command_t::CANCEL;
            command.request_id = diddy::random_id();
            context().publish(context().channel(diddy::channel::command), command);
        };
        out.event = [this](const Event& event) { on_event(event); };
        return out;
    }

    // Unawaited: the ActionRunner matches the replies (id and host) and times them out itself.
    int64_t send_request(const std::string& host, const std::string& verb, const std::string& component,
                         const std::string& path) {
        return host_requests_.send_unawaited({host, verb, component, path, false});
    }

    // Every host answers a list request with its status, so the rules know the instances at once.
    void ask_hosts() { send_request("", "list", "", ""); }

    // `channel`: the base the rules name, whichever robot's channel it came on.
    void on_message(const std::string& channel, const diddy::RawMessage& raw) {
        std::string why;
        const auto observation = observe(channel, raw.data, raw.size, &why);
        if (!observation) {
            context().report_malformed(raw.channel, raw.size, why);
            return;
        }
        const int64_t now = clock_.now_utime();
        engine_->observe(channel, *observation, heard_utime(observation->utime, now), now, wall_us());
    }

    void on_host_status(const diddy::host_status_t& status) {
        std::map<std::string, InstanceState> instances;
        bool lists_me = false;
        for (const auto& component : status.components) {
            instances[component.name] = {component.state, 0, component.error};
            lists_me = lists_me || component.name == context().name();
        }
        const bool own = status.pid == static_cast<int32_t>(::getpid()) && lists_me;
        engine_->host_status(status.host, own, instances, clock_.now_utime(), wall_us());
        // A name no host has is a mistake in the config, found as soon as that host reports:
        // the host makes the component FAILED with it (a handler that throws), so that it
        // does not pass silently. Only at the first report: later, rules may uninstall.
        if (checked_hosts_.insert(status.host).second) {
            if (const std::string unknown = engine_->unknown_instances(status.host); !unknown.empty()) {
                throw std::runtime_error("config [" + config().section() + "]: " + unknown);
            }
        }
        show_problem();
    }

    void on_event(const Event& event) {
        context().publish(context().channel(diddy::channel::adaptation), to_message(event));
        if (event.ok) {
            log().info("{}: {} -> {}: {}", event.rule, event.observed, event.action, event.message);
        } else {
            log().warn("{}: {} -> {} FAILED: {}", event.rule, event.observed, event.action, event.message);
        }
        publish_status();
    }

    void show_problem() {
        const std::string problem = engine_->unreported_hosts((wall_us() - started_wall_us_) / 1000);
        if (problem != problem_) {
            problem_ = problem;
            context().report_problem(problem);
            if (!problem.empty()) log().warn("{}", problem);
        }
    }

    void publish_status() {
        if (!engine_) return;
        show_problem();
        const int64_t now = clock_.now_utime();
        diddy::adaptation_status_t status;
        status.utime = now;
        status.instance = context().name();
        status.host = engine_->world().own_host();
        status.mode = engine_->mode();
        status.dry_run = settings_.dry_run;
        status.busy = engine_->busy();
        status.problem = problem_;
        for (const auto& rule : engine_->rule_statuses(now)) {
            diddy::adaptation_rule_status_t entry;
            entry.rule = rule.rule;
            entry.state = rule.state;
            entry.since_utime = rule.since_utime;
            entry.fired = rule.fired;
            entry.detail = rule.detail;
            status.rules.push_back(entry);
        }
        status.n_rules = static_cast<int32_t>(status.rules.size());
        for (const auto& event : engine_->recent()) status.recent.push_back(to_message(event));
        status.n_recent = static_cast<int32_t>(status.recent.size());
        context().publish(context().channel(diddy::channel::adaptation_status), status);
    }

    const AdaptationSettings settings_;
    std::optional<AdaptationEngine> engine_;
    int64_t started_wall_us_ = 0;
    diddy::QueueClock clock_{context()};
    diddy::host_client::HostRequester host_requests_{
        [this](const diddy::host_request_t& request) { context().publish(diddy::channel::host_request, request); },
        [this] { return clock_.now_utime(); }};
    std::string problem_;
    std::set<std::string> checked_hosts_;  // whose first report was checked for unknown names
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Adaptation, "adaptation", "1.0.0")
