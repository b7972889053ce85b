#include "motion_calibration.hpp"

#include "calibration_file.hpp"

#include <diddy/bearing.hpp>
#include <diddy/known_keys.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace diddy::calibration {
namespace {

// What one part of the instance's table is: its key, the key of its values, the command that
// writes it, and what its values are (for the messages).
struct Part {
    const char* name;
    const char* value_key;
    const char* command;
    const char* what;       // "a speed"
    const char* example;    // "mps = [0.041, 0.0793]"
};

constexpr Part kSpeed{"speed", "mps", "diddy-ctl calibrate speed", "a speed", "mps = [0.041, 0.0793]"};
constexpr Part kRotation{"rotation", "dps", "diddy-ctl calibrate rotation", "a rotation rate", "dps = [11.2, 22.7]"};

// Two powers closer than this are the same power.
constexpr double kSamePower = 1e-9;

std::string where(const std::filesystem::path& path, const toml::node& node) {
    const std::string line = line_of(node);
    return "calibration file " + path.string() + (line.empty() ? "" : " " + line);
}

class PartReader {
public:
    PartReader(const toml::table& table, std::string name, const Part& part, const std::filesystem::path& path)
        : table_(table), name_(std::move(name)), part_(part), path_(path) {}

    [[noreturn]] void fail(const toml::node& node, const std::string& what) const {
        throw CalibrationFileError(where(path_, node) + ": [" + name_ + "] " + what + "; fix that line, or run " +
                                   part_.command + " again");
    }

    // A list of at least one finite number; integers count.
    std::vector<double> numbers(const char* key, const char* example) const {
        const toml::node* node = table_.get(key);
        if (node == nullptr) fail(table_, std::string("has no ") + key + ", e.g. " + example);
        const toml::array* list = node->as_array();
        if (list == nullptr || list->empty()) {
            fail(*node, std::string(key) + ": expected a list of one or more numbers, e.g. " + example);
        }
        std::vector<double> values;
        for (const toml::node& element : *list) {
            const auto value = element.value<double>();
            if (!value || !std::isfinite(*value)) {
                fail(element.source().begin.line > 0 ? element : *node,
                     std::string(key) + ": element " + std::to_string(values.size() + 1) +
                         " is not a finite number, e.g. " + example);
            }
            values.push_back(*value);
        }
        return values;
    }

    // The element's node where it has a line of its own, else the list's.
    const toml::node& element_of(const char* key, std::size_t index) const {
        const toml::node& list = *table_.get(key);
        const toml::node* element = list.as_array()->get(index);
        return element != nullptr && element->source().begin.line > 0 ? *element : list;
    }

    void only_known_keys() const {
        const KnownKeys known{"power_percent", part_.value_key, "fit"};
        if (const auto unknown = known.unknown_in(table_); !unknown.empty()) {
            fail(*unknown.front().value, KnownKeys::describe({unknown.front()}, false) + "; it reads " + known.listed());
        }
        if (const toml::node* fit = table_.get("fit"); fit != nullptr && !fit->is_table()) {
            fail(*fit, "fit must be a table ([" + name_ + ".fit])");
        }
    }

