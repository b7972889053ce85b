#include "saved_state.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace diddy::pathfinder {

namespace {

constexpr const char* format_name = "diddy.pathfinder.state";
// 1: no cursor, one freshness for all inputs; 2: no movement state, no standstill wait
constexpr int format_version = 3;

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

}  // namespace

std::string to_json(const SavedState& state) {
    json route = json::array();
    for (const Waypoint& waypoint : state.route) {
        route.push_back({waypoint.x, waypoint.y});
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
            state.route.push_back({waypoint.at(0).get<double>(), waypoint.at(1).get<double>()});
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
            if (movement < 0 || movement > static_cast<int>(MovementState::rotate_right)) {
                throw std::runtime_error("movement_state " + std::to_string(movement) + " is none of 0 to 4");
            }
            state.movement_state = static_cast<MovementState>(movement);
            state.quiet_since_utime = optional_from<int64_t>(document, "quiet_since_utime");
        }
        return state;
    } catch (const json::exception& error) {
        throw std::runtime_error(std::string("malformed pathfinder state: ") + error.what());
    }
}

}  // namespace diddy::pathfinder
