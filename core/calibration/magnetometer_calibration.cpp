#include "magnetometer_calibration.hpp"

#include "calibration_file.hpp"

#include <diddy/known_keys.hpp>

#include <fmt/format.h>

#include <cmath>

namespace diddy::calibration {
namespace {

const KnownKeys kKeys{"offset_ut", "scale", "fit"};

class TableReader {
public:
    TableReader(const toml::table& table, std::string instance, const std::filesystem::path& path)
        : table_(table), instance_(std::move(instance)), path_(path) {}

    [[noreturn]] void fail(const toml::node& node, const std::string& what) const {
        const std::string line = line_of(node);
        throw CalibrationFileError("calibration file " + path_.string() + (line.empty() ? "" : " " + line) + ": [" +
                                   instance_ + "] " + what +
                                   "; fix that line, or run diddy-ctl calibrate magnetometer again");
    }

    // A list of three finite numbers, each `check`ed; nullopt when the key is absent.
    template <class Check>
    std::optional<std::array<double, 3>> triple(const char* key, const char* example, Check check) const {
        const toml::node* node = table_.get(key);
        if (node == nullptr) return std::nullopt;
        const toml::array* list = node->as_array();
        std::array<double, 3> values{};
        bool fits = list != nullptr && list->size() == 3;
        for (std::size_t i = 0; fits && i < 3; ++i) {
            const auto value = list->get(i)->value<double>();  // integers too
            fits = value.has_value() && std::isfinite(*value);
            if (fits) values[i] = *value;
        }
        if (!fits) fail(*node, std::string(key) + ": expected a list of 3 finite numbers, e.g. " + key + " = " + example);
        for (double value : values) {
            if (const std::string why = check(value); !why.empty()) fail(*node, std::string(key) + ": " + why);
        }
        return values;
    }

    void only_known_keys() const {
        if (const auto unknown = kKeys.unknown_in(table_); !unknown.empty()) {
            fail(*unknown.front().value, KnownKeys::describe({unknown.front()}, false) + "; it reads " + kKeys.listed());
        }
    }

    std::string fit_sensor() const {
        const toml::node* node = table_.get("fit");
        if (node == nullptr) return "";
        const toml::table* fit = node->as_table();
        if (fit == nullptr) fail(*node, "fit must be a table ([" + instance_ + ".fit])");
        const toml::node* sensor = fit->get("sensor");
        if (sensor == nullptr) return "";
        const auto name = sensor->value_exact<std::string>();
        if (!name) fail(*sensor, "fit.sensor: expected a string, the raw sensor's name, e.g. sensor = \"sim_mag\"");
        return *name;
    }

private:
    const toml::table& table_;
    const std::string instance_;
    const std::filesystem::path& path_;
};

double rounded(double value, double step) { return std::round(value / step) * step; }

toml::array triple_array(const std::array<double, 3>& values, double step) {
    toml::array list;
    for (double value : values) list.push_back(rounded(value, step) + 0.0);  // + 0.0: no "-0.0"
    return list;
}

}  // namespace

std::optional<MagnetometerCalibration> magnetometer_calibration(const toml::table& root, const std::string& instance,
                                                                const std::filesystem::path& path) {
    const toml::node* node = root.get(instance);
    if (node == nullptr) return std::nullopt;
    const toml::table* table = node->as_table();
    if (table == nullptr) {
        const std::string line = line_of(*node);
        throw CalibrationFileError("calibration file " + path.string() + (line.empty() ? "" : " " + line) + ": " +
                                   instance + " must be a table ([" + instance +
                                   "]); fix that line, or run diddy-ctl calibrate magnetometer again");
    }
    const TableReader reader(*table, instance, path);
    reader.only_known_keys();
    MagnetometerCalibration calibration;
    const auto offset = reader.triple("offset_ut", "[12.0, -7.0, 0.0]", [](double) { return std::string(); });
    if (!offset) reader.fail(*table, "has no offset_ut, e.g. offset_ut = [12.0, -7.0, 0.0]");
    calibration.offset_ut = *offset;
    calibration.scale = reader.triple("scale", "[1.0, 1.0, 1.0]", [](double value) {
        return value >= kMinScale && value <= kMaxScale
                   ? std::string()
                   : fmt::format("a scale of {:g} is not a magnetometer's (from {:g} to {:g})", value, kMinScale, kMaxScale);
    }).value_or(std::array<double, 3>{1.0, 1.0, 1.0});
    calibration.sensor = reader.fit_sensor();
    return calibration;
}

PlanePoint calibrated_horizontal(const MagnetometerCalibration& calibration, double x_ut, double y_ut) {
    return {(x_ut - calibration.offset_ut[0]) * calibration.scale[0], (y_ut - calibration.offset_ut[1]) * calibration.scale[1]};
}

toml::table magnetometer_table(const MagnetometerCalibration& calibration, toml::table fit) {
    if (!calibration.sensor.empty()) fit.insert_or_assign("sensor", calibration.sensor);
    toml::table table;
    table.insert("offset_ut", triple_array(calibration.offset_ut, 0.001));
    table.insert("scale", triple_array(calibration.scale, 0.0001));
    table.insert("fit", std::move(fit));
    return table;
}

}  // namespace diddy::calibration