    PowerCurve curve() const {
        only_known_keys();
        PowerCurve curve;
        curve.power_percent = numbers("power_percent", "power_percent = [50.0, 100.0]");
        curve.value = numbers(part_.value_key, part_.example);
        for (std::size_t i = 0; i < curve.power_percent.size(); ++i) {
            const double power = curve.power_percent[i];
            if (!(power > 0.0 && power <= 100.0)) {
                fail(element_of("power_percent", i), fmt::format("power_percent: {:g} is not a power: each is above 0 and at most 100", power));
            }
            if (i > 0 && power <= curve.power_percent[i - 1]) {
                fail(element_of("power_percent", i), fmt::format("power_percent: not ascending ({:g} after {:g}): list each power once, the "
                                         "lowest first, with its value at the same place in {}",
                                         power, curve.power_percent[i - 1], part_.value_key));
            }
        }
        for (std::size_t i = 0; i < curve.value.size(); ++i) {
            const double value = curve.value[i];
            if (!(value > 0.0)) {
                fail(element_of(part_.value_key, i), fmt::format("{}: {:g} is not {}: each is a finite number above 0", part_.value_key, value,
                                         part_.what));
            }
        }
        if (curve.value.size() != curve.power_percent.size()) {
            fail(*table_.get(part_.value_key), fmt::format("power_percent has {} powers but {} has {} values: one value per power",
                                     curve.power_percent.size(), part_.value_key, curve.value.size()));
        }
        return curve;
    }

private:
    const toml::table& table_;
    const std::string name_;  // "pathfinder.speed"
    const Part& part_;
    const std::filesystem::path& path_;
};

std::optional<PowerCurve> read_part(const toml::table& table, const std::string& instance, const Part& part,
                                    const std::filesystem::path& path) {
    const toml::node* node = table.get(part.name);
    if (node == nullptr) return std::nullopt;
    const std::string name = instance + "." + part.name;
    const toml::table* part_table = node->as_table();
    if (part_table == nullptr) {
        throw CalibrationFileError(where(path, *node) + ": [" + instance + "] " + part.name + " must be a table ([" +
                                   name + "]); fix that line, or run " + part.command + " again");
    }
    return PartReader(*part_table, name, part, path).curve();
}

// To 1e-5, divided rather than multiplied by the step, so that 100 stays 100 (not 100.00000000000001).
double rounded(double value) { return std::round(value * 1e5) / 1e5 + 0.0; }  // + 0.0: no "-0.0"

toml::array rounded_array(const std::vector<double>& values) {
    toml::array list;
    for (double value : values) list.push_back(rounded(value));
    return list;
}

}  // namespace

double PowerCurve::at(double power) const {
    if (power_percent.empty() || value.size() != power_percent.size() || power == 0.0) return 0.0;
    const double sign = power < 0.0 ? -1.0 : 1.0;
    const double magnitude = std::abs(power);
    if (magnitude <= power_percent.front()) return sign * value.front() * magnitude / power_percent.front();
    if (magnitude >= power_percent.back()) return sign * value.back() * magnitude / power_percent.back();
    const auto above = std::upper_bound(power_percent.begin(), power_percent.end(), magnitude);
    const std::size_t high = static_cast<std::size_t>(above - power_percent.begin());
    const std::size_t low = high - 1;
    const double share = (magnitude - power_percent[low]) / (power_percent[high] - power_percent[low]);
    return sign * (value[low] + share * (value[high] - value[low]));
}

std::optional<MotionCalibration> motion_calibration(const toml::table& root, const std::string& instance,
                                                    const std::filesystem::path& path) {
    const toml::node* node = root.get(instance);
    if (node == nullptr) return std::nullopt;
    const toml::table* table = node->as_table();
    const std::string fix = "; fix that line, or run diddy-ctl calibrate speed and diddy-ctl calibrate rotation again";
    if (table == nullptr) {
        throw CalibrationFileError(where(path, *node) + ": " + instance + " must be a table ([" + instance + "])" + fix);
    }
    const KnownKeys known{kSpeed.name, kRotation.name};
    if (const auto unknown = known.unknown_in(*table); !unknown.empty()) {
        throw CalibrationFileError(where(path, *unknown.front().value) + ": [" + instance + "] " +
                                   KnownKeys::describe({unknown.front()}, false) + "; it reads " + known.listed() + fix);
    }
    MotionCalibration calibration;
    calibration.speed_mps = read_part(*table, instance, kSpeed, path);
    calibration.rotation_dps = read_part(*table, instance, kRotation, path);
    if (!calibration.speed_mps && !calibration.rotation_dps) return std::nullopt;
    return calibration;
}

toml::table motion_part_table(const PowerCurve& curve, const std::string& value_key, toml::table fit) {
    toml::table table;
    table.insert("power_percent", rounded_array(curve.power_percent));
    table.insert(value_key, rounded_array(curve.value));
    table.insert("fit", std::move(fit));
    return table;
}

