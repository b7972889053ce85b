// The dispatcher's part in a robot's battery (dispatcher.hpp, docs/tasks.md): which robot
// charges, at which charger, and for how long the cost of a task counts it.
//
// Charging is no step of a task and is stored nowhere: everything it needs is on the bus. A
// restarted dispatcher hears the battery again, and a robot standing at a charger short of
// charged_volts goes on charging there.

#include "dispatcher.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace diddy::dispatch {

namespace {

// A robot at a charger whose battery has not risen for this long is said not to charge.
constexpr int64_t kNoChargeUs = 30'000'000;

}  // namespace

void Dispatcher::battery(const std::string& name, double volts, int64_t) { robot_named(name).volts = volts; }

bool Dispatcher::needs_charge(const Robot& robot) const {
    if (!robot.volts || !lanes_) return false;
    if (robot.charging) return *robot.volts < settings_.charged_volts;
    if (*robot.volts < settings_.low_battery_volts) return true;
    // Just started: one that stands at a charger short of charged_volts was charging. Only then:
    // a battery that sags a little once charged would otherwise keep a robot there.
    const auto at = lanes_->find(robot.node);
    return !robot.charge_decided && at && lanes_->node(*at).place == "charger" &&
           robot.state == FleetRobot::State::idle && *robot.volts < settings_.charged_volts;
}

std::string Dispatcher::charger_for(const Robot& robot, const std::string& from) const {
    if (!robot.charger.empty()) return robot.charger;
    std::string best;
    double best_s = 0.0;
    for (const traffic::LaneNode& node : lanes_->nodes()) {
        if (node.place != "charger") continue;
        const bool taken = std::any_of(robots_.begin(), robots_.end(), [&](const auto& entry) {
            const Robot& other = entry.second;
            return &other != &robot && (other.charger == node.name || other.node == node.name);
        });
        if (taken) continue;
        const auto need = travel_s(from, node.name);
        if (need && (best.empty() || *need < best_s)) {
            best = node.name;
            best_s = *need;
        }
    }
    return best;
}

double Dispatcher::charge_s(const Robot& robot, std::string* at) const {
    const std::string charger = charger_for(robot, *at);
    if (charger.empty() || !robot.volts) return 0.0;
    const double drive_s = travel_s(*at, charger).value_or(0.0);
    *at = charger;
    return drive_s + std::max(0.0, settings_.charged_volts - *robot.volts) / settings_.charge_v_per_s;
}

bool Dispatcher::charge(Robot& robot, int64_t now) {
    const bool needed = needs_charge(robot);
    robot.charge_decided = robot.charge_decided || robot.volts.has_value();
    if (!needed) {
        if (robot.charging) {
            outbox_.log.push_back(fmt::format("{}: charged ({:.2f} V) at {}: back to work", robot.name,
                                              robot.volts.value_or(0.0), robot.charger));
        }
        robot.charging = false;
        robot.charger.clear();
        robot.charge_move = {};
        robot.charge_detail.clear();
        robot.charge_check_at = -1;
        robot.not_charging = false;
        return false;
    }
    if (!robot.charging) {
        robot.charging = true;
        outbox_.log.push_back(fmt::format("{}: battery {:.2f} V, below low_battery_volts {:.2f}: it charges to {:.2f} V "
                                          "before its next task",
                                          robot.name, *robot.volts, settings_.low_battery_volts,
                                          settings_.charged_volts));
    }
    if (robot.charger.empty()) robot.charger = charger_for(robot, robot.node);
    if (robot.charger.empty()) {
        robot.charge_detail = "waiting for a free charger";
        return true;
    }
    // Traffic's word that it stands at the charger is enough: no arrival claim is waited for, as
    // a move's is. A robot that stopped off the charger's reach is found by its battery (below).
    const bool idle = robot.state == FleetRobot::State::idle;
    if (idle && robot.node == robot.charger) {
        robot.refusals = 0;
        if (robot.charge_check_at < 0) {
            outbox_.log.push_back(fmt::format("{}: charging at {} from {:.2f} V", robot.name, robot.charger, *robot.volts));
            robot.charge_check_at = now;
            robot.charge_check_volts = *robot.volts;
        }
        robot.charge_detail = fmt::format("charging at {}: {:.2f} V, to {:.2f}", robot.charger, *robot.volts,
                                          settings_.charged_volts);
        // A robot that stopped off the charger's contacts would wait there for ever: said, and
        // checked again every kNoChargeUs.
        if (now - robot.charge_check_at >= kNoChargeUs) {
            if (*robot.volts <= robot.charge_check_volts) {
                outbox_.log.push_back(fmt::format("{}: no charge at {} for {:.0f} s ({:.2f} V): is it on the charger?",
                                                  robot.name, robot.charger, kNoChargeUs / 1e6, *robot.volts));
                robot.not_charging = true;
            } else {
                robot.not_charging = false;
            }
            robot.charge_check_at = now;
            robot.charge_check_volts = *robot.volts;
        }
        if (robot.not_charging) {
            robot.charge_detail += fmt::format(": no rise in {:.0f} s; is it on the charger? diddy-ctl --robot {} move {} "
                                               "sends it there again",
                                               kNoChargeUs / 1e6, robot.name, robot.charger);
        }
        return true;
    }
    if (resend_unaccepted(robot, robot.charge_move, robot.charger, now)) return true;
    if (robot.charge_move.id != 0) {
        // Sent away from the charger, or left idle short of it: it is asked again.
        const bool given_up = idle && robot.idle_since >= 0 && now - robot.idle_since >= settings_.retry_us &&
                              now - robot.charge_move.sent >= settings_.retry_us;
        if (!given_up) return true;
        robot.charge_move = {};
    }
    if (now < robot.retry_at) return true;
    robot.charge_detail = fmt::format("to {}: {:.2f} V", robot.charger, *robot.volts);
    robot.charge_check_at = -1;
    robot.not_charging = false;
    send_move(robot, robot.charge_move, next_event_id_++, robot.charger, now);
    return true;
}

std::vector<RobotView> Dispatcher::robots() const {
    std::vector<RobotView> views;
    for (const auto& [name, robot] : robots_) {
        views.push_back({name, robot.volts, robot.charging, robot.charger, static_cast<int>(robot.queue.size()),
                         robot.charging ? robot.charge_detail : ""});
    }
    return views;
}

}  // namespace diddy::dispatch
