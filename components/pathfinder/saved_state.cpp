#include "saved_state.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace diddy::pathfinder {

namespace {

constexpr const char* format_name = "diddy.pathfinder.state";
// 1: no cursor, one freshness for all inputs; 2: no movement state, no standstill wait;
// 3: no filter, no late-sample counts
constexpr int format_version = 4;

using nlohmann::json;

template <class T>
json optional_json(const std::optional<T>& value) {
    return value ? json(*value) : json(nullptr);
}

template <class T>
std::optional<T> optional_from(const json& object, const char* key) {
    const json& value = object.at(key);
    if (value.is_null()) return std::nullopt;
    return value.get<T>();
}

double finite(const json& object, const char* key) {
    const double value = object.at(key).get<double>();
    if (!std::isfinite(value)) {
        throw std::runtime_error(std::string("'") + key + "' is not finite");
    }
    return value;
}

double finite_at(const json& array, std::size_t index, const char* key) {
    const double value = array.at(index).get<double>();
    if (!std::isfinite(value)) {
        throw std::runtime_error(std::string("'") + key + "' holds a value that is not finite");
    }
    return value;
}

json sample_json(const Sample& sample) {
    return {{"utime", sample.utime},
            {"bearing_deg", optional_json(sample.bearing_deg)},
            {"acceleration_x_mps2", optional_json(sample.acceleration_x_mps2)}};
}

Sample sample_from(const json& object) {
    return {object.at("utime").get<int64_t>(), optional_from<double>(object, "bearing_deg"),
            optional_from<double>(object, "acceleration_x_mps2")};
}

json freshness_json(const InputFreshness& input) {
    return {{"newest_utime", optional_json(input.newest_utime)}, {"sensor", input.sensor}};
}

InputFreshness freshness_from(const json& object) {
    return {optional_from<int64_t>(object, "newest_utime"), object.at("sensor").get<std::string>()};
}

json filter_json(const FusedEstimator::Saved& filter) {
    json state = json::array();
    json covariance = json::array();
    for (int i = 0; i < FusedEstimator::kStates; ++i) {
        state.push_back(filter.state[i]);
        for (int j = 0; j < FusedEstimator::kStates; ++j) covariance.push_back(filter.covariance(i, j));
    }
    return {{"state", state}, {"covariance", covariance}, {"bearing_known", filter.bearing_known}};
}

FusedEstimator::Saved filter_from(const json& object) {
    FusedEstimator::Saved filter;
    const json& state = object.at("state");
    const json& covariance = object.at("covariance");
    constexpr std::size_t n = FusedEstimator::kStates;
    if (state.size() != n || covariance.size() != n * n) {
        throw std::runtime_error("the filter has " + std::to_string(state.size()) + " states and " +
                                 std::to_string(covariance.size()) + " covariances, not " + std::to_string(n) + " and " +
                                 std::to_string(n * n));
    }
    for (std::size_t i = 0; i < n; ++i) {
        filter.state[static_cast<int>(i)] = state.at(i).get<double>();
        for (std::size_t j = 0; j < n; ++j) {
            filter.covariance(static_cast<int>(i), static_cast<int>(j)) = covariance.at(i * n + j).get<double>();
        }
    }
    if (!filter.state.allFinite() || !filter.covariance.allFinite()) {
        throw std::runtime_error("the filter's state or covariance is not finite");
    }
    filter.bearing_known = object.at("bearing_known").get<bool>();
    return filter;
}

}  // namespace

std::string to_json(const SavedState& state) {
    json route = json::array();
    for (const Waypoint& waypoint : state.route) {
        // The command's id third, when it had one, and a fourth 1 for a planner's corner: older
        // code reads the first two.
        if (waypoint.via) {  // 2: a corner reached exactly (Waypoint::corner)
            route.push_back(json{waypoint.x, waypoint.y, waypoint.request_id, waypoint.corner ? 2 : 1});
        } else {
            route.push_back(waypoint.request_id != 0 ? json{waypoint.x, waypoint.y, waypoint.request_id}
                                                     : json{waypoint.x, waypoint.y});
        }
    }
    json waiting = json::array();
    for (const Sample& group : state.waiting_groups) waiting.push_back(sample_json(group));
    // nlohmann writes doubles with enough digits to read back the same bits.
    const json document = {
        {"format", format_name},
        {"version", format_version},
        {"estimate",
         {{"x", state.estimate.x},
          {"y", state.estimate.y},
          {"bearing_deg", state.estimate.bearing_deg},
          {"velocity_mps", state.estimate.velocity_mps},
          {"acceleration_mps2", state.estimate.acceleration_mps2}}},
        {"last_group_utime", optional_json(state.last_group_utime)},
        {"waiting_groups", waiting},
        {"route", route},
        {"sensors",
         {{"started_utime", optional_json(state.sensors.started_utime)},
          {"bearing", freshness_json(state.sensors.bearing)},
          {"acceleration", freshness_json(state.sensors.acceleration)}}},
        {"rejected_measurements", state.rejected_measurements},
        {"movement_state", static_cast<int>(state.movement_state)},
        {"quiet_since_utime", optional_json(state.quiet_since_utime)},
        {"filter", state.filter ? filter_json(*state.filter) : json(nullptr)},
        {"late_samples", {state.late_samples_used, state.late_samples_dropped}},
        {"power_in_effect", state.power_in_effect ? json{state.power_in_effect->first, state.power_in_effect->second.left_percent,
                                                         state.power_in_effect->second.right_percent}
                                                  : json(nullptr)},
        {"power_scale", state.power_scale},
        {"arrival", state.arrival ? json{{"request_id", state.arrival->request_id},
                                         {"known", state.arrival->known},
                                         {"problem", state.arrival->problem}}
                                  : json(nullptr)},
        {"whiteboard", state.whiteboard ? json{{"whiteboard_id", state.whiteboard->whiteboard_id},
                                               {"last_read_id", state.whiteboard->last_read_id}}
                                        : json(nullptr)},
    };
    // A sensor's name comes from the bus and may hold invalid UTF-8: replaced, so that the
    // state can always be written.
    return document.dump(-1, ' ', false, json::error_handler_t::replace);
}

