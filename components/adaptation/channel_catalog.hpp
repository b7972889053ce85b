#pragma once
// The channels a condition may watch, with the numeric fields of each one's type: what
// makes "DIDDY_BATTERY.volts" a field a rule can compare, and "DIDDY_BATTERY.amps" a mistake
// caught when the rules are read. A message is turned into an Observation: its utime, the
// name of what sent it (sensor, source or writer name) and its numeric fields by name.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace diddy::adaptation {

struct Observation {
    int64_t utime = 0;
    std::string sensor;                    // "" for a type without a sender's name
    std::map<std::string, double> fields;  // for DIDDY_MEASUREMENT: its loads by description, and seq
};

struct ChannelEntry {
    std::string channel;
    std::string type;                  // e.g. "battery_t"
    std::vector<std::string> fields;   // the numeric fields a condition may name
    std::string sensor_field;          // what `[name]` filters on, "" when the type has none
    bool per_robot = true;             // a robot's own (DIDDY_BATTERY/r1): a rule means its instance's robot's
};

const std::vector<ChannelEntry>& channel_catalog();
const ChannelEntry* find_channel(const std::string& channel);
std::string known_channels();  // "DIDDY_BATTERY, DIDDY_CLOCK, ..." for messages

// The message's observation; nullopt (and *why) when the bytes are not a well-formed message
// of the channel's type.
std::optional<Observation> observe(const std::string& channel, const void* data, std::size_t size, std::string* why);

}  // namespace diddy::adaptation
