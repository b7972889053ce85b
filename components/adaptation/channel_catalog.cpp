#include "channel_catalog.hpp"

#include <diddy/battery_t.hpp>
#include <diddy/channels.hpp>
#include <diddy/dbwriter_status_t.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/measurement_t.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/raw_accelerometer_t.hpp>
#include <diddy/raw_magnetometer_t.hpp>
#include <diddy/sim_clock_t.hpp>
#include <diddy/wire_check.hpp>

#include <algorithm>

namespace diddy::adaptation {
namespace {

template <class Message>
std::optional<Message> decoded(const void* data, std::size_t size, std::string* why) {
    Message message;
    if (!wire::decode(data, size, message, why)) return std::nullopt;
    return message;
}

Observation from(const raw_magnetometer_t& raw) {
    return {raw.utime, raw.sensor,
            {{"field_x_ut", raw.field_ut[0]}, {"field_y_ut", raw.field_ut[1]}, {"field_z_ut", raw.field_ut[2]},
             {"temperature_c", raw.temperature_c}}};
}
Observation from(const raw_accelerometer_t& raw) {
    return {raw.utime, raw.sensor,
            {{"accel_x_mps2", raw.accel_mps2[0]}, {"accel_y_mps2", raw.accel_mps2[1]}, {"accel_z_mps2", raw.accel_mps2[2]}}};
}
Observation from(const measurement_t& measurement) {
    Observation observation{measurement.utime, measurement.sensor, {{"seq", static_cast<double>(measurement.seq)}}};
    for (const auto& load : measurement.loads) observation.fields[load.description] = load.value;
    return observation;
}
Observation from(const physical_state_t& state) {
    return {state.utime, "",
            {{"x", state.x}, {"y", state.y}, {"bearing_deg", state.bearing_deg}, {"velocity", state.velocity},
             {"acceleration", state.acceleration}, {"movement_state", state.movement_state},
             {"has_destination", state.has_destination ? 1.0 : 0.0}, {"dest_x", state.dest_x}, {"dest_y", state.dest_y}}};
}
Observation from(const engine_power_t& power) {
    return {power.utime, "", {{"left", power.left}, {"right", power.right}}};
}
Observation from(const ground_truth_t& truth) {
    return {truth.utime, "",
            {{"x", truth.x}, {"y", truth.y}, {"bearing_deg", truth.bearing_deg}, {"velocity", truth.velocity},
             {"angular_velocity_dps", truth.angular_velocity_dps}}};
}
Observation from(const sim_clock_t& clock) { return {clock.utime, "", {{"rate", clock.rate}}}; }
Observation from(const battery_t& battery) { return {battery.utime, battery.source, {{"volts", battery.volts}}}; }
Observation from(const dbwriter_status_t& status) {
    return {status.utime, status.name,
            {{"measurements", static_cast<double>(status.measurements)}, {"rate", status.rate},
             {"lost_total", static_cast<double>(status.lost_total)}, {"dropped", static_cast<double>(status.dropped)}}};
}

template <class Message>
std::optional<Observation> observed(const void* data, std::size_t size, std::string* why) {
    const auto message = decoded<Message>(data, size, why);
    if (!message) return std::nullopt;
    return from(*message);
}

}  // namespace

const std::vector<ChannelEntry>& channel_catalog() {
    static const std::vector<ChannelEntry> catalog{
        {channel::raw_magnetometer, "raw_magnetometer_t", {"field_x_ut", "field_y_ut", "field_z_ut", "temperature_c"}, "sensor"},
        {channel::raw_accelerometer, "raw_accelerometer_t", {"accel_x_mps2", "accel_y_mps2", "accel_z_mps2"}, "sensor"},
        {channel::measurement, "measurement_t", {"bearing", "x", "y", "z", "breaking", "range", "echo", "seq"}, "sensor"},
        {channel::physical_state, "physical_state_t",
         {"x", "y", "bearing_deg", "velocity", "acceleration", "movement_state", "has_destination", "dest_x", "dest_y"}, ""},
        {channel::engine_power, "engine_power_t", {"left", "right"}, ""},
        {channel::ground_truth, "ground_truth_t", {"x", "y", "bearing_deg", "velocity", "angular_velocity_dps"}, ""},
        {channel::clock, "sim_clock_t", {"rate"}, "", false},
        {channel::battery, "battery_t", {"volts"}, "source"},
        {channel::dbwriter_status, "dbwriter_status_t", {"measurements", "rate", "lost_total", "dropped"}, "name",
         false},
    };
    return catalog;
}

const ChannelEntry* find_channel(const std::string& channel) {
    const auto& catalog = channel_catalog();
    const auto found =
        std::find_if(catalog.begin(), catalog.end(), [&](const ChannelEntry& entry) { return entry.channel == channel; });
    return found == catalog.end() ? nullptr : &*found;
}

std::string known_channels() {
    std::string text;
    for (const auto& entry : channel_catalog()) text += (text.empty() ? "" : ", ") + entry.channel;
    return text;
}

std::optional<Observation> observe(const std::string& channel, const void* data, std::size_t size, std::string* why) {
    if (channel == channel::raw_magnetometer) return observed<raw_magnetometer_t>(data, size, why);
    if (channel == channel::raw_accelerometer) return observed<raw_accelerometer_t>(data, size, why);
    if (channel == channel::measurement) return observed<measurement_t>(data, size, why);
    if (channel == channel::physical_state) return observed<physical_state_t>(data, size, why);
    if (channel == channel::engine_power) return observed<engine_power_t>(data, size, why);
    if (channel == channel::ground_truth) return observed<ground_truth_t>(data, size, why);
    if (channel == channel::clock) return observed<sim_clock_t>(data, size, why);
    if (channel == channel::battery) return observed<battery_t>(data, size, why);
    if (channel == channel::dbwriter_status) return observed<dbwriter_status_t>(data, size, why);
    if (why) *why = "not a channel the adaptation knows (" + known_channels() + ")";
    return std::nullopt;
}

}  // namespace diddy::adaptation