SavedState saved_state_from_json(const std::string& text) {
    try {
        const json document = json::parse(text);
        if (document.value("format", std::string()) != format_name) {
            throw std::runtime_error(std::string("not a pathfinder state (no \"format\": \"") + format_name + "\")");
        }
        const int version = document.at("version").get<int>();
        if (version < 1 || version > format_version) {
            throw std::runtime_error("state format version " + std::to_string(version) + ", this code reads 1 to " +
                                     std::to_string(format_version));
        }
        SavedState state;
        const json& estimate = document.at("estimate");
        state.estimate.x = finite(estimate, "x");
        state.estimate.y = finite(estimate, "y");
        state.estimate.bearing_deg = finite(estimate, "bearing_deg");
        state.estimate.velocity_mps = finite(estimate, "velocity_mps");
        state.estimate.acceleration_mps2 = finite(estimate, "acceleration_mps2");
        state.last_group_utime = optional_from<int64_t>(document, "last_group_utime");
        if (version == 1) {
            const json& pending = document.at("pending_group");  // version 1 kept one group at most
            if (!pending.is_null()) state.waiting_groups.push_back(sample_from(pending));
        } else {
            for (const json& group : document.at("waiting_groups")) state.waiting_groups.push_back(sample_from(group));
        }
        for (const json& waypoint : document.at("route")) {
            state.route.push_back({waypoint.at(0).get<double>(), waypoint.at(1).get<double>(),
                                   waypoint.size() > 2 ? waypoint.at(2).get<int64_t>() : 0,
                                   waypoint.size() > 3 && waypoint.at(3).get<int>() >= 1,
                                   waypoint.size() > 3 && waypoint.at(3).get<int>() == 2});
        }
        if (version == 1) {
            // One freshness for every input: each input was as fresh as the newest measurement.
            const auto newest = optional_from<int64_t>(document, "newest_measurement_utime");
            state.sensors = {newest, {newest, ""}, {newest, ""}};
        } else {
            const json& sensors = document.at("sensors");
            state.sensors.started_utime = optional_from<int64_t>(sensors, "started_utime");
            state.sensors.bearing = freshness_from(sensors.at("bearing"));
            state.sensors.acceleration = freshness_from(sensors.at("acceleration"));
            const json& whiteboard = document.at("whiteboard");
            if (!whiteboard.is_null()) {
                state.whiteboard = WhiteboardCursor{whiteboard.at("whiteboard_id").get<std::string>(),
                                                    whiteboard.at("last_read_id").get<int64_t>()};
            }
        }
        state.rejected_measurements = document.at("rejected_measurements").get<int64_t>();
        if (version >= 3) {
            const int movement = document.at("movement_state").get<int>();
            if (movement < 0 || movement > static_cast<int>(MovementState::reverse)) {
                throw std::runtime_error("movement_state " + std::to_string(movement) + " is none of 0 to 5");
            }
            state.movement_state = static_cast<MovementState>(movement);
            state.quiet_since_utime = optional_from<int64_t>(document, "quiet_since_utime");
        }
        if (version >= 4) {
            const json& filter = document.at("filter");
            if (!filter.is_null()) state.filter = filter_from(filter);
            state.late_samples_used = document.at("late_samples").at(0).get<int64_t>();
            state.late_samples_dropped = document.at("late_samples").at(1).get<int64_t>();
            const json& power = document.at("power_in_effect");
            if (!power.is_null()) {
                state.power_in_effect = {power.at(0).get<int64_t>(),
                                         {finite_at(power, 1, "power_in_effect"), finite_at(power, 2, "power_in_effect")}};
            }
            state.power_scale = finite(document, "power_scale");
        }
        // Added within version 4: absent from a state saved before.
        if (const auto arrival = document.find("arrival"); arrival != document.end() && !arrival->is_null()) {
            state.arrival = ArrivalClaim{arrival->at("request_id").get<int64_t>(), arrival->at("known").get<bool>(),
                                         arrival->at("problem").get<std::string>()};
        }
        return state;
    } catch (const json::exception& error) {
        throw std::runtime_error(std::string("malformed pathfinder state: ") + error.what());
    }
}

}  // namespace diddy::pathfinder
