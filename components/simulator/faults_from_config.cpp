#include "faults_from_config.hpp"

#include <diddy/refusals.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace diddy::simulator {
namespace {

// A value as the messages of diddy::Config show it: 20, -0.1, "sim_mag", [ 1, 2 ].
std::string text_of(const toml::node& node) {
    if (auto integer = node.value_exact<int64_t>()) return diddy::Range::number_text(static_cast<double>(*integer));
    if (auto real = node.value_exact<double>()) return diddy::Range::number_text(*real);
    if (auto text = node.value_exact<std::string>()) return "\"" + diddy::printable(*text, 64) + "\"";
    std::ostringstream text;
    node.visit([&text](const auto& concrete) { text << concrete; });
    return diddy::printable(text.str(), 64);
}

std::string text_of(toml::node_type type) {
    std::ostringstream text;
    text << type;
    return text.str();
}

std::optional<double> finite_number(const toml::node& node) {
    std::optional<double> value;
    if (auto integer = node.value_exact<int64_t>()) value = static_cast<double>(*integer);
    if (auto real = node.value_exact<double>()) value = *real;
    if (value && !std::isfinite(*value)) value.reset();
    return value;
}

// One entry of the schedule, and how to say what is wrong with it.
class EntryReader {
public:
    EntryReader(const toml::table& entry, const std::string& where) : entry_(entry), where_(where) {}

    [[noreturn]] void refuse(const std::string& what) const {
        throw diddy::ConfigError(where_ + ": " + what + "; fix the entry in the host's config file");
    }

    const toml::node* find(const char* key) const { return entry_.get(key); }

    const toml::node& require(const char* key, const std::string& needed) const {
        const toml::node* node = entry_.get(key);
        if (node == nullptr) refuse(std::string(key) + " is missing: " + needed);
        return *node;
    }

    std::string string(const char* key, const std::string& needed) const {
        const toml::node& node = require(key, needed);
        auto text = node.value_exact<std::string>();
        if (!text) refuse(std::string(key) + " = " + text_of(node) + ": expected a string, found " + text_of(node.type()));
        return *text;
    }

    // A finite number (an integer will do), at least `minimum` when given.
    double number(const char* key, const std::string& needed, std::optional<double> minimum = std::nullopt) const {
        const toml::node& node = require(key, needed);
        const auto value = finite_number(node);
        if (!value || (minimum && *value < *minimum)) {
            refuse(std::string(key) + " = " + text_of(node) + ": must be a finite number" +
                   (minimum ? ", at least " + diddy::Range::number_text(*minimum) : std::string()) + " (" + needed + ")");
        }
        return *value;
    }