PowerCurve with_point(PowerCurve curve, double power_percent, double value) {
    const std::size_t count = std::min(curve.power_percent.size(), curve.value.size());
    curve.power_percent.resize(count);
    curve.value.resize(count);
    const auto at_or_above = std::lower_bound(curve.power_percent.begin(), curve.power_percent.end(),
                                              power_percent - kSamePower);
    const auto index = at_or_above - curve.power_percent.begin();
    if (at_or_above != curve.power_percent.end() && std::abs(*at_or_above - power_percent) <= kSamePower) {
        curve.value[static_cast<std::size_t>(index)] = value;
        return curve;
    }
    curve.power_percent.insert(at_or_above, power_percent);
    curve.value.insert(curve.value.begin() + index, value);
    return curve;
}

std::optional<RotationFit> fit_rotation_rate(std::vector<TimedBearing> bearings) {
    std::stable_sort(bearings.begin(), bearings.end(),
                     [](const TimedBearing& a, const TimedBearing& b) { return a.utime < b.utime; });
    if (bearings.size() < 3 || bearings.front().utime == bearings.back().utime) return std::nullopt;
    // Unwrapped: each step the short way round, so 359 -> 1 is +2, not -358.
    std::vector<double> unwrapped;
    unwrapped.reserve(bearings.size());
    TurnedAngle turned;
    for (const auto& bearing : bearings) unwrapped.push_back(turned.add(bearing.bearing_deg));
    // Least squares about the means (times from the first utime, so the sums stay small).
    const int64_t origin = bearings.front().utime;
    const double n = static_cast<double>(bearings.size());
    double mean_t = 0.0, mean_b = 0.0;
    for (std::size_t i = 0; i < bearings.size(); ++i) {
        mean_t += static_cast<double>(bearings[i].utime - origin) / 1e6;
        mean_b += unwrapped[i];
    }
    mean_t /= n;
    mean_b /= n;
    double stt = 0.0, stb = 0.0;
    for (std::size_t i = 0; i < bearings.size(); ++i) {
        const double t = static_cast<double>(bearings[i].utime - origin) / 1e6 - mean_t;
        stt += t * t;
        stb += t * (unwrapped[i] - mean_b);
    }
    RotationFit fit;
    fit.dps = stb / stt;
    double squares = 0.0;
    for (std::size_t i = 0; i < bearings.size(); ++i) {
        const double t = static_cast<double>(bearings[i].utime - origin) / 1e6 - mean_t;
        const double off = unwrapped[i] - (mean_b + fit.dps * t);
        squares += off * off;
    }
    fit.residual_deg = std::sqrt(squares / n);
    fit.bearings = bearings.size();
    fit.seconds = static_cast<double>(bearings.back().utime - origin) / 1e6;
    fit.turned_deg = unwrapped.back() - unwrapped.front();
    return fit;
}

double drive_distance(double speed_mps, double seconds, const DriveModel& model) {
    const double v2 = speed_mps * speed_mps;
    return speed_mps * seconds - v2 / (2.0 * model.acceleration_mps2) + v2 / (2.0 * model.braking_mps2);
}

double longest_explained_distance(double seconds, const DriveModel& model) {
    return drive_distance(model.acceleration_mps2 * seconds, seconds, model);
}

std::optional<double> speed_for_distance(double distance_m, double seconds, const DriveModel& model) {
    if (!(distance_m > 0.0) || !(seconds > 0.0) || !(model.acceleration_mps2 > 0.0) || !(model.braking_mps2 > 0.0) ||
        !std::isfinite(distance_m) || !std::isfinite(seconds)) {
        return std::nullopt;
    }
    if (distance_m > longest_explained_distance(seconds, model) * (1.0 + 1e-12)) return std::nullopt;
    // k v^2 + T v - d = 0 with k = 1/(2B) - 1/(2A). Over (0, A*T] the distance grows with v (for
    // k < 0 its peak, at T/(2|k|) = T*A*B/(B-A), lies beyond A*T), so one root is there: the
    // smaller, written in the form that does not cancel when k is near 0.
    const double k = 1.0 / (2.0 * model.braking_mps2) - 1.0 / (2.0 * model.acceleration_mps2);
    const double discriminant = std::max(0.0, seconds * seconds + 4.0 * k * distance_m);
    const double speed = 2.0 * distance_m / (seconds + std::sqrt(discriminant));
    return std::min(speed, model.acceleration_mps2 * seconds);
}

}  // namespace diddy::calibration
