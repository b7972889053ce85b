#include "xloborg_settings_from_config.hpp"

#include "bus_from_config.hpp"

namespace diddy::hw {
namespace {

AxisMap axes(const Config& config, const std::string& key) {
    const std::vector<std::string> text = config.get_strings(key, {"+x", "+y", "+z"});
    std::string why = "expected 3 axes";
    std::optional<AxisMap> map;
    if (text.size() == 3) map = parse_axis_map({text[0], text[1], text[2]}, why);
    if (!map) {
        throw ConfigError("config [" + config.section() + "] " + key + ": " + why +
                          ", e.g. " + key + " = [\"-y\", \"+x\", \"+z\"] for a chip turned a quarter left; fix the "
                          "value in the host's config file");
    }
    return *map;
}

void check(const Config& config, const std::string& why) {
    if (!why.empty()) throw ConfigError("config [" + config.section() + "] " + why + "; fix the value in the host's config file");
}

}  // namespace

XloborgComponentSettings xloborg_settings_from_config(const Config& config) {
    XloborgComponentSettings settings;
    settings.bus = bus_from_config(config);
    settings.chips.accel_address = address_from_config(config, "accel_address", Mma8452q::default_address);
    settings.chips.mag_address = address_from_config(config, "mag_address", Mag3110::default_address);
    settings.rate_hz = config.get<double>("rate_hz", 100.0, between(0.1, 1000.0));
    settings.chips.accel.range_g = static_cast<int>(config.get<int64_t>("accel_range_g", 2));
    settings.chips.accel.data_rate_hz = config.get<double>("accel_rate_hz", 100.0);
    settings.chips.accel.oversampling = config.get<std::string>("accel_oversampling", "high_resolution");
    settings.chips.accel.low_noise = config.get<bool>("accel_low_noise", false);
    check(config, invalid(settings.chips.accel));
    settings.chips.mag.data_rate_hz = config.get<double>("mag_rate_hz", 80.0);
    settings.chips.mag.oversampling = static_cast<int>(config.get<int64_t>("mag_oversampling", 16));
    check(config, invalid(settings.chips.mag));
    settings.chips.accel_axes = axes(config, "accel_axes");
    settings.chips.mag_axes = axes(config, "mag_axes");
    settings.chips.temperature_offset_c = config.get<double>("temperature_offset_c", 0.0, between(-100.0, 100.0));
    settings.accel_sensor = config.get<std::string>("accel_sensor", settings.accel_sensor);
    settings.mag_sensor = config.get<std::string>("mag_sensor", settings.mag_sensor);
    settings.retry_first_us = config.get<int64_t>("retry_first_ms", 100, duration_ms()) * 1000;
    settings.retry_max_us = config.get<int64_t>("retry_max_ms", 2000, duration_ms()) * 1000;
    return settings;
}

}  // namespace diddy::hw