    Eigen::Vector3d vector(const char* key, const std::string& needed) const {
        const toml::node& node = require(key, needed);
        const toml::array* list = node.as_array();
        Eigen::Vector3d values = Eigen::Vector3d::Zero();
        bool fits = list != nullptr && list->size() == 3;
        for (std::size_t i = 0; fits && i < 3; ++i) {
            const auto value = finite_number(*list->get(i));
            fits = value.has_value();
            if (fits) values[static_cast<int>(i)] = *value;
        }
        if (!fits) refuse(std::string(key) + " = " + text_of(node) + ": expected three finite numbers (" + needed + ")");
        return values;
    }

private:
    const toml::table& entry_;
    std::string where_;
};

std::string quoted_list(const std::vector<std::string>& names) {
    std::string listed;
    for (const auto& name : names) listed += (listed.empty() ? "\"" : ", \"") + name + "\"";
    return listed;
}

std::string read_sensor(const EntryReader& entry, const std::vector<std::string>& magnetometers) {
    const std::string allowed =
        (magnetometers.empty() ? std::string("(no magnetometer is simulated) ")
                               : "a magnetometer's name (" + quoted_list(magnetometers) + "), ") +
        "\"" + accelerometer_name + "\" or \"" + battery_name + "\"";
    const std::string sensor = entry.string("sensor", "the sensor it happens to: " + allowed);
    const bool known = sensor == accelerometer_name || sensor == battery_name ||
                       std::find(magnetometers.begin(), magnetometers.end(), sensor) != magnetometers.end();
    if (!known) entry.refuse("sensor = \"" + sensor + "\": expected " + allowed);
    return sensor;
}

FaultKind read_kind(const EntryReader& entry, const std::string& sensor) {
    const char* const kinds = "\"silent\", \"stuck\", \"bias\", \"noise\", \"recover\" or \"drain\"";
    const std::string name = entry.string("kind", std::string("what happens: ") + kinds);
    const auto kind = fault_kind_from(name);
    if (!kind) entry.refuse("kind = \"" + name + "\": expected " + kinds);
    const bool battery = sensor == battery_name;
    if (battery && (*kind == FaultKind::bias || *kind == FaultKind::noise)) {
        entry.refuse("kind = \"" + name + "\" does not apply to the battery: it takes \"silent\", \"stuck\", \"drain\" "
                     "or \"recover\"");
    }
    if (!battery && *kind == FaultKind::drain) {
        entry.refuse("kind = \"drain\" applies to the battery only (sensor = \"battery\"); " + sensor +
                     " takes \"silent\", \"stuck\", \"bias\", \"noise\" or \"recover\"");
    }
    return *kind;
}

Fault read_fault(const toml::table& table, const std::string& where, const diddy::PlaceOfKey& places,
                 const std::vector<std::string>& magnetometers) {
    const EntryReader entry(table, where);
    static const diddy::KnownKeys known{"at_s", "sensor", "kind", "value"};
    if (const auto unknown = known.unknown_in(table, places); !unknown.empty()) {
        entry.refuse(diddy::KnownKeys::describe(unknown) +
                     "; an entry has at_s, sensor, kind and (for bias, noise and drain) value");
    }
    Fault fault;
    fault.at_s = entry.number("at_s", "when it takes effect, in simulated seconds after the first step, e.g. at_s = 20.0",
                              0.0);
    fault.sensor = read_sensor(entry, magnetometers);
    fault.kind = read_kind(entry, fault.sensor);
    const std::string kind = std::string("kind = \"") + to_string(fault.kind) + "\"";
    const std::string unit = unit_of(fault.sensor);
    switch (fault.kind) {
        case FaultKind::bias:
            fault.bias = entry.vector("value", kind + " needs the bias [x, y, z] in " + unit + ", e.g. value = [1.0, 0.0, 0.0]");
            break;
        case FaultKind::noise:
            fault.value = entry.number(
                "value", kind + " needs the noise's standard deviation in " + unit + ", e.g. value = 0.5", 0.0);
            break;
        case FaultKind::drain:
            fault.value =
                entry.number("value", kind + " needs volts per second (negative charges), e.g. value = 0.01");
            break;
        case FaultKind::silent:
        case FaultKind::stuck:
        case FaultKind::recover:
            if (const toml::node* value = entry.find("value")) {
                entry.refuse("value = " + text_of(*value) + ": " + kind + " takes no value; remove it");
            }
            break;
    }
    return fault;
}

}  // namespace

std::vector<Fault> faults_from_config(const diddy::Config& config, const std::vector<std::string>& magnetometers) {
    std::vector<Fault> faults;
    if (!config.contains("fault")) {
        return faults;
    }
    const std::string section = config.section();
    const toml::array* entries = config.table().get("fault")->as_array();
    if (entries == nullptr) {
        throw diddy::ConfigError("config [" + section + "] fault: expected an array of tables, one [[" + section +
                                 ".fault]] per fault; fix it in the host's config file");
    }
    for (std::size_t i = 0; i < entries->size(); ++i) {
        const toml::node& node = *entries->get(i);
        const toml::node* at = node.is_table() ? node.as_table()->get("at_s") : nullptr;
        const std::string where = "config [" + section + "] fault #" + std::to_string(i + 1) +
                                  (at != nullptr ? " (at_s = " + text_of(*at) + ")" : std::string(" (no at_s)"));
        if (!node.is_table()) {
            throw diddy::ConfigError(where + ": expected a table, found " + text_of(node.type()) + "; write each as [[" +
                                     section + ".fault]] with at_s, sensor, kind and value");
        }
        faults.push_back(
            read_fault(*node.as_table(), where, config.places_under("fault[" + std::to_string(i + 1) + "]"), magnetometers));
    }
    return faults;
}

}  // namespace diddy::simulator
